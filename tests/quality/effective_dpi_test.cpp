#include "recto/quality/effective_dpi.h"

#include <gtest/gtest.h>

#include <numeric>

#include "plane_scene.h"
#include "recto/quality/quality_report.h"

namespace recto::quality {
namespace {

TEST(EffectiveDpi, FrontalPinholeGivesFocalOverDistance) {
  // f = 4000 px at 400 mm: 10 px/mm = 254 DPI, isotropic, at the point on the optical axis.
  const auto camera = reconstruct::test::lookAt({50, 50, 400}, {50, 50, 0}, 4000, 6000, 6000);
  const Sampling s = samplingAt(camera, {50, 50, 0}, {0, 0, 1}, 1.0);
  EXPECT_NEAR(s.dpi, 254.0, 254.0 * 1e-6);
  EXPECT_NEAR(s.anisotropy, 1.0, 1e-6);
  // The model in centimetres: the same scene is 40 units away, 10 mm per unit.
  const auto cm = reconstruct::test::lookAt({5, 5, 40}, {5, 5, 0}, 4000, 6000, 6000);
  EXPECT_NEAR(samplingAt(cm, {5, 5, 0}, {0, 0, 1}, 10.0).dpi, 254.0, 254.0 * 1e-6);
}

TEST(EffectiveDpi, TiltedSurfaceForeshortensOneDirection) {
  // Seen at 60° from its normal, a plane is sampled f/Z along the tilt axis and f·cos60°/Z
  // across it: dpi = 254·sqrt(0.5), anisotropy = 2.
  const double theta = M_PI / 3;
  const Eigen::Vector3d target(0, 0, 0);
  const Eigen::Vector3d centre = 400.0 * Eigen::Vector3d(std::sin(theta), 0, std::cos(theta));
  const auto camera = reconstruct::test::lookAt(centre, target, 4000, 6000, 6000);
  const Sampling s = samplingAt(camera, target, {0, 0, 1}, 1.0);
  EXPECT_NEAR(s.dpi, 254.0 * std::sqrt(0.5), 1e-3);
  EXPECT_NEAR(s.anisotropy, 2.0, 1e-5);
  EXPECT_NEAR(s.dpiMajor, 254.0, 1e-3);
  EXPECT_NEAR(s.dpiMinor, 127.0, 1e-3);
}

TEST(EffectiveDpi, RadialDistortionChangesTheLocalDensity) {
  // SIMPLE_RADIAL magnifies off-axis by d(r·(1+k r²))/dr = 1 + 3k r² radially and 1 + k r²
  // tangentially.
  auto camera = reconstruct::test::lookAt({0, 0, 400}, {0, 0, 0}, 4000, 6000, 6000);
  camera.intrinsics.model = reconstruct::CameraModel::SimpleRadial;
  camera.intrinsics.params = {4000, 3000, 3000, 0.2};
  const double r = 0.25;  // u = x/Z for x = 100 mm
  const Sampling s = samplingAt(camera, {100, 0, 0}, {0, 0, 1}, 1.0);
  EXPECT_NEAR(s.dpiMajor, 254.0 * (1 + 3 * 0.2 * r * r), 1e-2);
  EXPECT_NEAR(s.dpiMinor, 254.0 * (1 + 0.2 * r * r), 1e-2);
}

TEST(EffectiveDpi, MapsUseTheWeightedAndTheSharpestCamera) {
  const auto floor = reconstruct::test::planeGrid(10, 100.0);
  const auto near = reconstruct::test::lookAt({50, 50, 400}, {50, 50, 0}, 4000, 6000, 6000, 1);
  // Oblique but long lens: sharper (more DPI) yet penalised for its angle.
  const auto tele = reconstruct::test::lookAt({50 + 566, 50, 566}, {50, 50, 0}, 40000, 8000, 8000, 2);
  const std::vector<reconstruct::Camera> cameras = {near, tele};
  auto vis = reconstruct::computeVisibility(floor.V, floor.F, floor.N, cameras, {}, JobContext::none());
  ASSERT_TRUE(vis.isOk());
  auto views = reconstruct::selectViews(floor.V, floor.N, cameras, *vis, {});
  ASSERT_TRUE(views.isOk());
  const DpiMaps maps = computeDpiMaps(floor.V, floor.N, cameras, *vis, *views, 1.0);
  const Eigen::Index centre = 5 * 11 + 5;
  EXPECT_EQ(maps.camera(centre), 0);
  EXPECT_NEAR(maps.dpi(centre), 254.0, 1e-3);
  EXPECT_EQ(maps.bestCamera(centre), 1);
  // 40000 px at 566·√2 mm, seen at 45°: 25.4·f/Z along the tilt axis, cos 45° of that across.
  const double along = 25.4 * 40000 / (566 * std::sqrt(2.0));
  EXPECT_NEAR(maps.bestDpi(centre), along * std::sqrt(std::sqrt(0.5)), 1e-2);
  EXPECT_NEAR(maps.bestAnisotropy(centre), std::sqrt(2.0), 1e-4);
}

TEST(QualityReport, AreaFractionsPercentileAndVerdict) {
  const auto floor = reconstruct::test::planeGrid(20, 100.0);
  Eigen::VectorXd dpi(floor.V.rows()), anisotropy = Eigen::VectorXd::Ones(floor.V.rows());
  for (Eigen::Index v = 0; v < floor.V.rows(); ++v) dpi(v) = floor.V(v, 0) < 50 ? 250 : 650;
  QualityThresholds thresholds;
  const QualitySummary s = summarise(floor.V, floor.F, dpi, anisotropy, thresholds);
  EXPECT_NEAR(s.areaMm2, 10000.0, 1e-6);
  // Vertices at x < 50 own x ∈ [0, 47.5] plus half cells: 10 of 21 columns, weighted by area.
  const double left = 0.475;
  EXPECT_NEAR(s.fractionAtMinimum, 1 - left, 0.01);
  EXPECT_NEAR(s.fractionAtIdeal, 1 - left, 0.01);
  EXPECT_DOUBLE_EQ(s.percentile5Dpi, 250);
  EXPECT_EQ(s.verdict, Verdict::Fail);
  const double total = std::accumulate(s.dpiHistogram.weights.begin(), s.dpiHistogram.weights.end(), 0.0);
  EXPECT_NEAR(total, 10000.0, 1e-6);
  EXPECT_NEAR(s.dpiHistogram.weights[5], left * 10000, 100);   // the 250–300 bin
  EXPECT_NEAR(s.dpiHistogram.weights[13], (1 - left) * 10000, 100);  // 650–700
  thresholds.passAreaFraction = 0.5;
  EXPECT_EQ(summarise(floor.V, floor.F, dpi, anisotropy, thresholds).verdict, Verdict::Ideal);
  // Unseen area counts against the side.
  Eigen::VectorXd partly = Eigen::VectorXd::Constant(floor.V.rows(), 700);
  for (Eigen::Index v = 0; v < floor.V.rows(); ++v) if (floor.V(v, 1) > 80) partly(v) = std::nan("");
  const QualitySummary p = summarise(floor.V, floor.F, partly, anisotropy, {});
  EXPECT_NEAR(p.fractionAtMinimum, 0.825, 0.01);
  EXPECT_EQ(p.verdict, Verdict::Fail);
  EXPECT_DOUBLE_EQ(p.percentile5Dpi, 0.0);
  EXPECT_FALSE((QualityThresholds{600, 300, 0.95}.Check().isOk()));
}

}  // namespace
}  // namespace recto::quality
