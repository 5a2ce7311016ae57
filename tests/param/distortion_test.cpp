// Distortion metrics against closed forms.
#include <gtest/gtest.h>

#include "recto/param/distortion.h"
#include "sheet_meshes.h"

namespace recto::param {
namespace {

TEST(Distortion, ClosedForms) {
  const mesh::TriangleMesh grid = test::planarGrid(8, 5, 1.0, 0.25);
  const Eigen::MatrixX3d V = test::rigidlyMoved(grid.V);
  Eigen::MatrixX2d uv = grid.V.leftCols(2);
  auto iso = distortion(V, grid.F, uv);
  ASSERT_TRUE(iso);
  EXPECT_NEAR(iso->l2Stretch, 1, 1e-12);
  EXPECT_NEAR(iso->lInfStretch, 1, 1e-12);
  EXPECT_EQ(iso->flipped, 0);
  EXPECT_NEAR((iso->sigmaMax.array() - 1).abs().maxCoeff(), 0, 1e-12);
  EXPECT_NEAR((iso->conformal.array() - 1).abs().maxCoeff(), 0, 1e-12);
  // Anisotropic scale (2, 0.5): singular values 2 and 0.5, area ratio 1, conformal 4; the
  // inverse has (Γ, γ) = (2, 0.5): L2 = sqrt((4 + 0.25)/2), L∞ = 2 (area unchanged).
  Eigen::MatrixX2d stretched = uv;
  stretched.col(0) *= 2;
  stretched.col(1) *= 0.5;
  auto s = distortion(V, grid.F, stretched);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->sigmaMax.maxCoeff(), 2, 1e-12);
  EXPECT_NEAR(s->sigmaMin.minCoeff(), 0.5, 1e-12);
  EXPECT_NEAR(s->areaRatio.mean(), 1, 1e-12);
  EXPECT_NEAR(s->conformal.maxCoeff(), 4, 1e-10);
  EXPECT_NEAR(s->l2Stretch, std::sqrt(4.25 / 2), 1e-12);
  EXPECT_NEAR(s->lInfStretch, 2, 1e-12);
  // A mirror image flips every triangle.
  Eigen::MatrixX2d mirrored = uv;
  mirrored.col(0) *= -1;
  auto m = distortion(V, grid.F, mirrored);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->flipped, grid.F.rows());
  EXPECT_LT(m->sigmaMin.maxCoeff(), 0);
  EXPECT_FALSE(distortion(V, grid.F, uv.topRows(3)));
}

}  // namespace
}  // namespace recto::param
