// Durable output files.
// write_file_atomically: the target holds either its old contents or all of the new ones, and no
// temporary file is left behind, whether the write succeeds or fails.
// PartialFile: nothing at the final path until commit(), cleanup on discard or destruction, a
// stale partial file is started over, a live one is not shared, and a stream is written straight.

#include "io/durable_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;

using testing_support::file_bytes;

std::size_t entries_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++n;
  return n;
}

// TempDir gives the owner's permissions back before removing the directory (for the
// unwritable-directory test).
class AtomicFile : public ::testing::Test {
 protected:
  testing_support::TempDir temp_{"atomic_file"};
  const fs::path dir_ = temp_.path();
};

TEST_F(AtomicFile, CreatesTheFileAndLeavesNoTemporary) {
  const fs::path target = dir_ / "out.csv";
  write_file_atomically(target, "a,b\n1,2\n");
  EXPECT_EQ(file_bytes(target), "a,b\n1,2\n");
  EXPECT_EQ(entries_in(dir_), 1u);
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  const fs::path target = dir_ / "out.csv";
  std::ofstream(target) << "old contents that are longer than the new ones\n";
  write_file_atomically(target, "new\n");
  EXPECT_EQ(file_bytes(target), "new\n");
  EXPECT_EQ(entries_in(dir_), 1u);
}

TEST_F(AtomicFile, WritesEmptyAndLargeContents) {
  write_file_atomically(dir_ / "empty", "");
  EXPECT_EQ(file_bytes(dir_ / "empty"), "");
  const std::string large(8 << 20, 'x');
  write_file_atomically(dir_ / "large", large);
  EXPECT_EQ(file_bytes(dir_ / "large"), large);
}

TEST_F(AtomicFile, MissingDirectoryThrowsAndCreatesNothing) {
  const fs::path target = dir_ / "no_such_dir" / "out.csv";
  try {
    write_file_atomically(target, "x\n");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(target.string() + ": cannot write: ", 0), 0u) << e.what();
  }
  EXPECT_EQ(entries_in(dir_), 0u);
}

TEST_F(AtomicFile, TargetThatIsADirectoryThrowsAndLeavesNoTemporary) {
  const fs::path target = dir_ / "a_directory";
  fs::create_directory(target);
  EXPECT_THROW(write_file_atomically(target, "x\n"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(entries_in(dir_), 1u);
}

TEST_F(AtomicFile, UnwritableDirectoryLeavesTheOldFileUntouched) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const fs::path target = dir_ / "out.csv";
  std::ofstream(target) << "old\n";
  fs::permissions(dir_, fs::perms::owner_write, fs::perm_options::remove);
  EXPECT_THROW(write_file_atomically(target, "new\n"), std::runtime_error);
  EXPECT_EQ(file_bytes(target), "old\n");
  EXPECT_EQ(entries_in(dir_), 1u);
}

class PartialFileTest : public ::testing::Test {
 protected:
  std::string final_path() const { return (dir_ / "out.bin").string(); }
  std::string partial_path() const { return final_path() + ".partial"; }

  testing_support::TempDir temp_{"partial"};
  const fs::path dir_ = temp_.path();
};

TEST_F(PartialFileTest, CommitRenamesIntoPlace) {
  PartialFile file(regular_file_target(final_path()));
  EXPECT_EQ(file.partial_path(), partial_path());
  EXPECT_EQ(PartialFile::partial_path_for(final_path()), partial_path());
  file.write("hello ");
  file.write("world");
  EXPECT_EQ(file.size(), 11u);
  file.sync();
  EXPECT_FALSE(fs::exists(final_path()));
  EXPECT_EQ(file_bytes(partial_path()), "hello world");
  file.commit();
  EXPECT_FALSE(file.is_open());
  EXPECT_FALSE(fs::exists(partial_path()));
  EXPECT_EQ(file_bytes(final_path()), "hello world");
  EXPECT_THROW(file.write("more"), std::logic_error);
}

TEST_F(PartialFileTest, DestructionWithoutCommitRemovesTheFile) {
  {
    PartialFile file(regular_file_target(final_path()));
    file.write("data");
  }
  EXPECT_FALSE(fs::exists(partial_path()));
  EXPECT_FALSE(fs::exists(final_path()));
}

TEST_F(PartialFileTest, DiscardRemovesTheFile) {
  PartialFile file(regular_file_target(final_path()));
  file.discard();
  EXPECT_FALSE(file.is_open());
  EXPECT_FALSE(fs::exists(partial_path()));
  file.discard();  // twice is harmless
}

TEST_F(PartialFileTest, StalePartialFileIsStartedOver) {
  std::ofstream(partial_path()) << "left by a crashed writer";
  PartialFile file(regular_file_target(final_path()));
  EXPECT_EQ(fs::file_size(partial_path()), 0u);
  file.write("new");
  file.commit();
  EXPECT_EQ(file_bytes(final_path()), "new");
}

TEST_F(PartialFileTest, LiveFileIsNotShared) {
  PartialFile first(regular_file_target(final_path()));
  first.write("first");
  try {
    PartialFile second(regular_file_target(final_path()));
    FAIL() << "a second writer opened a live partial file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(partial_path()), std::string::npos) << e.what();
  }
  EXPECT_EQ(file_bytes(partial_path()), "first");  // not truncated by the failed attempt
}

TEST_F(PartialFileTest, MovedFileKeepsOwnership) {
  PartialFile a(regular_file_target(final_path()));
  a.write("x");
  PartialFile b(std::move(a));
  EXPECT_FALSE(a.is_open());  // NOLINT(bugprone-use-after-move): checking the moved-from state
  b.commit();
  EXPECT_EQ(file_bytes(final_path()), "x");
}

TEST_F(PartialFileTest, MissingDirectoryIsAnError) {
  EXPECT_THROW(PartialFile(regular_file_target((dir_ / "no" / "such" / "dir" / "f").string())),
               std::runtime_error);
}

TEST_F(PartialFileTest, AStreamIsWrittenStraightAndNeverRemoved) {
  const std::string fifo = (dir_ / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // The reader must be there before the writer's open returns; it reads until the writer closes.
  std::string received;
  std::thread reader([&] { received = file_bytes(fifo); });
  {
    PartialFile file(OutputTarget{OutputKind::stream, fifo, fifo});
    EXPECT_TRUE(file.is_stream());
    file.write("streamed");
    file.sync();  // nothing to flush to disk: no error
    file.commit();
  }
  reader.join();
  EXPECT_EQ(received, "streamed");
  EXPECT_FALSE(fs::exists(fifo + ".partial"));
  struct stat info {};
  ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
}

TEST_F(PartialFileTest, ADiscardedStreamIsClosedNotUnlinked) {
  {
    PartialFile file(OutputTarget{OutputKind::stream, "/dev/null", "/dev/null"});
    file.write("x");
  }  // discarded by the destructor
  struct stat info {};
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
}

}  // namespace
}  // namespace gwsweep
