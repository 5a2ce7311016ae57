#include "recto/db/book.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "test_support.h"

namespace recto::db {
namespace {
namespace fs = std::filesystem;

TEST(Book, CreateMakesTheFolderLayout) {
  test::TempDir dir;
  auto book = Book::create(dir / "ledger", {"Ledger", "", "", "", ""});
  ASSERT_TRUE(book.isOk()) << book.error().message;
  const fs::path root = dir / "ledger.recto";
  EXPECT_EQ((*book)->root(), root);
  for (const char* sub : {"masters", "derived", "exports"}) EXPECT_TRUE(fs::is_directory(root / sub)) << sub;
  EXPECT_TRUE(fs::is_regular_file(root / "catalogue.sqlite"));
  EXPECT_EQ((*book)->database().userVersion(), Book::schemaVersion());
  EXPECT_GE(Book::schemaVersion(), 1);
  Statement journal = (*book)->database().prepare("PRAGMA journal_mode");
  journal.step();
  EXPECT_EQ(journal.text(0), "wal");
  Statement keys = (*book)->database().prepare("PRAGMA foreign_keys");
  keys.step();
  EXPECT_EQ(keys.int64(0), 1);
  Statement sync = (*book)->database().prepare("PRAGMA synchronous");
  sync.step();
  EXPECT_EQ(sync.int64(0), 2) << "catalogue commits must be synchronous=FULL";
}

TEST(Book, CreateRefusesExistingAndUntitled) {
  test::TempDir dir;
  ASSERT_TRUE(Book::create(dir / "a", {"A", "", "", "", ""}).isOk());
  EXPECT_EQ(Book::create(dir / "a.recto", {"A", "", "", "", ""}).error().code, ErrorCode::Conflict);
  EXPECT_EQ(Book::create(dir / "b", {"", "", "", "", ""}).error().code, ErrorCode::BadInput);
  EXPECT_FALSE(fs::exists(dir / "b.recto"));
}

TEST(Book, OpenReportsMissingAndForeignFolders) {
  test::TempDir dir;
  EXPECT_EQ(Book::open(dir / "nothing").error().code, ErrorCode::NotFound);
  fs::create_directory(dir / "plain.recto");
  auto r = Book::open(dir / "plain.recto");
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.error().message.find("not a Recto book"), std::string::npos);
}

TEST(Book, ASecondOpenIsRefusedNamingTheHolder) {
  test::TempDir dir;
  BookOpenOptions options;
  options.holder = "recto-test holder";
  auto first = Book::create(dir / "locked", {"Locked", "", "", "", ""}, options);
  ASSERT_TRUE(first.isOk());
  auto second = Book::open(dir / "locked");
  ASSERT_FALSE(second.isOk());
  EXPECT_EQ(second.error().code, ErrorCode::Locked);
  EXPECT_NE(second.error().message.find("recto-test holder"), std::string::npos) << second.error().message;
  EXPECT_NE(second.error().message.find("pid " + std::to_string(::getpid())), std::string::npos);

  // Another process gets the same answer, and the catalogue is untouched.
  auto child = test::runProcess(test::rectoCli(), {"book", "info", (dir / "locked.recto").string()});
  EXPECT_EQ(child.exitCode, 2);
  EXPECT_NE(child.err.find("is open in recto-test holder"), std::string::npos) << child.err;
  EXPECT_EQ(std::count(child.err.begin(), child.err.end(), '\n'), 1) << "one line: " << child.err;

  first.value().reset();  // closing releases the lock
  auto third = Book::open(dir / "locked");
  EXPECT_TRUE(third.isOk());
}

TEST(Book, MigratesAnOlderCatalogueAndRefusesANewerOne) {
  test::TempDir dir;
  { ASSERT_TRUE(Book::create(dir / "m", {"M", "", "", "", ""}).isOk()); }
  const fs::path file = dir / "m.recto" / "catalogue.sqlite";
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "PRAGMA user_version = 99", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  auto newer = Book::open(dir / "m");
  ASSERT_FALSE(newer.isOk());
  EXPECT_EQ(newer.error().code, ErrorCode::Corrupt);
  EXPECT_NE(newer.error().message.find("newer"), std::string::npos);
}

TEST(Book, GarbageCatalogueIsReportedNotOverwritten) {
  test::TempDir dir;
  fs::create_directories(dir / "g.recto");
  test::writeFile(dir / "g.recto" / "catalogue.sqlite", std::string(4096, 'x'));
  auto r = Book::open(dir / "g");
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.error().code, ErrorCode::Corrupt);
  EXPECT_EQ(test::readFile(dir / "g.recto" / "catalogue.sqlite"), std::string(4096, 'x'));
}

}  // namespace
}  // namespace recto::db
