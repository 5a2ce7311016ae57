// The quality stage against the synthetic truth: `recto-cli quality` on a synthetic folio's true
// mesh and cameras must reproduce the analytic DPI and anisotropy that `recto-cli synth` wrote
// (issue 6: median relative error ≤ 2 %, 95th percentile ≤ 5 %).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

#include "recto/mesh/mesh_io.h"
#include "test_support.h"

namespace recto::quality {
namespace {
namespace fs = std::filesystem;

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[std::size_t(q * double(values.size() - 1))];
}

TEST(QualityTruth, MatchesTheSyntheticFoliosAnalyticDpi) {
  test::TempDir dir;
  const fs::path set = dir / "folio";
  auto synth = test::runProcess(test::rectoCli(), {"synth", "--preset", "crumpled", "--seed", "3", "--out", set.string(),
                                                   "--images", "10", "--width", "800", "--triangles", "10000"});
  ASSERT_EQ(synth.exitCode, 0) << synth.err;
  auto quality = test::runProcess(test::rectoCli(), {"quality", "--mesh", (set / "truth" / "mesh.ply").string(), "--cameras",
                                                     (set / "truth").string(), "--images", (set / "images").string(),
                                                     "--out", (dir / "q").string(), "--json"});
  ASSERT_EQ(quality.exitCode, 0) << quality.err;
  auto truth = mesh::readPly(set / "truth" / "dpi.ply");
  auto ours = mesh::readPly(dir / "q" / "quality.ply");
  ASSERT_TRUE(truth.isOk() && ours.isOk());
  ASSERT_EQ(truth->V.rows(), ours->V.rows());
  ASSERT_LT((truth->V - ours->V).cwiseAbs().maxCoeff(), 1e-3) << "same vertices in the same order";

  const Eigen::VectorXd& trueDpi = truth->vertexScalars.at("dpi");
  const Eigen::VectorXd& trueAnisotropy = truth->vertexScalars.at("anisotropy");
  const Eigen::VectorXd& trueCamera = truth->vertexScalars.at("best_image");
  const Eigen::VectorXd& dpi = ours->vertexScalars.at("dpi");
  const Eigen::VectorXd& anisotropy = ours->vertexScalars.at("anisotropy");
  const Eigen::VectorXd& camera = ours->vertexScalars.at("best_image");
  std::vector<double> dpiError, anisotropyError;
  int both = 0, sameCamera = 0, onlyOne = 0;
  for (Eigen::Index v = 0; v < dpi.rows(); ++v) {
    const bool seenByUs = std::isfinite(dpi(v)), seenInTruth = trueDpi(v) > 0;
    if (seenByUs != seenInTruth) ++onlyOne;
    if (!seenByUs || !seenInTruth) continue;
    ++both;
    sameCamera += int(camera(v)) == int(trueCamera(v));
    dpiError.push_back(std::abs(dpi(v) - trueDpi(v)) / trueDpi(v));
    anisotropyError.push_back(std::abs(anisotropy(v) - trueAnisotropy(v)) / trueAnisotropy(v));
  }
  ASSERT_GT(both, dpi.rows() / 2) << "most of the sheet is seen";
  EXPECT_LT(double(onlyOne) / double(dpi.rows()), 0.02) << "visibility agrees with the truth's";
  EXPECT_GT(double(sameCamera) / both, 0.97) << "the same best camera";
  EXPECT_LE(quantile(dpiError, 0.5), 0.02);
  EXPECT_LE(quantile(dpiError, 0.95), 0.05);
  EXPECT_LE(quantile(anisotropyError, 0.5), 0.05);
  EXPECT_LE(quantile(anisotropyError, 0.95), 0.05);
  std::cout << "vertices seen by both " << both << ", same camera " << double(sameCamera) / both
            << ", DPI error median " << quantile(dpiError, 0.5) << " p95 " << quantile(dpiError, 0.95)
            << ", anisotropy error median " << quantile(anisotropyError, 0.5) << " p95 " << quantile(anisotropyError, 0.95)
            << "\n";
}

}  // namespace
}  // namespace recto::quality
