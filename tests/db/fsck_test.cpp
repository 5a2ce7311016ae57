#include "recto/db/fsck.h"

#include "import_fixture.h"
#include "recto/db/master_import.h"

namespace recto::db {
namespace {
namespace fs = std::filesystem;
using K = FsckProblem::Kind;

int count(const FsckReport& r, K kind) {
  return int(std::count_if(r.problems.begin(), r.problems.end(), [&](const FsckProblem& p) { return p.kind == kind; }));
}

TEST_F(ImportFixture, FsckPassesACleanBook) {
  ASSERT_TRUE(importMasters(*book, "A1r", makePhotos(3), {}, JobContext::none()).isOk());
  auto report = checkBook(*book, JobContext::none());
  ASSERT_TRUE(report.isOk());
  EXPECT_TRUE(report->ok()) << report->problems.front().message;
  EXPECT_EQ(report->imagesChecked, 3);
  EventFilter f;
  f.type = "fsck";
  EXPECT_EQ(book->catalogue().events(f).at(0).outcome, Outcome::Success);
}

TEST_F(ImportFixture, FsckFindsTamperingMissingOrphansAndTemporaries) {
  ASSERT_TRUE(importMasters(*book, "A1r", makePhotos(3), {}, JobContext::none()).isOk());
  const auto images = book->catalogue().images();
  // Tamper with one master (same size, one byte changed), delete another.
  const fs::path tampered = book->resolve(images[0].path);
  fs::permissions(tampered, fs::perms::owner_write, fs::perm_options::add);
  std::string bytes = test::readFile(tampered);
  bytes[bytes.size() / 2] ^= 0x01;
  test::writeFile(tampered, bytes);
  fs::remove(book->resolve(images[1].path));
  test::writeFile(book->mastersDir() / "A1r" / "stray.jpg", "x");
  test::writeFile(book->mastersDir() / "A1r" / ".recto-tmp-123-IMG.JPG", "x");

  auto report = checkBook(*book, JobContext::none());
  ASSERT_TRUE(report.isOk());
  EXPECT_FALSE(report->ok());
  EXPECT_EQ(count(*report, K::HashMismatch), 1);
  EXPECT_EQ(count(*report, K::Writable), 1);
  EXPECT_EQ(count(*report, K::MissingFile), 1);
  EXPECT_EQ(count(*report, K::Orphan), 1);
  EXPECT_EQ(count(*report, K::StaleTemporary), 1);
  EXPECT_EQ(count(*report, K::SizeMismatch), 0);
  EXPECT_EQ(report->problems.size(), 5u);
  EventFilter f;
  f.type = "fsck";
  EXPECT_EQ(book->catalogue().events(f).at(0).outcome, Outcome::Failure);
}

}  // namespace
}  // namespace recto::db
