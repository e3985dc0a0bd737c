// The shared input helpers (hardening item 12): require_readable_file / read_input_text refuse
// what is not a readable regular file with a message naming the path and what is there, and
// quoted_for_message / InputError keep echoed input short, escaped and on one line.

#include "engine/formats/input_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "engine/formats/input_error.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

using testing_support::TempDir;

std::string read_error(const std::filesystem::path& path, std::uintmax_t max_bytes = 1 << 20) {
  try {
    static_cast<void>(read_input_text(path, "test file", max_bytes));
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    return e.what();
  }
  ADD_FAILURE() << "read without an error: " << path;
  return "";
}

TEST(InputFile, ARegularFileIsReadWhole) {
  TempDir dir;
  EXPECT_EQ(read_input_text(dir.write("a.txt", std::string("a\0b\n", 4)), "test file"),
            std::string("a\0b\n", 4));
}

TEST(InputFile, EachKindOfNonFileIsNamed) {
  TempDir dir;
  const std::string d = dir.path().string();
  EXPECT_EQ(read_error(dir.path()), d + ": cannot open test file: it is a directory, not a file");
  const std::filesystem::path fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Refused without opening it: opening a FIFO for reading would block.
  EXPECT_EQ(
      read_error(fifo),
      fifo.string() + ": cannot open test file: it is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(read_error("/dev/null"),
            "/dev/null: cannot open test file: it is a device, not a "
            "regular file");
  EXPECT_EQ(read_error(dir.file("absent")),
            dir.file("absent").string() + ": cannot open test file: no such file");
  const std::filesystem::path file = dir.write("f", "x");
  EXPECT_EQ(read_error(file / "below"), (file / "below").string() +
                                            ": cannot open test file: a component of the path is "
                                            "not a directory");
}

// Found by fuzzing: a name too long made std::filesystem::exists throw filesystem_error, which
// escaped as std::terminate. The reason function never throws and names each case.
TEST(InputFile, UnreadableFileReasonNamesLongNamesAndNulBytesWithoutThrowing) {
  TempDir dir;
  const std::filesystem::path file = dir.write("f.txt", "x");
  EXPECT_EQ(unreadable_file_reason(file), "");
  EXPECT_EQ(unreadable_file_reason(dir.path()), "it is a directory, not a file");
  EXPECT_EQ(unreadable_file_reason(dir.file("absent")), "no such file");
  EXPECT_EQ(unreadable_file_reason(dir.file(std::string(300, 'a'))), "the file name is too long");
  // A NUL cuts the name short for the system: "f.txt\0junk" must not read f.txt.
  EXPECT_EQ(unreadable_file_reason(file.string() + std::string(1, '\0') + "junk"),
            "the path holds a NUL byte");
  EXPECT_EQ(read_error(file.string() + std::string(1, '\0') + "junk"),
            file.string() + "\\x00junk: cannot open test file: the path holds a NUL byte");
}

TEST(InputFile, ASymbolicLinkIsFollowedAndALoopIsNamed) {
  TempDir dir;
  const std::filesystem::path target = dir.write("target.txt", "content");
  std::filesystem::create_symlink(target, dir.file("link"));
  EXPECT_EQ(read_input_text(dir.file("link"), "test file"), "content");
  std::filesystem::create_symlink(dir.file("b"), dir.file("a"));
  std::filesystem::create_symlink(dir.file("a"), dir.file("b"));
  EXPECT_EQ(read_error(dir.file("a")),
            dir.file("a").string() +
                ": cannot open test file: too many levels of symbolic links (a symbolic link "
                "loop?)");
}

TEST(InputFile, AnUnreadableFileIsNamed) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  TempDir dir;
  const std::filesystem::path file = dir.write("secret", "x");
  ASSERT_EQ(::chmod(file.c_str(), 0), 0);
  EXPECT_EQ(read_error(file), file.string() + ": cannot open test file: permission denied");
}

