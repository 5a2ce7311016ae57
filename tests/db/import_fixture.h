#pragma once
// A book with folio A1 and a folder of generated photographs, for import and fsck tests.
#include <gtest/gtest.h>

#include <memory>

#include "recto/db/book.h"
#include "test_support.h"

namespace recto::db {

class ImportFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    auto b = Book::create(dir / "book", {"Test book", "", "", "", ""});
    ASSERT_TRUE(b.isOk()) << b.error().message;
    book = std::move(b).value();
    ASSERT_TRUE(book->catalogue().addFolio("A1").isOk());
    std::filesystem::create_directories(dir / "photos");
  }
  /// Writes `count` distinct photographs photos/IMG_000k.JPG and returns their paths.
  std::vector<std::filesystem::path> makePhotos(int count, int firstSeed = 1) {
    std::vector<std::filesystem::path> files;
    for (int i = 0; i < count; ++i) {
      const auto path = dir / "photos" / ("IMG_" + std::to_string(1000 + firstSeed + i) + ".JPG");
      test::writePhoto(path, 320, 240, std::uint32_t(firstSeed + i));
      files.push_back(path);
    }
    return files;
  }
  test::TempDir dir;
  std::unique_ptr<Book> book;
};

}  // namespace recto::db
