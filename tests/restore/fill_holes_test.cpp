// Closing holes for the restoration's solves: the synthetic sheet's holes, and a hole across
// a fold whose outline no plane sees as a simple polygon.
#include "recto/restore/fill_holes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "recto/mesh/topology.h"
#include "recto/mesh/triangle_mesh.h"
#include "restore_truth.h"

namespace recto::restore {
namespace {

/// A grid of n×n vertices over (s, t) ∈ [0,1]², rolled onto a cylinder of radius `radius` by
/// the angle s·`turn`, with the faces over `hole` (s0, s1, t0, t1) left out.
mesh::TriangleMesh rolledSheetWithHole(int n, double radius, double turn, const Eigen::Vector4d& hole) {
  mesh::TriangleMesh m;
  m.V.resize(n * n, 3);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double s = double(i) / (n - 1), t = double(j) / (n - 1);
      m.V.row(j * n + i) << radius * std::cos(s * turn), radius * std::sin(s * turn), 100 * t;
    }
  }
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const double s = (i + 0.5) / (n - 1), t = (j + 0.5) / (n - 1);
      if (s > hole[0] && s < hole[1] && t > hole[2] && t < hole[3]) continue;
      const int a = j * n + i;
      faces.emplace_back(a, a + 1, a + n + 1);
      faces.emplace_back(a, a + n + 1, a + n);
    }
  }
  m.F.resize(Eigen::Index(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) m.F.row(Eigen::Index(f)) = faces[f].transpose();
  return m;
}

TEST(FillHoles, TheSyntheticSheetsHolesCloseIntoADisc) {
  const auto folio = test::makeTruthFolio(synth::Preset::Shrunk, 2, 8000);
  int holes = 0;
  auto filled = fillHoles(folio.sheet.V, folio.sheet.F, &holes);
  ASSERT_TRUE(filled.isOk()) << filled.error().message;
  EXPECT_EQ(holes, int(mesh::boundaryLoops(folio.sheet.F, int(folio.sheet.V.rows())).size()) - 1);
  EXPECT_GT(holes, 0);
  EXPECT_TRUE(mesh::checkDisc(*filled, int(folio.sheet.V.rows())).isOk());
  EXPECT_TRUE((filled->topRows(folio.sheet.F.rows()).array() == folio.sheet.F.array()).all());
}

TEST(FillHoles, AHoleAcrossAFoldIsClosedAlongTheSurface) {
  // The hole spans 194° of the roll: seen from any plane its outline folds over itself.
  const double turn = 1.8 * std::numbers::pi;
  const auto m = rolledSheetWithHole(41, 30, turn, {0.2, 0.8, 0.35, 0.65});
  int holes = 0;
  auto filled = fillHoles(m.V, m.F, &holes);
  ASSERT_TRUE(filled.isOk()) << filled.error().message;
  EXPECT_EQ(holes, 1);
  ASSERT_TRUE(mesh::checkDisc(*filled, int(m.V.rows())).isOk());
  // The sheet's faces face outwards (or all inwards): the fill must face the same way, and
  // follow the roll rather than cut across it.
  const Eigen::MatrixX3d normals = mesh::faceNormals(m.V, *filled);
  const auto radialAt = [&](Eigen::Index f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += m.V.row((*filled)(f, k)).transpose();
    return Eigen::Vector3d(c.x(), c.y(), 0).normalized();
  };
  const double side = normals.row(0).dot(radialAt(0)) > 0 ? 1 : -1;
  const Eigen::VectorXd areas = mesh::faceAreas(m.V, *filled);
  double filledArea = 0;
  for (Eigen::Index f = m.F.rows(); f < filled->rows(); ++f) {
    EXPECT_GT(side * normals.row(f).dot(radialAt(f)), 0.95) << "fill face " << f - m.F.rows();
    filledArea += areas(f);
  }
  // The missing part of the roll: 0.6 of the turn at radius 30, 0.3 of the 100 mm height.
  const double truth = 0.6 * turn * 30 * 30;
  EXPECT_NEAR(filledArea, truth, 0.01 * truth);
}

TEST(FillHoles, AClosedSurfaceIsNotASheet) {
  Eigen::MatrixX3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Eigen::MatrixX3i F(4, 3);
  F << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  auto filled = fillHoles(V, F);
  ASSERT_FALSE(filled.isOk());
  EXPECT_NE(filled.error().message.find("no boundary"), std::string::npos);
}

}  // namespace
}  // namespace recto::restore