TEST(InputFile, TooLargeIsRefused) {
  TempDir dir;
  const std::filesystem::path file = dir.write("big", std::string((2 << 20) + 1, 'x'));
  EXPECT_EQ(read_error(file, 2 << 20), file.string() + ": test file is larger than 2 MiB");
}

TEST(InputFile, Utf16And32AreRefusedByTheirByteOrderMarks) {
  TempDir dir;
  const auto refused = [&](const std::string& bytes) {
    return read_error(dir.write("t", bytes)).substr(dir.file("t").string().size());
  };
  EXPECT_EQ(refused(std::string("\xFF\xFEx\0", 4)),
            ": test file is UTF-16 (byte-order mark FF FE): UTF-16 is not supported, save it as "
            "UTF-8");
  EXPECT_EQ(refused("\xFE\xFF"),
            ": test file is UTF-16 (byte-order mark FE FF): UTF-16 is not "
            "supported, save it as UTF-8");
  EXPECT_EQ(refused(std::string("\xFF\xFE\0\0", 4)),
            ": test file is UTF-32 (byte-order mark FF FE 00 00): UTF-32 is not supported, save "
            "it as UTF-8");
  EXPECT_EQ(without_utf8_bom("\xEF\xBB\xBFgrasp"), "grasp");
  EXPECT_EQ(without_utf8_bom("grasp"), "grasp");
}

TEST(InputFile, ANulByteInALineIsRefusedWithItsColumn) {
  try {
    reject_nul_bytes(std::string("ab\0c", 4), "f.csv", 7);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.csv:7: NUL byte at column 3: the file is binary or UTF-16 (save it as UTF-8 "
              "text)");
  }
  EXPECT_NO_THROW(reject_nul_bytes("abc", "f.csv", 7));
}

TEST(QuotedForMessage, ShortPrintableTextIsQuotedAsIs) {
  EXPECT_EQ(quoted_for_message("thumb"), "'thumb'");
  EXPECT_EQ(quoted_for_message("r\xC3\xA9sum\xC3\xA9"), "'r\xC3\xA9sum\xC3\xA9'");
}

TEST(QuotedForMessage, ControlBytesAndInvalidUtf8AreEscaped) {
  EXPECT_EQ(quoted_for_message(std::string("a\0b\x1b[31m\n\r\x7f", 11)),
            "'a\\x00b\\x1B[31m\\x0A\\x0D\\x7F'");
  EXPECT_EQ(quoted_for_message("\xFF\xC3"), "'\\xFF\\xC3'");  // not UTF-8, truncated
  EXPECT_EQ(quoted_for_message("\xC2\x9B"
                               "2J"),
            "'\\xC2\\x9B2J'");                                         // C1 control sequence
  EXPECT_EQ(quoted_for_message("\xED\xA0\x80"), "'\\xED\\xA0\\x80'");  // a surrogate
}

TEST(QuotedForMessage, LongTextIsCutAfter60CharactersWithItsLength) {
  EXPECT_EQ(quoted_for_message(std::string(60, 'x')), "'" + std::string(60, 'x') + "'");
  EXPECT_EQ(quoted_for_message(std::string(10 << 20, 'x')),
            "'" + std::string(60, 'x') + "...' (10485760 bytes)");
  // Characters, not bytes: a multi-byte character is never split.
  std::string accents;
  for (int i = 0; i < 61; ++i) accents += "\xC3\xA9";
  EXPECT_EQ(quoted_for_message(accents), "'" + accents.substr(0, 120) + "...' (122 bytes)");
}

TEST(InputErrorMessage, EveryPartIsEscapedAndTheFieldCut) {
  const InputError e("dir/\x1b]0;x\x07.csv", 3, std::string(1000, 'f') + "\n",
                     "bad value '\x1b[2J'\n");
  EXPECT_EQ(std::string(e.what()), "dir/\\x1B]0;x\\x07.csv:3: field '" + std::string(60, 'f') +
                                       "...' (1001 bytes): bad value '\\x1B[2J'\\x0A");
  EXPECT_EQ(e.field(), std::string(1000, 'f') + "\n");  // the raw name stays available
}

}  // namespace
}  // namespace gwsweep
