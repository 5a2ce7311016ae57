// Metric scale: triangulation and similarities against analytic cameras; the colour checker of a
// small synthetic folio, whose true cameras scaled by a known factor play the SfM model.
#include "recto/reconstruct/metric_scale.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "recto/synth/synthesize.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {
namespace fs = std::filesystem;

// A camera at `centre` looking at the origin, RADIAL model.
Camera lookingAtOrigin(const Eigen::Vector3d& centre, int id) {
  Camera c;
  c.imageId = id;
  c.imageName = "IMG_" + std::to_string(id) + ".jpg";
  c.intrinsics.model = CameraModel::Radial;
  c.intrinsics.width = 1200;
  c.intrinsics.height = 800;
  c.intrinsics.params = {1500, 600, 400, -0.05, 0.01};
  const Eigen::Vector3d z = (-centre).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Matrix3d R;
  R.row(0) = x.transpose();
  R.row(1) = z.cross(x).transpose();
  R.row(2) = z.transpose();
  c.rotation = Eigen::Quaterniond(R);
  c.translation = -R * centre;
  return c;
}

TEST(MetricScale, TriangulatesThroughDistortionExactly) {
  std::vector<Camera> cams = {lookingAtOrigin({500, 100, 800}, 1), lookingAtOrigin({-300, 400, 700}, 2),
                              lookingAtOrigin({100, -500, 900}, 3)};
  const Eigen::Vector3d X(40, -25, 3);
  std::vector<const Camera*> ptrs;
  std::vector<Eigen::Vector2d> px;
  for (const auto& c : cams) ptrs.push_back(&c), px.push_back(c.project(X));
  double rms = 1;
  auto T = triangulatePoint(ptrs, px, &rms);
  ASSERT_TRUE(T.isOk()) << T.error().message;
  EXPECT_LT((*T - X).norm(), 1e-6);
  EXPECT_LT(rms, 1e-6);
  // One view is not enough; the same camera twice has no baseline.
  EXPECT_FALSE(triangulatePoint({ptrs[0]}, {px[0]}).isOk());
  EXPECT_FALSE(triangulatePoint({ptrs[0], ptrs[0]}, {px[0], px[0]}).isOk());
}

TEST(MetricScale, TwoPointFallbackIsExact) {
  auto s = scaleFromKnownDistance({1, 2, 3}, {4, 6, 3}, 100.0, 0.5);
  ASSERT_TRUE(s.isOk());
  EXPECT_DOUBLE_EQ(s->mmPerUnit, 20.0);
  EXPECT_DOUBLE_EQ(s->relativeUncertainty, 0.005);
  EXPECT_EQ(s->method, "two points");
  EXPECT_EQ(scaleFromKnownDistance({1, 2, 3}, {1, 2, 3}, 100.0).error().code, ErrorCode::BadInput);
  EXPECT_FALSE(scaleFromKnownDistance({0, 0, 0}, {1, 0, 0}, -5.0).isOk());
}

TEST(MetricScale, SimilarityKeepsEveryPixelAndPutsTheTableAtZero) {
  SparseModel model;
  model.cameras = {lookingAtOrigin({500, 100, 800}, 1), lookingAtOrigin({-300, 400, 700}, 2)};
  SparsePoint p;
  p.position = Eigen::Vector3d(10, 20, 5);
  model.points.push_back(p);
  const Eigen::Vector2d before0 = model.cameras[0].project(p.position), before1 = model.cameras[1].project(p.position);
  // Table plane tilted: n = (0.1, −0.2, 1)/|…|, through (0, 0, −3).
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, -0.2, 1).normalized();
  const double d = -n.dot(Eigen::Vector3d(0, 0, -3));
  const Similarity s = metricFrame(7.0, n, d);
  SparseModel moved = model;
  applySimilarity(s, moved);
  EXPECT_LT((moved.cameras[0].project(moved.points[0].position) - before0).norm(), 1e-8);
  EXPECT_LT((moved.cameras[1].project(moved.points[0].position) - before1).norm(), 1e-8);
  // Points on the table land at z = 0, the normal on +z, lengths ×7.
  const Eigen::Vector3d a(0, 0, -3), b = a + 10 * n.unitOrthogonal();
  EXPECT_NEAR(s.apply(a).z(), 0.0, 1e-9);
  EXPECT_NEAR(s.apply(b).z(), 0.0, 1e-9);
  EXPECT_NEAR((s.apply(a + n) - s.apply(a)).normalized().z(), 1.0, 1e-12);
  EXPECT_NEAR((s.apply(b) - s.apply(a)).norm(), 70.0, 1e-9);
  mesh::TriangleMesh m;
  m.V = Eigen::MatrixX3d(1, 3);
  m.V.row(0) = a.transpose();
  m.N = Eigen::MatrixX3d(1, 3);
  m.N.row(0) = n.transpose();
  applySimilarity(s, m);
  EXPECT_NEAR(m.V(0, 2), 0.0, 1e-9);
  EXPECT_NEAR(m.N(0, 2), 1.0, 1e-12);
}

class CheckerFolio : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new recto::test::TempDir();
    synth::SynthOptions o;
    o.preset = synth::Preset::Shrunk;
    o.seed = 3;
    o.images = 8;
    o.width = 1600;
    o.dpi = 100;
    o.triangles = 4000;
    o.threads = 2;
    auto summary = synth::synthesizeFolio(o, dir_->path() / "folio");
    ASSERT_TRUE(summary.isOk()) << summary.error().message;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path folio() { return dir_->path() / "folio"; }
  static recto::test::TempDir* dir_;
};
recto::test::TempDir* CheckerFolio::dir_ = nullptr;

