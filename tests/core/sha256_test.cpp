#include "recto/core/sha256.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace recto {
namespace {

// FIPS 180-4 / NIST CAVP example vectors.
TEST(Sha256, MatchesNistVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalEqualsOneShotAtEveryBlockBoundary) {
  std::string text;
  for (int i = 0; i < 300; ++i) text.push_back(char('a' + i % 26));
  for (std::size_t split : {0u, 1u, 55u, 56u, 63u, 64u, 65u, 128u, 299u}) {
    Sha256 h;
    h.update(text.substr(0, split));
    h.update(text.substr(split));
    EXPECT_EQ(h.hexDigest(), sha256Hex(text)) << "split at " << split;
  }
}

TEST(Sha256, FileHashEqualsMemoryHash) {
  test::TempDir dir;
  std::string bytes(3 * 1024 * 1024 + 17, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i * 2654435761u >> 13);
  test::writeFile(dir / "f.bin", bytes);
  auto hash = sha256File(dir / "f.bin");
  ASSERT_TRUE(hash.isOk());
  EXPECT_EQ(*hash, sha256Hex(bytes));
  EXPECT_FALSE(sha256File(dir / "missing").isOk());
}

}  // namespace
}  // namespace recto
