// SHA-256 fingerprints: the published test vectors of FIPS 180-2 (so a file's recorded hash is
// the one `sha256sum` prints), a file hashed in pieces equal to its bytes hashed at once, and a
// missing file named in the error.

#include "io/sha256.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

TEST(Sha256, PublishedTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, FileHashedInPiecesEqualsItsBytesHashedAtOnce) {
  testing_support::TempDir dir("sha256");
  // Larger than the 64 KiB read buffer, with every byte value, so pieces and NULs are exercised.
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes.push_back(static_cast<char>((i * 131) & 0xff));
  const std::string path = dir.write("data.bin", bytes).string();
  EXPECT_EQ(sha256_hex_of_file(path), sha256_hex(bytes));
}

TEST(Sha256, MissingFileIsNamed) {
  testing_support::TempDir dir("sha256");
  const std::string path = (dir.path() / "absent.obj").string();
  try {
    static_cast<void>(sha256_hex_of_file(path));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open for hashing", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace gwsweep
