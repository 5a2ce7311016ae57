// QA of a side inside a book (issue 6): `recto-cli quality --book --side` on a reconstruction
// made of a synthetic folio's true mesh and cameras reproduces the analytic DPI that synth
// wrote, records the figures and the verdict, and — with the close-ups over one quarter of the
// sheet taken out — reports that quarter as the region below the threshold.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>

#include "recto/db/book.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/colmap_model.h"
#include "test_support.h"

namespace recto::jobs {
namespace {
namespace fs = std::filesystem;

class QualityJobTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folio_ = new test::TempDir;
    auto synth = test::runProcess(test::rectoCli(), {"synth", "--preset", "shrunk", "--seed", "4", "--out",
                                                     (*folio_ / "set").string(), "--images", "16", "--width", "800",
                                                     "--triangles", "12000"});
    ASSERT_EQ(synth.exitCode, 0) << synth.err;
  }
  static void TearDownTestSuite() {
    delete folio_;
    folio_ = nullptr;
  }
  static fs::path truth() { return *folio_ / "set" / "truth"; }

  // A book with side A1r whose newest reconstruction is the truth with `model`'s cameras.
  fs::path bookWithReconstruction(const reconstruct::SparseModel& model, const std::string& run) {
    const fs::path root = dir / "book.recto";
    if (!fs::exists(root)) {
      EXPECT_EQ(test::runProcess(test::rectoCli(), {"book", "create", root.string(), "--title", "Synthetic"}).exitCode, 0);
      EXPECT_EQ(test::runProcess(test::rectoCli(), {"folio", "add", "--book", root.string(), "A1"}).exitCode, 0);
    }
    auto book = db::Book::open(root);
    EXPECT_TRUE(book.isOk());
    const fs::path folder = (*book)->resolve("derived/A1r/" + run);
    fs::create_directories(folder / "mesh");
    fs::copy_file(truth() / "mesh.ply", folder / "mesh" / "sheet.ply");
    EXPECT_TRUE(reconstruct::writeColmapModelText(folder / "sparse", model).isOk());
    db::ReconstructionRecord record;
    record.sideId = (*book)->catalogue().findSide("A1r")->id;
    record.folder = "derived/A1r/" + run;
    record.images = record.registeredImages = int(model.cameras.size());
    (*book)->catalogue().addReconstruction(record, {});
    return root;
  }

  static double quantile(std::vector<double> values, double q) {
    std::sort(values.begin(), values.end());
    return values[std::size_t(q * double(values.size() - 1))];
  }

  static test::TempDir* folio_;
  test::TempDir dir;
};
test::TempDir* QualityJobTest::folio_ = nullptr;

