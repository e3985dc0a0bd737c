// The grasps CSV reader: good files in every accepted form, and every kind of bad input with a
// check that the message names the file, the line and the field.

#include "engine/formats/grasp_csv.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "engine/formats/input_error.hpp"

#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

constexpr const char* kFile = "grasps.csv";
constexpr const char* kHeader = "grasp,x,y,z,nx,ny,nz\n";
constexpr double kDefaultMu = 0.5;

std::vector<GraspRecord> parse(const std::string& text, double default_mu = kDefaultMu) {
  std::istringstream in(text);
  return parse_grasps_csv(in, kFile, default_mu);
}

// `text` with every regex metacharacter escaped, to match it literally.
std::string literal(const std::string& text) {
  static const std::regex metachars(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(text, metachars, R"(\$&)");
}

// Parsing `text` must throw an InputError whose one-line message starts with
// `grasps.csv:LINE: field 'FIELD': ` (or `grasps.csv:LINE: `, `grasps.csv: ` where line is 0 or
// field empty) and then contains `detail`.
void expect_input_error(const std::string& text, int line, const std::string& field,
                        const std::string& detail) {
  std::string prefix = literal(kFile);
  if (line > 0) prefix += ":" + std::to_string(line);
  prefix += ": ";
  if (!field.empty()) prefix += "field '" + literal(field) + "': ";
  const std::regex expected("^" + prefix + ".*" + literal(detail) + ".*$");
  try {
    parse(text);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_TRUE(std::regex_match(message, expected)) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(e.file(), kFile);
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.field(), field);
  }
}

// ---- Good input ---------------------------------------------------------------------------

TEST(GraspCsv, ReadsContiguousGraspsInFileOrder) {
  const auto grasps = parse(std::string(kHeader) +
                            "tripod,40,0,0,-1,0,0\n"
                            "tripod,-20,34.5,0,0.5,-0.8,0\n"
                            "tripod,-20,-34.5,1.25,0.5,0.8,0\n"
                            "pair,0,0,40,0,0,-1\n"
                            "pair,0,0,-40,0,0,1\n");
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_EQ(grasps[0].id, "tripod");
  EXPECT_EQ(grasps[0].first_line, 2);
  ASSERT_EQ(grasps[0].contacts.size(), 3u);
  EXPECT_EQ(grasps[0].contacts[2].point, Vec3(-20, -34.5, 1.25));
  EXPECT_EQ(grasps[1].id, "pair");
  EXPECT_EQ(grasps[1].first_line, 5);
  ASSERT_EQ(grasps[1].contacts.size(), 2u);
  EXPECT_EQ(grasps[1].contacts[1].normal, Vec3(0, 0, 1));
  for (const auto& grasp : grasps)
    for (const Contact& c : grasp.contacts) EXPECT_EQ(c.mu, kDefaultMu);
}

TEST(GraspCsv, NormalisesAnyNonzeroNormal) {
  const auto grasps = parse(std::string(kHeader) +
                            "g,0,0,0,0,0,-2\n"
                            "g,0,0,0,3,4,0\n"
                            "g,0,0,0,1e-11,0,0\n"
                            "g,0,0,0,1e300,1e300,0\n");
  const auto& c = grasps.at(0).contacts;
  EXPECT_EQ(c[0].normal, Vec3(0, 0, -1));
  EXPECT_DOUBLE_EQ(c[1].normal.x(), 0.6);
  EXPECT_DOUBLE_EQ(c[1].normal.y(), 0.8);
  EXPECT_DOUBLE_EQ(c[2].normal.x(), 1.0);
  EXPECT_DOUBLE_EQ(c[3].normal.x(), std::sqrt(0.5));
  for (const Contact& contact : c) EXPECT_DOUBLE_EQ(contact.normal.norm(), 1.0);
}

TEST(GraspCsv, AcceptsAnyColumnOrderAndPerContactMu) {
  const auto grasps = parse(
      "nz,mu,x,grasp,ny,y,nx,z\n"
      "-1,0.25,1,g,0,2,0,3\n"
      "1,0,4,g,0,5,0,6\n");
  const auto& c = grasps.at(0).contacts;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].point, Vec3(1, 2, 3));
  EXPECT_EQ(c[0].normal, Vec3(0, 0, -1));
  EXPECT_EQ(c[0].mu, 0.25);
  EXPECT_EQ(c[1].mu, 0.0);  // mu = 0 is legal (docs/semantics.md 2)
}

TEST(GraspCsv, UsesDefaultMuWithoutMuColumn) {
  const auto grasps = parse(std::string(kHeader) + "g,1,2,3,0,0,1\n", 0.8);
  EXPECT_EQ(grasps.at(0).contacts.at(0).mu, 0.8);
}

