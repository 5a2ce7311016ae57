// The locally injective solve: adversarial targets that fold the linear solution, near-zero
// targets, hard constraints, warm starts, and explicit failure where no flip-free map exists.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "recto/mesh/mesh_io.h"
#include "recto/param/injective.h"
#include "recto/param/poisson.h"
#include "recto/param/triangle_frames.h"
#include "sheet_meshes.h"
#include "test_support.h"

namespace recto::param {
namespace {

double minDet(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv) {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& J : mapJacobians(triangleFrames(V, F), F, uv)) m = std::min(m, J.determinant());
  return m;
}

struct Sheet {
  mesh::TriangleMesh flat = test::planarGrid(30, 30, 1.0, 0.2);
  mesh::TriangleMesh sheet = test::crumpledSheet(30, 30, 1.0, 0.6, 21.0);
  std::vector<Eigen::Matrix2d> identity;  // targets of the isometric unrolling
  Sheet() {
    sheet.F = flat.F;
    identity = mapJacobians(triangleFrames(sheet.V, sheet.F), sheet.F, Eigen::MatrixX2d(flat.V.leftCols(2)));
  }
  Eigen::RowVector2d centroid(Eigen::Index t) const {
    return (flat.V.row(flat.F(t, 0)) + flat.V.row(flat.F(t, 1)) + flat.V.row(flat.F(t, 2))).leftCols(2) / 3;
  }
};

TEST(Injective, FlipFreeLinearSolutionIsKept) {
  const Sheet s;
  std::vector<Eigen::Matrix2d> T = s.identity;
  for (std::size_t t = 0; t < T.size(); ++t) T[t] = Eigen::Vector2d(1.2, 0.9).asDiagonal() * T[t];
  auto r = injectiveInversion(s.sheet.V, s.sheet.F, T, {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->start, InjectiveStart::LinearSolution);
  EXPECT_EQ(r->linearFlipped, 0);
  EXPECT_LE(r->energy, 1.0 + 1e-9 * (1 + r->linearEnergy));
  EXPECT_NEAR(r->energy, r->linearEnergy, 1e-8 * (1 + r->linearEnergy));
  EXPECT_GT(r->minDeterminant, 0.0);
}

TEST(Injective, ReflectedHalfFoldsTheLinearSolveButNotThisOne) {
  const Sheet s;
  std::vector<Eigen::Matrix2d> T = s.identity;
  const Eigen::Matrix2d mirror = Eigen::Vector2d(-1, 1).asDiagonal();
  for (Eigen::Index t = 0; t < s.sheet.F.rows(); ++t) {
    if (s.centroid(t).x() < 15) T[std::size_t(t)] = mirror * T[std::size_t(t)];
  }
  auto r = injectiveInversion(s.sheet.V, s.sheet.F, T, {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_GT(r->linearFlipped, int(s.sheet.F.rows()) / 4);  // the linear solve folds a large part
  EXPECT_EQ(r->start, InjectiveStart::Tutte);
  EXPECT_EQ(countFlipped(s.sheet.F, r->uv), 0);
  EXPECT_GT(minDet(s.sheet.V, s.sheet.F, r->uv), 0);
  EXPECT_GT(r->minDeterminant, 0);
  EXPECT_TRUE(r->uv.allFinite());
}

TEST(Injective, NearZeroAreaTargetsStayPositive) {
  const Sheet s;
  std::vector<Eigen::Matrix2d> T = s.identity;
  for (Eigen::Index t = 0; t < s.sheet.F.rows(); ++t) {
    if ((s.centroid(t) - Eigen::RowVector2d(15, 15)).norm() < 8) {
      T[std::size_t(t)] = Eigen::Vector2d(1, 1e-9).asDiagonal() * T[std::size_t(t)];
    }
  }
  auto r = injectiveInversion(s.sheet.V, s.sheet.F, T, {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_GT(minDet(s.sheet.V, s.sheet.F, r->uv), 0);
  EXPECT_EQ(countFlipped(s.sheet.F, r->uv), 0);
}

TEST(Injective, HardConstraintsHoldWithReflectedTargetsAndWarmStart) {
  const Sheet s;
  std::vector<Eigen::Matrix2d> T = s.identity;
  const Eigen::Matrix2d mirror = Eigen::Vector2d(1, -1).asDiagonal();
  for (Eigen::Index t = 0; t < s.sheet.F.rows(); ++t) {
    if ((s.centroid(t) - Eigen::RowVector2d(12, 18)).norm() < 6) T[std::size_t(t)] = mirror * T[std::size_t(t)];
  }
  FlatConstraints c;
  const Eigen::Vector3d mid(0.3, 0.3, 0.4);
  for (int row : {3, 10, 25}) {  // text lines across the sheet: quads (i, row), i = 2, 6, ...
    c.sameV.emplace_back();
    for (int i = 2; i < 28; i += 4) c.sameV.back().push_back({2 * (row * 30 + i), mid});
  }
  c.sameU.push_back({{2 * (5 * 30 + 1), mid}, {2 * (24 * 30 + 1), mid}});
  c.pinned.push_back({{2 * (15 * 30 + 15), mid}, Eigen::Vector2d(15.4, 15.3)});
  InjectiveSolver solver;
  ASSERT_TRUE(solver.analyze(s.sheet.V, s.sheet.F, c));
  auto r = solver.solve(T);
  ASSERT_TRUE(r) << r.error().message;
  auto at = [&](const Eigen::MatrixX2d& uv, const SurfacePoint& p) {
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) x += p.barycentric(k) * uv.row(s.sheet.F(p.face, k)).transpose();
    return x;
  };
  auto checkConstraints = [&](const Eigen::MatrixX2d& uv, const Eigen::Vector2d& pin) {
    for (const auto& line : c.sameV) {
      for (const auto& p : line) EXPECT_LT(std::abs(at(uv, p).y() - at(uv, line[0]).y()), 1e-9);
    }
    EXPECT_LT(std::abs(at(uv, c.sameU[0][0]).x() - at(uv, c.sameU[0][1]).x()), 1e-9);
    EXPECT_LT((at(uv, c.pinned[0].point) - pin).norm(), 1e-9);
  };
  EXPECT_GT(r->linearFlipped, 0);
  EXPECT_EQ(countFlipped(s.sheet.F, r->uv), 0);
  EXPECT_GT(minDet(s.sheet.V, s.sheet.F, r->uv), 0);
  checkConstraints(r->uv, c.pinned[0].uv);
  // The editor moves the pin: warm start from the last solution, same pattern, no new analysis.
  const int analyses = solver.analyzeCount();
  c.pinned[0].uv += Eigen::Vector2d(0.8, -0.5);
  ASSERT_TRUE(solver.setConstraints(c));
  auto w = solver.solveFrom(r->uv, T);
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(w->start, InjectiveStart::Given);
  EXPECT_EQ(countFlipped(s.sheet.F, w->uv), 0);
  checkConstraints(w->uv, c.pinned[0].uv);
  EXPECT_EQ(solver.analyzeCount(), analyses);
  // A folded warm start is refused.
  Eigen::MatrixX2d folded = w->uv;
  folded.col(0) *= -1;
  EXPECT_FALSE(solver.solveFrom(folded, T));
}

TEST(Injective, ImpossibleConstraintsGiveAnExplicitError) {
  const Sheet s;
  // Pin the three corners of one triangle clockwise: every map meeting them folds it.
  FlatConstraints c;
  const int t = 2 * (15 * 30 + 15);
  const Eigen::Vector2d p0(15, 15), p1(16, 15), p2(15, 16);
  c.pinned = {{{t, Eigen::Vector3d(1, 0, 0)}, p0}, {{t, Eigen::Vector3d(0, 1, 0)}, p2}, {{t, Eigen::Vector3d(0, 0, 1)}, p1}};
  auto r = injectiveInversion(s.sheet.V, s.sheet.F, s.identity, c);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::BadInput);
  EXPECT_NE(r.error().message.find("fold"), std::string::npos) << r.error().message;
}

TEST(Injective, TutteEmbeddingOfARealMeshIsInjective) {
  const auto data = recto::test::sharedData();
  if (!data || !std::filesystem::exists(*data / "meshes/libigl_camelhead.off")) GTEST_SKIP() << "shared meshes absent";
  auto mesh = mesh::readMesh(*data / "meshes/libigl_camelhead.off");
  ASSERT_TRUE(mesh);
  auto uv = tutteEmbedding(mesh->V, mesh->F, 1.0);
  ASSERT_TRUE(uv);
  EXPECT_EQ(countFlipped(mesh->F, *uv), 0);
}


TEST(Injective, MovedPinReusesTheSystemAndMatchesAFreshSolve) {
  // setConstraints with only a pin moved keeps the elimination and factorizations; the warm
  // re-solve must equal a fresh solver's solve from the same start, and meet the new pin.
  const Sheet s;
  std::vector<Eigen::Matrix2d> T = s.identity;
  for (std::size_t t = 0; t < T.size(); ++t) T[t] = Eigen::Vector2d(1.1, 0.95).asDiagonal() * T[t];
  FlatConstraints c;
  const Eigen::Vector3d mid(0.3, 0.3, 0.4);
  c.sameV.push_back({{2 * (4 * 30 + 3), mid}, {2 * (4 * 30 + 20), mid}});
  c.pinned.push_back({{2 * (15 * 30 + 15), mid}, Eigen::Vector2d(15.4, 15.3)});
  InjectiveSolver solver;
  ASSERT_TRUE(solver.analyze(s.sheet.V, s.sheet.F, c));
  auto r = solver.solve(T);
  ASSERT_TRUE(r) << r.error().message;
  c.pinned[0].uv += Eigen::Vector2d(0.6, -0.4);
  ASSERT_TRUE(solver.setConstraints(c));
  auto w = solver.solveFrom(r->uv, T);
  ASSERT_TRUE(w) << w.error().message;
  InjectiveSolver fresh;
  ASSERT_TRUE(fresh.analyze(s.sheet.V, s.sheet.F, c));
  auto f = fresh.solveFrom(r->uv, T);
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_LT((w->uv - f->uv).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(countFlipped(s.sheet.F, w->uv), 0);
  Eigen::Vector2d pin = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) pin += c.pinned[0].point.barycentric(k) * w->uv.row(s.sheet.F(c.pinned[0].point.face, k)).transpose();
  EXPECT_LT((pin - c.pinned[0].uv).norm(), 1e-9);
}

}  // namespace
}  // namespace recto::param
