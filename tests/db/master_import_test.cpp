#include "recto/db/master_import.h"

#include <sys/stat.h>

#include "import_fixture.h"
#include "recto/core/sha256.h"

namespace recto::db {
namespace {
namespace fs = std::filesystem;
using Kind = ImportItem::Kind;

TEST_F(ImportFixture, ImportsCopiesHashedReadOnlyWithExifAndOneEvent) {
  const auto files = makePhotos(3);
  auto report = importMasters(*book, "A1r", files, {}, JobContext::none());
  ASSERT_TRUE(report.isOk()) << report.error().message;
  EXPECT_EQ(report->imported, 3);
  EXPECT_EQ(report->rejected, 0);
  const auto images = book->catalogue().images();
  ASSERT_EQ(images.size(), 3u);
  std::vector<std::string> hashes;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const ImageRecord& r = images[i];
    const fs::path master = book->resolve(r.path);
    EXPECT_EQ(r.path, "masters/A1r/" + files[i].filename().string());
    EXPECT_EQ(r.sha256, *sha256File(files[i])) << "row hash is the source's hash";
    EXPECT_EQ(*sha256File(master), r.sha256) << "master is byte-identical";
    EXPECT_EQ(r.bytes, std::int64_t(fs::file_size(files[i])));
    EXPECT_EQ(r.width, 320);
    EXPECT_EQ(r.height, 240);
    EXPECT_EQ(r.model, "Canon EOS 5D Mark III");
    EXPECT_NEAR(r.focalLengthMm.value_or(0), 50.0, 1e-6);
    EXPECT_EQ(r.iso.value_or(0), 200);
    EXPECT_EQ(r.role, ImageRole::CloseUp);
    struct stat st {};
    ASSERT_EQ(::stat(master.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0222, 0u) << r.path << " is writable";
    hashes.push_back(r.sha256);
  }
  EventFilter f;
  f.type = "import";
  const auto events = book->catalogue().events(f);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].outcome, Outcome::Success);
  EXPECT_EQ(events[0].inputHashes, hashes);
  EXPECT_EQ(events[0].outputHashes, hashes);
  EXPECT_EQ(events[0].sideId, book->catalogue().findSide("A1r")->id);
  EXPECT_EQ(book->catalogue().findSide("A1r")->status, SideStatus::Captured);
  const auto sessions = book->catalogue().captureSessions(book->catalogue().findSide("A1r")->id);
  ASSERT_EQ(sessions.size(), 1u);
  EXPECT_EQ(sessions[0].cameraBody, "Canon Canon EOS 5D Mark III");
  EXPECT_EQ(images[0].sessionId, sessions[0].id);
}

TEST_F(ImportFixture, DuplicatesAreSkippedAndReported) {
  const auto files = makePhotos(2);
  ASSERT_TRUE(importMasters(*book, "A1r", files, {}, JobContext::none()).isOk());
  // The same content under another name, into another side, and twice in one batch.
  fs::copy_file(files[0], dir / "photos" / "copy.jpg");
  auto again = importMasters(*book, "A1v", {dir / "photos" / "copy.jpg", files[1], files[1]}, {}, JobContext::none());
  ASSERT_TRUE(again.isOk());
  EXPECT_EQ(again->imported, 0);
  EXPECT_EQ(again->duplicates, 3);
  EXPECT_NE(again->items[0].message.find("masters/A1r/IMG_1001.JPG"), std::string::npos) << again->items[0].message;
  EXPECT_EQ(book->catalogue().images().size(), 2u);
  EXPECT_EQ(book->catalogue().findSide("A1v")->status, SideStatus::New);
  // The event says why nothing was imported (events are listed newest first).
  EventFilter f;
  f.type = "import";
  const std::string message = book->catalogue().events(f).at(0).message;
  EXPECT_EQ(message, "imported 0 of 3 files into A1v (3 already in the book)");
}