TEST(GraspCsv, AcceptsCrlfBomBlanksAroundFieldsAndTrailingBlankLines) {
  const auto grasps = parse(
      "\xEF\xBB\xBFgrasp, x ,y,z,nx,ny,nz\r\n"
      "g 1 ,\t+1.5e1 ,2,3,0,0,1\r\n"
      "\r\n"
      "   \n"
      "\n");
  ASSERT_EQ(grasps.size(), 1u);
  EXPECT_EQ(grasps[0].id, "g 1");
  EXPECT_EQ(grasps[0].contacts.at(0).point, Vec3(15, 2, 3));
}

TEST(GraspCsv, AcceptsLastLineWithoutNewline) {
  const auto grasps = parse("grasp,x,y,z,nx,ny,nz\ng,1,2,3,0,0,1");
  EXPECT_EQ(grasps.at(0).contacts.size(), 1u);
}

TEST(GraspCsv, ReadsSeventeenDigitValuesExactly) {
  const auto grasps = parse(std::string(kHeader) +
                            "g,0.10000000000000001,-2.2250738585072014e-308,"
                            "123456.78901234567,0,0,1\n");
  const Vec3& p = grasps.at(0).contacts.at(0).point;
  EXPECT_EQ(p.x(), 0.1);
  EXPECT_EQ(p.y(), -2.2250738585072014e-308);
  EXPECT_EQ(p.z(), 123456.78901234567);
}

TEST(GraspCsv, ReadsFromAFile) {
  const testing_support::TempDir dir("grasp_csv");
  const std::filesystem::path path =
      dir.write("grasps.csv", "grasp,x,y,z,nx,ny,nz,mu\r\na,1,2,3,0,0,1,0.3\r\n");
  const auto grasps = read_grasps_csv(path, kDefaultMu);
  ASSERT_EQ(grasps.size(), 1u);
  EXPECT_EQ(grasps[0].contacts.at(0).mu, 0.3);
}

// ---- The whole file or its header is wrong ------------------------------------------------------

TEST(GraspCsvErrors, EmptyFile) {
  expect_input_error("", 0, "", "empty file");
  expect_input_error("\n\r\n  \n", 0, "", "empty file");
}

TEST(GraspCsvErrors, HeaderOnlyHasNoGrasps) {
  expect_input_error(kHeader, 0, "", "no grasps");
  expect_input_error(std::string(kHeader) + "\n\n", 0, "", "no grasps");
}

TEST(GraspCsvErrors, BlankHeaderLine) {
  expect_input_error(std::string("\n") + kHeader + "g,1,2,3,0,0,1\n", 1, "",
                     "header line is blank");
}

TEST(GraspCsvErrors, MissingColumn) {
  expect_input_error("grasp,x,y,z,nx,ny\ng,1,2,3,0,0\n", 1, "nz", "required column missing");
  expect_input_error("x,y,z,nx,ny,nz\n1,2,3,0,0,1\n", 1, "grasp", "required column missing");
}

TEST(GraspCsvErrors, UnknownColumn) {
  expect_input_error("grasp,x,y,z,nx,ny,nz,weight\ng,1,2,3,0,0,1,5\n", 1, "column 8",
                     "'weight' is an unknown column");
}

TEST(GraspCsvErrors, HeaderNamesAreCaseSensitive) {
  expect_input_error("Grasp,x,y,z,nx,ny,nz\ng,1,2,3,0,0,1\n", 1, "column 1",
                     "'Grasp' is an unknown column");
}

TEST(GraspCsvErrors, DuplicateColumn) {
  expect_input_error("grasp,x,y,z,nx,ny,nz,x\ng,1,2,3,0,0,1,1\n", 1, "x", "duplicate column");
}

TEST(GraspCsvErrors, EmptyColumnName) {
  expect_input_error("grasp,x,,y,z,nx,ny,nz\n", 1, "", "header column 3 has no name");
}

// ---- A field of a row is wrong ------------------------------------------------------------------

TEST(GraspCsvErrors, NonNumericField) {
  expect_input_error(std::string(kHeader) + "g,1,2,3,0,0,1\ng,1,abc,3,0,0,1\n", 3, "y",
                     "'abc' is not a number");
  expect_input_error(std::string(kHeader) + "g,1.5x,2,3,0,0,1\n", 2, "x", "'1.5x' is not a number");
  expect_input_error(std::string(kHeader) + "g,0x10,2,3,0,0,1\n", 2, "x", "is not a number");
  expect_input_error(std::string(kHeader) + "g,1 2,2,3,0,0,1\n", 2, "x", "is not a number");
}

TEST(GraspCsvErrors, EmptyNumericField) {
  expect_input_error(std::string(kHeader) + "g,1,2,,0,0,1\n", 2, "z", "empty value");
}

TEST(GraspCsvErrors, NotFinite) {
  expect_input_error(std::string(kHeader) + "g,1,2,nan,0,0,1\n", 2, "z", "'nan' is not finite");
  expect_input_error(std::string(kHeader) + "g,1,2,3,inf,0,1\n", 2, "nx", "'inf' is not finite");
  expect_input_error(std::string(kHeader) + "g,1,2,3,0,-Infinity,1\n", 2, "ny", "is not finite");
  expect_input_error(std::string(kHeader) + "g,1,2,3,0,0,NaN\n", 2, "nz", "is not finite");
}

