// The grasps CSV read as a stream (GraspCsvReader): the same grasps as a whole-file read for any
// block size, contiguity caught across blocks from hashes alone (with the earlier line found by
// reading the input again, or without it on an input that cannot be reread), lines past the
// length limit refused, and the id registry itself.

#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/formats/grasp_csv.hpp"
#include "engine/formats/grasp_id_registry.hpp"
#include "engine/formats/input_error.hpp"

namespace gwsweep {
namespace {

constexpr const char* kFile = "grasps.csv";

std::string many_grasps(int count) {
  std::string csv = "grasp,x,y,z,nx,ny,nz\n";
  for (int g = 0; g < count; ++g)
    for (int c = 0; c < 1 + g % 3; ++c)
      // Appended piece by piece: GCC 12 gives a false -Wrestrict for `"literal" + std::string`.
      csv.append("g")
          .append(std::to_string(g))
          .append(",")
          .append(std::to_string(c))
          .append(",2,3,0,0,1\n");
  return csv;
}

std::vector<GraspRecord> read_in_blocks(std::istream& in, std::size_t block_size) {
  GraspCsvReader reader(in, kFile, 0.5);
  std::vector<GraspRecord> block(block_size), all;
  while (const std::size_t n = reader.read(block))
    for (std::size_t i = 0; i < n; ++i) all.push_back(block[i]);
  EXPECT_EQ(reader.grasps_read(), all.size());
  return all;
}

TEST(GraspCsvStream, AnyBlockSizeGivesTheSameGrasps) {
  const std::string csv = many_grasps(100);
  std::istringstream whole(csv);
  const std::vector<GraspRecord> expected = parse_grasps_csv(whole, kFile, 0.5);
  ASSERT_EQ(expected.size(), 100u);
  for (const std::size_t block : {1, 2, 3, 99, 100, 1000}) {
    std::istringstream in(csv);
    const std::vector<GraspRecord> got = read_in_blocks(in, block);
    ASSERT_EQ(got.size(), expected.size()) << "block " << block;
    for (std::size_t g = 0; g < got.size(); ++g) {
      EXPECT_EQ(got[g].id, expected[g].id);
      EXPECT_EQ(got[g].first_line, expected[g].first_line);
      ASSERT_EQ(got[g].contacts.size(), expected[g].contacts.size());
      for (std::size_t c = 0; c < got[g].contacts.size(); ++c)
        EXPECT_EQ(got[g].contacts[c].point, expected[g].contacts[c].point);
    }
  }
}

TEST(GraspCsvStream, ReappearingGraspIsCaughtAcrossBlocksWithItsFirstLine) {
  std::string csv = many_grasps(50);
  const int line = static_cast<int>(std::count(csv.begin(), csv.end(), '\n')) + 1;
  csv += "g7,1,2,3,0,0,1\n";  // g7 started at line 2 + (1 + 2 + 3 + ... rows of g0..g6)
  int g7_line = 2;
  for (int g = 0; g < 7; ++g) g7_line += 1 + g % 3;
  for (const std::size_t block : {1, 4, 1000}) {
    std::istringstream in(csv);
    try {
      read_in_blocks(in, block);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line);
      EXPECT_EQ(e.field(), "grasp");
      EXPECT_NE(std::string(e.what()).find("grasp 'g7' reappears after grasp 'g49' (it started at "
                                           "line " +
                                           std::to_string(g7_line) + ")"),
                std::string::npos)
          << e.what();
    }
  }
}

// A stream buffer that cannot seek (like a pipe): the reader cannot reread it.
class UnseekableBuffer : public std::streambuf {
 public:
  explicit UnseekableBuffer(std::string text) : text_(std::move(text)) {
    setg(text_.data(), text_.data(), text_.data() + text_.size());
  }

 private:
  std::string text_;
};

TEST(GraspCsvStream, OnAnInputThatCannotBeRereadTheHashIsTrusted) {
  UnseekableBuffer buffer("grasp,x,y,z,nx,ny,nz\na,1,2,3,0,0,1\nb,1,2,3,0,0,1\na,1,2,3,0,0,1\n");
  std::istream in(&buffer);
  try {
    read_in_blocks(in, 8);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("cannot be read again"), std::string::npos) << e.what();
  }
}