TEST_F(ImportFixture, BadFilesAreRejectedOneByOneAndChangeNothing) {
  auto good = makePhotos(1);
  test::writeFile(dir / "photos" / "empty.jpg", "");
  test::writeFile(dir / "photos" / "text.jpg", "hello");
  const std::string whole = test::readFile(good[0]);
  test::writeFile(dir / "photos" / "cut.jpg", whole.substr(0, whole.size() / 2));
  std::vector<fs::path> sources = {dir / "photos" / "empty.jpg", dir / "photos" / "text.jpg",
                                   dir / "photos" / "cut.jpg", dir / "photos" / "missing.jpg", good[0]};
  auto report = importMasters(*book, "A1r", sources, {}, JobContext::none());
  ASSERT_TRUE(report.isOk());
  EXPECT_EQ(report->imported, 1);
  EXPECT_EQ(report->rejected, 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(report->items[std::size_t(i)].kind, Kind::Rejected);
    EXPECT_NE(report->items[std::size_t(i)].message.find(sources[std::size_t(i)].filename().string()), std::string::npos);
  }
  // Only the good file reached masters/.
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(book->mastersDir())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  EventFilter f;
  f.type = "import";
  EXPECT_EQ(book->catalogue().events(f).at(0).outcome, Outcome::Partial);
  EXPECT_EQ(book->catalogue().events(f).at(0).message, "imported 1 of 5 files into A1r (4 rejected)");
}

TEST_F(ImportFixture, UnknownSideFailsBeforeAnyCopy) {
  auto files = makePhotos(1);
  auto report = importMasters(*book, "Z9r", files, {}, JobContext::none());
  ASSERT_FALSE(report.isOk());
  EXPECT_EQ(report.error().code, ErrorCode::NotFound);
  EXPECT_TRUE(fs::is_empty(book->mastersDir()));
}

TEST_F(ImportFixture, SameNameDifferentContentGetsANewName) {
  auto first = makePhotos(1, 1);
  ASSERT_TRUE(importMasters(*book, "A1r", first, {}, JobContext::none()).isOk());
  fs::create_directories(dir / "other");
  test::writePhoto(dir / "other" / first[0].filename(), 320, 240, 77);
  auto second = importMasters(*book, "A1r", {dir / "other" / first[0].filename()}, {}, JobContext::none());
  ASSERT_TRUE(second.isOk());
  ASSERT_EQ(second->imported, 1);
  EXPECT_EQ(second->items[0].image->path, "masters/A1r/IMG_1001-2.JPG");
  EXPECT_EQ(*sha256File(first[0]), book->catalogue().imageByPath("masters/A1r/IMG_1001.JPG")->sha256);
}

TEST_F(ImportFixture, StoppingKeepsWhatWasImported) {
  auto files = makePhotos(5);
  StopToken stop;
  int seen = 0;
  JobContext context([&](double, std::string_view) {
    if (++seen == 3) stop.requestStop();  // while the third file is being imported
  }, &stop);
  auto report = importMasters(*book, "A1r", files, {}, context);
  ASSERT_TRUE(report.isOk());
  EXPECT_TRUE(report->cancelled);
  EXPECT_EQ(report->imported, 3);
  EXPECT_EQ(book->catalogue().images().size(), 3u);
  EventFilter f;
  f.type = "import";
  EXPECT_EQ(book->catalogue().events(f).at(0).outcome, Outcome::Partial);
}

TEST_F(ImportFixture, AFolderExpandsToItsPhotographsOnly) {
  makePhotos(3);
  test::writeFile(dir / "photos" / "notes.txt", "lighting: 3 softboxes");
  test::writeFile(dir / "photos" / ".hidden.jpg", "x");
  auto files = expandImportSources({dir / "photos"});
  ASSERT_TRUE(files.isOk());
  EXPECT_EQ(files->size(), 3u);
  EXPECT_TRUE(std::is_sorted(files->begin(), files->end()));
}

TEST_F(ImportFixture, RoleAndSessionDetailsAreRecorded) {
  auto files = makePhotos(1);
  ImportOptions options;
  options.role = ImageRole::Overview;
  options.operatorName = "E. Photographer";
  options.lighting = "3 diffuse lights";
  auto report = importMasters(*book, "A1r", files, options, JobContext::none());
  ASSERT_TRUE(report.isOk());
  EXPECT_EQ(book->catalogue().images().at(0).role, ImageRole::Overview);
  const auto session = book->catalogue().captureSessions(book->catalogue().findSide("A1r")->id).at(0);
  EXPECT_EQ(session.operatorName, "E. Photographer");
  EXPECT_EQ(session.lighting, "3 diffuse lights");
  EXPECT_EQ(session.lens, "EF24-105mm f/4L IS USM");
}

}  // namespace
}  // namespace recto::db
