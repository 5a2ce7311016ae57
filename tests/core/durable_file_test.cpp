#include "recto/core/durable_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "recto/core/sha256.h"
#include "test_support.h"

namespace recto {
namespace {
namespace fs = std::filesystem;

TEST(DurableFile, CopyHashesAndLeavesNoTemporary) {
  test::TempDir dir;
  test::writeFile(dir / "a.bin", "parchment");
  auto copied = copyFileDurably(dir / "a.bin", dir / "b.bin", /*readOnly=*/true);
  ASSERT_TRUE(copied.isOk()) << copied.error().message;
  EXPECT_EQ(copied->bytes, 9u);
  EXPECT_EQ(copied->sha256, sha256Hex("parchment"));
  EXPECT_EQ(test::readFile(dir / "b.bin"), "parchment");
  struct stat st {};
  ASSERT_EQ(::stat((dir / "b.bin").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0222, 0u) << "copy must be read-only";
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    ++entries;
    EXPECT_NE(e.path().filename().string().rfind(std::string(kTemporaryPrefix), 0), 0u);
  }
  EXPECT_EQ(entries, 2);
}

TEST(DurableFile, CopyNeverReplacesAnExistingFile) {
  test::TempDir dir;
  test::writeFile(dir / "a.bin", "new");
  test::writeFile(dir / "b.bin", "old");
  auto copied = copyFileDurably(dir / "a.bin", dir / "b.bin");
  ASSERT_FALSE(copied.isOk());
  EXPECT_EQ(copied.error().code, ErrorCode::Conflict);
  EXPECT_EQ(test::readFile(dir / "b.bin"), "old");
}

TEST(DurableFile, MissingSourceIsNotFound) {
  test::TempDir dir;
  auto copied = copyFileDurably(dir / "nope", dir / "b.bin");
  ASSERT_FALSE(copied.isOk());
  EXPECT_EQ(copied.error().code, ErrorCode::NotFound);
  EXPECT_FALSE(fs::exists(dir / "b.bin"));
}

TEST(DurableFile, WriteReplacesAtomically) {
  test::TempDir dir;
  ASSERT_TRUE(writeFileDurably(dir / "x.json", "{\"a\":1}").isOk());
  ASSERT_TRUE(writeFileDurably(dir / "x.json", "{\"a\":2}").isOk());
  EXPECT_EQ(test::readFile(dir / "x.json"), "{\"a\":2}");
  EXPECT_FALSE(writeFileDurably(dir / "no-such-dir" / "x.json", "x").isOk());
}

}  // namespace
}  // namespace recto