TEST(GraspCsvStream, ManyDistinctGraspsPassTheContiguityCheck) {
  // 5000 distinct ids through several growths of the id registry: no false reappearance.
  // (The path where only a hash matches and reading goes on after a reread is not reached by
  // any test: it needs two ids with the same 64-bit hash.)
  const std::string csv = many_grasps(5000);
  std::istringstream in(csv);
  EXPECT_EQ(read_in_blocks(in, 333).size(), 5000u);
}

TEST(GraspCsvStream, LinesLongerThanTheLimitAreRefused) {
  const std::string csv = "grasp,x,y,z,nx,ny,nz\ng,1,2,3,0,0,1\ng," +
                          std::string(kMaxGraspCsvLineBytes + 10, '1') + ",2,3,0,0,1\n";
  std::istringstream in(csv);
  try {
    read_in_blocks(in, 4);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("longer than"), std::string::npos) << e.what();
    EXPECT_LT(std::string(e.what()).size(), 200u);
  }
  std::istringstream header_only(std::string(kMaxGraspCsvLineBytes + 1, 'x'));
  EXPECT_THROW(GraspCsvReader(header_only, kFile, 0.5), InputError);
}

TEST(GraspCsvStream, UnknownHeaderNamesAreQuotedAndCut) {
  std::istringstream in("grasp,x,y,z,nx,ny,nz,\x1b[31m" + std::string(5000, 'w') + "\ng,1\n");
  try {
    GraspCsvReader reader(in, kFile, 0.5);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.field(), "column 8");
    EXPECT_EQ(message.find('\x1b'), std::string::npos) << message;
    EXPECT_LT(message.size(), 300u) << message;
    EXPECT_NE(message.find("unknown column"), std::string::npos) << message;
  }
}

// The limits of docs/input-limits.md, at parse time with the line and field.
InputError first_error(const std::string& csv) {
  std::istringstream in(csv);
  try {
    read_in_blocks(in, 16);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << csv.substr(0, 80);
  return InputError("", "");
}

TEST(GraspCsvLimits, CoordinatesMuContactsAndEncodings) {
  const std::string header = "grasp,x,y,z,nx,ny,nz,mu\n";
  InputError e = first_error(header + "g,1e7,0,0,-1,0,0,0.5\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.field(), "x");
  EXPECT_NE(std::string(e.what()).find("1e7"), std::string::npos) << e.what();

  e = first_error(header + "g,1,0,0,-1,0,0,1001\n");
  EXPECT_EQ(e.field(), "mu") << e.what();

  std::string many = header;
  for (int c = 0; c < 65; ++c) many += "g,1,0,0,-1,0,0,0.5\n";
  e = first_error(many);
  EXPECT_EQ(e.line(), 2 + 64) << e.what();
  EXPECT_NE(std::string(e.what()).find("more than 64 contacts"), std::string::npos) << e.what();

  e = first_error(header + std::string("g,1,0,0,-1,0,0\0,0.5\n", 20));
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("NUL"), std::string::npos) << e.what();

  std::istringstream utf16(std::string("\xFF\xFEg\0r\0a\0s\0p\0\n\0", 14));
  try {
    GraspCsvReader reader(utf16, "grasps.csv", 0.5);
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("UTF-16"), std::string::npos) << error.what();
  }
}

TEST(GraspIdRegistry, RemembersEveryHashThroughGrowth) {
  GraspIdRegistry registry;
  for (int i = 0; i < 100000; ++i)
    registry.add(GraspIdRegistry::hash_of("grasp-" + std::to_string(i)));
  EXPECT_EQ(registry.size(), 100000u);
  for (int i = 0; i < 100000; i += 7)
    EXPECT_TRUE(registry.contains(GraspIdRegistry::hash_of("grasp-" + std::to_string(i))));
  int false_matches = 0;
  for (int i = 100000; i < 200000; ++i)
    false_matches += registry.contains(GraspIdRegistry::hash_of("grasp-" + std::to_string(i)));
  EXPECT_EQ(false_matches, 0);
  registry.add(GraspIdRegistry::hash_of("grasp-1"));  // again: no new entry
  EXPECT_EQ(registry.size(), 100000u);
  EXPECT_NE(GraspIdRegistry::hash_of(""), 0u);
}

}  // namespace
}  // namespace gwsweep
