#pragma once
// The one scratch-directory helper of the tests: a fresh directory under temp_directory_path(),
// named after the running test suite, test and process (and a per-process sequence number, so
// that two TempDirs in one test and parallel ctest runs never collide), removed with everything
// in it on destruction.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace gwsweep::testing_support {

class TempDir {
 public:
  /// `prefix` starts the directory's name (after "gwsweep_").
  explicit TempDir(const std::string& prefix = "test") {
    static std::atomic<unsigned> sequence{0};
    std::string test = "no_test";
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
      test = std::string(info->test_suite_name()) + "_" + info->name();
    std::replace(test.begin(), test.end(), '/', '_');  // parameterised tests: "Prefix/Suite/0"
    path_ = std::filesystem::temp_directory_path() /
            ("gwsweep_" + prefix + "_" + test + "_" + std::to_string(::getpid()) + "_" +
             std::to_string(sequence++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    // A test may have taken the owner's permissions away (unwritable directory tests).
    std::error_code ignored;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ignored);
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// `name` inside the directory (not created).
  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  /// Writes `text` (bytes as given) to `name` inside the directory and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path target = file(name);
    std::ofstream(target, std::ios::binary) << text;
    return target;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace gwsweep::testing_support