TEST_F(QualityJobTest, SideReportMatchesTheTruthAndIsRecorded) {
  auto model = reconstruct::readColmapModel(truth());
  ASSERT_TRUE(model.isOk());
  const fs::path book = bookWithReconstruction(*model, "reconstruction-truth");
  auto run = test::runProcess(test::rectoCli(), {"quality", "--book", book.string(), "--side", "A1r", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  const fs::path report = json["report"].get<std::string>();
  for (const char* file : {"report.html", "quality.ply", "dpi.png", "anisotropy.png", "dpi-histogram.png"}) {
    EXPECT_TRUE(fs::exists(report.parent_path() / file)) << file;
  }
  auto ours = mesh::readPly(report.parent_path() / "quality.ply");
  auto trueDpi = mesh::readPly(truth() / "dpi.ply");
  ASSERT_TRUE(ours.isOk() && trueDpi.isOk());
  std::vector<double> error;
  for (Eigen::Index v = 0; v < ours->V.rows(); ++v) {
    const double t = trueDpi->vertexScalars.at("dpi")(v), d = ours->vertexScalars.at("dpi")(v);
    if (t > 0 && std::isfinite(d)) error.push_back(std::abs(d - t) / t);
  }
  ASSERT_GT(error.size(), std::size_t(ours->V.rows() / 2));
  EXPECT_LE(quantile(error, 0.5), 0.02);
  EXPECT_LE(quantile(error, 0.95), 0.05);

  // Recorded: the report row, its event and the side's status follow the verdict.
  std::vector<db::QualityReportRecord> reports;
  {
    auto opened = db::Book::open(book);  // closed again before the next command opens the book
    ASSERT_TRUE(opened.isOk());
    db::Catalogue& catalogue = (*opened)->catalogue();
    const db::Side side = *catalogue.findSide("A1r");
    reports = catalogue.qualityReports(side.id);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(reports[0].verdict, json["most_weighted_camera"]["verdict"].get<std::string>());
    EXPECT_NEAR(reports[0].medianDpi, json["most_weighted_camera"]["median_dpi"].get<double>(), 1e-9);
    EXPECT_EQ(side.status, reports[0].verdict == "fail" ? db::SideStatus::QaFailed : db::SideStatus::QaPassed);
    db::EventFilter filter;
    filter.type = "quality";
    EXPECT_EQ(catalogue.events(filter).size(), 1u);
  }

  auto all = test::runProcess(test::rectoCli(), {"quality", "--book", book.string(), "--all", "--json"});
  ASSERT_EQ(all.exitCode, 0) << all.err;
  const auto table = nlohmann::json::parse(all.out)["sides"];
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[0]["side"], "A1r");
  EXPECT_EQ(table[0]["verdict"], reports[0].verdict);
  EXPECT_FALSE(table[1].contains("verdict")) << "A1v has no QA yet";
}

TEST_F(QualityJobTest, RemovedCloseUpsShowAsTheRegionBelowThreshold) {
  auto model = reconstruct::readColmapModel(truth());
  ASSERT_TRUE(model.isOk());
  // Close-ups: the cameras nearer the sheet than the median; drop those aimed at the quarter
  // x < 0, y > 0 (the page's top left in the table frame).
  std::vector<double> heights;
  for (const auto& c : model->cameras) heights.push_back(c.centre().z());
  const double median = quantile(heights, 0.5);
  reconstruct::SparseModel fewer = *model;
  fewer.cameras.clear();
  int removed = 0;
  for (const auto& c : model->cameras) {
    const Eigen::Vector3d o = c.centre(), d = c.viewDirection();
    const Eigen::Vector3d hit = o - d * (o.z() / d.z());
    const bool closeUp = o.z() < median;
    if (closeUp && hit.x() < 0 && hit.y() > 0) {
      ++removed;
      continue;
    }
    fewer.cameras.push_back(c);
  }
  ASSERT_GE(removed, 1) << "the rig has close-ups over that quarter";

  // The threshold: the full set's 10th-percentile DPI in that quarter, so that the quarter
  // passes with its close-ups and must fail without them.
  const fs::path book = bookWithReconstruction(*model, "reconstruction-all");
  auto full = test::runProcess(test::rectoCli(), {"quality", "--book", book.string(), "--side", "A1r", "--json"});
  ASSERT_EQ(full.exitCode, 0) << full.err;
  auto fullPly = mesh::readPly(fs::path(nlohmann::json::parse(full.out)["report"].get<std::string>()).parent_path() /
                               "quality.ply");
  ASSERT_TRUE(fullPly.isOk());
  std::vector<double> quarter;
  for (Eigen::Index v = 0; v < fullPly->V.rows(); ++v) {
    const double d = fullPly->vertexScalars.at("dpi")(v);
    if (fullPly->V(v, 0) < 0 && fullPly->V(v, 1) > 0 && std::isfinite(d)) quarter.push_back(d);
  }
  ASSERT_FALSE(quarter.empty());
  const double threshold = quantile(quarter, 0.1);
  {
    auto opened = db::Book::open(book);
    ASSERT_TRUE(opened.isOk());
    db::BookSettings settings = (*opened)->catalogue().bookSettings();
    settings.qualityMinDpi = threshold;
    settings.qualityIdealDpi = threshold * 2;
    ASSERT_TRUE((*opened)->catalogue().setBookSettings(settings).isOk());
  }
  bookWithReconstruction(fewer, "reconstruction-fewer");
  auto partial = test::runProcess(test::rectoCli(), {"quality", "--book", book.string(), "--side", "A1r", "--json"});
  ASSERT_EQ(partial.exitCode, 0) << partial.err;
  const auto regions = nlohmann::json::parse(partial.out)["worst_regions"];
  ASSERT_FALSE(regions.empty()) << "the quarter without its close-ups falls below " << threshold << " DPI";
  const auto centre = regions[0]["centre_mm"];
  EXPECT_LT(centre[0].get<double>(), 0.0) << "the largest region is in the left half";
  EXPECT_GT(centre[1].get<double>(), 0.0) << "and in the top half";
  EXPECT_GT(regions[0]["area_mm2"].get<double>(), 1000.0);
}

}  // namespace
}  // namespace recto::jobs