TEST(GraspCsvErrors, OutOfRange) {
  expect_input_error(std::string(kHeader) + "g,1e400,2,3,0,0,1\n", 2, "x", "out of the range");
}

TEST(GraspCsvErrors, TooFewFieldsNamesTheFirstMissingColumn) {
  expect_input_error(std::string(kHeader) + "g,1,2,3,0,0\n", 2, "nz", "missing");
  expect_input_error("nz,ny,nx,z,y,x,grasp\n1,0,0,3,2\n", 2, "x", "missing");
}

TEST(GraspCsvErrors, TooManyFields) {
  expect_input_error(std::string(kHeader) + "g,1,2,3,0,0,1,7\n", 2, "nz", "1 extra field");
}

TEST(GraspCsvErrors, ZeroNormal) {
  expect_input_error(std::string(kHeader) + "g,1,2,3,0,0,0\n", 2, "nx,ny,nz", "zero length");
  expect_input_error(std::string(kHeader) + "g,1,2,3,1e-13,0,0\n", 2, "nx,ny,nz", "zero length");
  // Finite components whose length overflows: once divided into a zero normal, now refused.
  expect_input_error(std::string(kHeader) + "g,1,2,3,1.7e308,1.7e308,1.7e308\n", 2, "nx,ny,nz",
                     "too long to normalise");
}

TEST(GraspCsvErrors, NegativeMu) {
  expect_input_error("grasp,x,y,z,nx,ny,nz,mu\ng,1,2,3,0,0,1,0.5\ng,1,2,3,0,0,1,-0.1\n", 3, "mu",
                     "'-0.1' is negative");
  expect_input_error("grasp,x,y,z,nx,ny,nz,mu\ng,1,2,3,0,0,1,nan\n", 2, "mu", "is not finite");
}

TEST(GraspCsvErrors, EmptyGraspId) {
  expect_input_error(std::string(kHeader) + " ,1,2,3,0,0,1\n", 2, "grasp", "empty grasp id");
}

TEST(GraspCsvErrors, QuotedFieldsAreNotSupported) {
  expect_input_error(std::string(kHeader) + "\"g\",1,2,3,0,0,1\n", 2, "grasp",
                     "quoted fields are not supported");
}

TEST(GraspCsvErrors, GraspReappearingAfterAnotherGrasp) {
  expect_input_error(std::string(kHeader) +
                         "a,1,2,3,0,0,1\n"
                         "a,1,2,3,0,0,1\n"
                         "b,1,2,3,0,0,1\n"
                         "a,1,2,3,0,0,1\n",
                     5, "grasp", "grasp 'a' reappears after grasp 'b' (it started at line 2)");
}

TEST(GraspCsvErrors, BlankLineBetweenRows) {
  expect_input_error(std::string(kHeader) + "a,1,2,3,0,0,1\n\nb,1,2,3,0,0,1\n", 3, "",
                     "blank line followed by more data");
  expect_input_error(std::string(kHeader) + "\na,1,2,3,0,0,1\n", 2, "", "blank line");
}

TEST(GraspCsvErrors, EchoedValuesStayOnOneLineAndShort) {
  expect_input_error(std::string(kHeader) + "g,1\x01,2,3,0,0,1\n", 2, "x",
                     "'1\\x01' is not a number");
  const std::string long_value(500, '7');
  expect_input_error(std::string(kHeader) + "g," + long_value + "x,2,3,0,0,1\n", 2, "x",
                     "...' (501 bytes) is not a number");
}

TEST(GraspCsvErrors, FileThatCannotBeOpened) {
  const std::string path = "/nonexistent-gwsweep-dir/grasps.csv";
  try {
    read_grasps_csv(path, kDefaultMu);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open grasps file: ", 0), 0u) << e.what();
  }
}

TEST(GraspCsvErrors, InvalidDefaultMuIsACallerBug) {
  EXPECT_THROW(parse(std::string(kHeader) + "g,1,2,3,0,0,1\n", -1.0), std::invalid_argument);
  EXPECT_THROW(parse(std::string(kHeader) + "g,1,2,3,0,0,1\n", NAN), std::invalid_argument);
}

TEST(InputErrorMessage, HasTheDocumentedForms) {
  EXPECT_STREQ(InputError("f.csv", 3, "x", "bad").what(), "f.csv:3: field 'x': bad");
  EXPECT_STREQ(InputError("f.csv", 3, "bad").what(), "f.csv:3: bad");
  EXPECT_STREQ(InputError("f.csv", "bad").what(), "f.csv: bad");
  EXPECT_STREQ(InputError("f\n.csv", 1, "x\r", "two\nlines").what(),
               "f\\x0A.csv:1: field 'x\\x0D': two\\x0Alines");
}

}  // namespace
}  // namespace gwsweep
