// resolve_output_target: only regular files (and new names) are written by rename; devices,
// FIFOs and "-" are streams; symlinks are followed to their target; anything else is refused
// before any work, with the name the user gave.

#include "io/output_target.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "io/durable_file.hpp"

#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;

class OutputTargetTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::size_t entries() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++n;
    return n;
  }
  // The message of the error resolve_output_target throws for `named` ("" if none).
  static std::string error_for(const std::string& named) {
    try {
      resolve_output_target(named);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  testing_support::TempDir temp_{"output_target"};
  const fs::path dir_ = temp_.path();
};

TEST_F(OutputTargetTest, DashIsStandardOutput) {
  const OutputTarget t = resolve_output_target("-");
  EXPECT_EQ(t.kind, OutputKind::standard_output);
  EXPECT_FALSE(fs::exists("-"));
}

TEST_F(OutputTargetTest, NewAndExistingRegularFilesAreWrittenByRenameAndNothingIsLeft) {
  const OutputTarget fresh = resolve_output_target(path("new.csv"));
  EXPECT_EQ(fresh.kind, OutputKind::regular_file);
  EXPECT_EQ(fresh.path, path("new.csv"));
  std::ofstream(path("old.csv")) << "old\n";
  EXPECT_EQ(resolve_output_target(path("old.csv")).kind, OutputKind::regular_file);
  EXPECT_EQ(entries(), 1u);  // the probe files are gone; nothing was created
}

TEST_F(OutputTargetTest, CharacterDevicesAreStreamsAndSurviveAWrite) {
  const OutputTarget t = resolve_output_target("/dev/null");
  EXPECT_EQ(t.kind, OutputKind::stream);
  write_output(t, "discarded\n");
  struct stat info {};
  ASSERT_EQ(::lstat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode)) << "/dev/null was replaced";
}

TEST_F(OutputTargetTest, AFifoIsAStream) {
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  EXPECT_EQ(resolve_output_target(path("pipe")).kind, OutputKind::stream);
}

TEST_F(OutputTargetTest, ASymlinkIsFollowedAndStaysASymlink) {
  std::ofstream(path("real.csv")) << "old\n";
  fs::create_directory(dir_ / "links");
  fs::create_symlink("../real.csv", dir_ / "links" / "link.csv");  // relative to its directory
  const OutputTarget t = resolve_output_target(path("links/link.csv"));
  EXPECT_EQ(t.kind, OutputKind::regular_file);
  EXPECT_EQ(fs::path(t.path).lexically_normal(), fs::path(path("real.csv")));
  write_output(t, "new\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "links" / "link.csv"));
  std::ifstream in(path("real.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "new");
}

TEST_F(OutputTargetTest, ASymlinkToADeviceIsAStream) {
  fs::create_symlink("/dev/null", dir_ / "null");
  const OutputTarget t = resolve_output_target(path("null"));
  EXPECT_EQ(t.kind, OutputKind::stream);
  write_output(t, "x");
  EXPECT_TRUE(fs::is_symlink(dir_ / "null"));
}

TEST_F(OutputTargetTest, ADanglingSymlinkNamesTheFileToCreate) {
  fs::create_symlink("target.csv", dir_ / "dangling");
  const OutputTarget t = resolve_output_target(path("dangling"));
  EXPECT_EQ(t.kind, OutputKind::regular_file);
  write_output(t, "x\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "target.csv"));
}

TEST_F(OutputTargetTest, RefusedTargetsNameWhatTheUserGave) {
  fs::create_directory(dir_ / "a_dir");
  EXPECT_EQ(error_for(path("a_dir")), path("a_dir") + ": cannot write: it is a directory");
  EXPECT_NE(error_for(path("no/such/dir/out.csv")).find("does not exist"), std::string::npos);
  fs::create_symlink("loop_b", dir_ / "loop_a");
  fs::create_symlink("loop_a", dir_ / "loop_b");
  EXPECT_NE(error_for(path("loop_a")).find("symlink loop"), std::string::npos);
  EXPECT_EQ(error_for(""), "(empty name): cannot write: no output path given");
}

TEST_F(OutputTargetTest, ABlockDeviceIsRefused) {
  // Any block device will do; a machine without one skips (containers often have none).
  for (const char* candidate : {"/dev/loop0", "/dev/sda", "/dev/vda", "/dev/nvme0n1"}) {
    struct stat info {};
    if (::stat(candidate, &info) == 0 && S_ISBLK(info.st_mode)) {
      EXPECT_NE(error_for(candidate).find("block device"), std::string::npos);
      return;
    }
  }
  GTEST_SKIP() << "no block device to try";
}

}  // namespace
}  // namespace gwsweep