TEST_F(CheckerFolio, ScaleOfTheCheckerWithinAThirdOfAPercent) {
  auto truth = readColmapModel(folio() / "truth");
  ASSERT_TRUE(truth.isOk()) << truth.error().message;
  // "The model": the true cameras and points with every length multiplied by k.
  const double k = 0.0137;
  SparseModel model = *truth;
  Similarity shrink;
  shrink.scale = k;
  applySimilarity(shrink, model);
  CheckerScaleOptions options;
  auto scale = scaleFromColourChecker(model, folio() / "images", options);
  ASSERT_TRUE(scale.isOk()) << scale.error().message;
  const double truthScale = 1.0 / k;
  const double relError = std::abs(scale->mmPerUnit / truthScale - 1.0);
  std::cout << "checker scale " << scale->mmPerUnit << " mm/unit (truth " << truthScale << "), error "
            << 100 * relError << " %, reported 1σ " << 100 * scale->relativeUncertainty << " %, " << scale->views
            << " views, " << scale->rmsReprojectionPx << " px\n";
  // mcc's own corners alone were 0.7 % off here; aligned to the patch grid, under 0.1 %.
  EXPECT_LT(relError, 0.003);
  EXPECT_GE(scale->views, 2);
  EXPECT_EQ(scale->refinedViews, scale->views);
  EXPECT_GT(scale->relativeUncertainty, 0.0);
  EXPECT_LT(scale->relativeUncertainty, 0.01);
  // The reported uncertainty covers the actual error (3σ, with a floor for a lucky tiny σ).
  EXPECT_LT(relError, 3 * scale->relativeUncertainty + 0.002);
  // The triangulated card lies on the table (z = 0.8 mm in the world); mcc's corners alone,
  // a few pixels off, put it up to 10 mm above or below.
  for (const auto& c : scale->checkerCorners) EXPECT_NEAR(c.z() / k, 0.8, 1.5);
}

// The true box: mcc's box around the grid of the scene's patch centres, through the true cameras.
std::array<Eigen::Vector3d, 4> trueBoxCorners(const fs::path& folio, double pitchMm) {
  std::ifstream in(folio / "truth" / "scene.json");
  const auto scene = nlohmann::json::parse(in);
  const auto& ck = scene.at("colour_checker");
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : ck.at("patches")) {
    centre += Eigen::Vector3d(p.at("centre_mm")[0].get<double>(), p.at("centre_mm")[1].get<double>(),
                              p.at("centre_mm")[2].get<double>());
  }
  centre /= double(ck.at("patches").size());
  const auto axis = [&](const char* name) {
    const auto& a = ck.at(name);
    return Eigen::Vector3d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  };
  const Eigen::Vector3d x = axis("axis_x") * (kCheckerBoxWidthPitches * pitchMm / 2);
  const Eigen::Vector3d y = axis("axis_y") * (kCheckerBoxHeightPitches * pitchMm / 2);
  return {centre - x - y, centre + x - y, centre + x + y, centre - x + y};
}

TEST_F(CheckerFolio, RefinedCornersAreTheTrueBoxToASubPixel) {
  auto truth = readColmapModel(folio() / "truth");
  ASSERT_TRUE(truth.isOk()) << truth.error().message;
  CheckerScaleOptions options;
  const auto box = trueBoxCorners(folio(), options.grid.pitchMm);
  options.refineCorners = false;
  auto mcc = detectColourChecker(*truth, folio() / "images", options);
  options.refineCorners = true;
  auto refined = detectColourChecker(*truth, folio() / "images", options);
  ASSERT_TRUE(mcc.isOk() && refined.isOk());
  ASSERT_EQ(mcc->size(), refined->size());
  ASSERT_GE(refined->size(), 2U);
  // Distance of each corner to the nearest true one (a card seen turned lists them turned).
  const auto rms = [&](const CheckerObservation& o) {
    const Camera& cam = truth->cameras[std::size_t(o.cameraIndex)];
    double sum = 0;
    for (const auto& c : o.corners) {
      double best = 1e300;
      for (const auto& X : box) best = std::min(best, (cam.project(X) - c).norm());
      sum += best * best;
    }
    return std::sqrt(sum / 4);
  };
  for (std::size_t i = 0; i < refined->size(); ++i) {
    const double before = rms((*mcc)[i]), after = rms((*refined)[i]);
    std::cout << truth->cameras[std::size_t((*refined)[i].cameraIndex)].imageName << ": mcc " << before
              << " px, refined " << after << " px\n";
    EXPECT_TRUE((*refined)[i].refined);
    EXPECT_FALSE((*mcc)[i].refined);
    // mcc's box here: 3–6 px off; aligned to the grid through the lens model: 0.07–0.15 px.
    EXPECT_LT(after, 0.3);
  }
}

TEST_F(CheckerFolio, PhotographsWithoutACheckerAreNotFound) {
  auto truth = readColmapModel(folio() / "truth");
  ASSERT_TRUE(truth.isOk());
  recto::test::TempDir other;
  for (const auto& c : truth->cameras) recto::test::writePhoto(other.path() / c.imageName, 800, 533, 11);
  CheckerScaleOptions options;
  options.maxImages = 3;
  auto scale = scaleFromColourChecker(*truth, other.path(), options);
  ASSERT_FALSE(scale.isOk());
  EXPECT_EQ(scale.error().code, ErrorCode::NotFound);
  EXPECT_NE(scale.error().message.find("two points"), std::string::npos);
  EXPECT_EQ(scaleFromColourChecker(*truth, other.path() / "missing", options).error().code, ErrorCode::NotFound);
}

}  // namespace
}  // namespace recto::reconstruct
