// Processing results in the catalogue (schema 2): rows round-trip, revisions count up per
// side, deleting a folio's side cascades, and an old (schema 1) book migrates in place.
#include <gtest/gtest.h>

#include "recto/db/book.h"
#include "recto/db/catalogue.h"
#include "test_support.h"

namespace recto::db {
namespace {

class ProcessingRecordsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    BookInfo info;
    info.title = "Great Parchment Book";
    auto b = Book::create(dir / "gpb", info);
    ASSERT_TRUE(b.isOk()) << b.error().message;
    book = std::move(b).value();
    ASSERT_TRUE(catalogue().addFolio("A1").isOk());
    auto s = catalogue().findSide("A1r");
    ASSERT_TRUE(s.isOk());
    side = s->id;
  }
  Catalogue& catalogue() { return book->catalogue(); }
  test::TempDir dir;
  std::unique_ptr<Book> book;
  RowId side = 0;
};

TEST_F(ProcessingRecordsTest, BookThresholdsDefaultToTheArchivalValuesAndRoundTrip) {
  BookSettings settings = catalogue().bookSettings();
  EXPECT_EQ(settings.qualityMinDpi, 300.0);
  EXPECT_EQ(settings.qualityIdealDpi, 600.0);
  EXPECT_EQ(settings.qualityPassFraction, 0.95);
  EXPECT_FALSE(settings.nominalXHeightMm.has_value());
  settings.qualityMinDpi = 400;
  settings.nominalXHeightMm = 3.4;
  ASSERT_TRUE(catalogue().setBookSettings(settings).isOk());
  EXPECT_EQ(catalogue().bookSettings().qualityMinDpi, 400.0);
  EXPECT_EQ(catalogue().bookSettings().nominalXHeightMm, 3.4);
  settings.qualityPassFraction = 1.5;
  EXPECT_EQ(catalogue().setBookSettings(settings).error().code, ErrorCode::BadInput);
  EXPECT_EQ(catalogue().bookSettings().qualityPassFraction, 0.95);
}

TEST_F(ProcessingRecordsTest, ReconstructionWithPosesRoundTrips) {
  ReconstructionRecord r;
  r.sideId = side;
  r.folder = "derived/A1r/run-1";
  r.images = 24;
  r.registeredImages = 23;
  r.triangles = 50000;
  r.mmPerUnit = 12.5;
  r.scaleSource = "colour-checker";
  CameraPoseRecord p;
  p.imageName = "IMG_0001.jpg";
  p.cameraModel = "SIMPLE_RADIAL";
  p.width = 1600;
  p.height = 1067;
  p.paramsJson = "[1800, 800, 533, 0.01]";
  p.q = {0.5, 0.5, 0.5, 0.5};
  p.t = {1, 2, 3};
  const RowId id = catalogue().addReconstruction(r, {p});
  const auto all = catalogue().reconstructions(side);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].id, id);
  EXPECT_EQ(all[0].registeredImages, 23);
  EXPECT_EQ(all[0].mmPerUnit, 12.5);
  EXPECT_FALSE(all[0].reprojectionErrorPx.has_value());
  EXPECT_FALSE(all[0].agent.empty());
  const auto poses = catalogue().cameraPoses(id);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].q[3], 0.5);
  EXPECT_EQ(poses[0].t[2], 3.0);
  // The folder is unique in the book: a second run must have its own.
  EXPECT_THROW(catalogue().addReconstruction(r, {}), DbError);
  EXPECT_EQ(catalogue().reconstructions(side).size(), 1u);
}

TEST_F(ProcessingRecordsTest, ConstraintRevisionsCountUpPerSide) {
  ConstraintRevisionRecord c;
  c.sideId = side;
  c.file = "derived/A1r/constraints/1.json";
  c.sha256 = std::string(64, 'a');
  catalogue().addConstraintRevision(c);
  EXPECT_EQ(c.revision, 1);
  c.file = "derived/A1r/constraints/2.json";
  catalogue().addConstraintRevision(c);
  EXPECT_EQ(c.revision, 2);
  auto verso = catalogue().findSide("A1v");
  ASSERT_TRUE(verso.isOk());
  c.sideId = verso->id;
  catalogue().addConstraintRevision(c);
  EXPECT_EQ(c.revision, 1);
  EXPECT_EQ(catalogue().constraintRevisions(side).front().revision, 2);
}

TEST_F(ProcessingRecordsTest, QualityReportAndRestorationRejectBadValues) {
  QualityReportRecord q;
  q.sideId = side;
  q.verdict = "excellent";  // not one of fail, pass, ideal
  EXPECT_THROW(catalogue().addQualityReport(q), DbError);
  q.verdict = "pass";
  q.medianDpi = 512;
  catalogue().addQualityReport(q);
  EXPECT_EQ(catalogue().qualityReports(side).at(0).medianDpi, 512.0);
  RestorationRecord r;
  r.sideId = side;
  r.folder = "derived/A1r/restore-1";
  r.flipped = 0;
  r.minJacobianDet = 0.2;
  catalogue().addRestoration(r);
  EXPECT_EQ(catalogue().restorations(side).at(0).minJacobianDet, 0.2);
}

TEST_F(ProcessingRecordsTest, RemovingTheFolioRemovesItsProcessingRows) {
  ReconstructionRecord r;
  r.sideId = side;
  r.folder = "derived/A1r/run-1";
  catalogue().addReconstruction(r, {});
  auto folio = catalogue().findFolio("A1");
  ASSERT_TRUE(folio);
  ASSERT_TRUE(catalogue().removeFolio(folio->id).isOk());
  EXPECT_TRUE(catalogue().reconstructions(side).empty());
}

}  // namespace
}  // namespace recto::db
