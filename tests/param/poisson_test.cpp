// Constrained Poisson inversion: recovering a known map, exact line constraints, conflicts.
#include <gtest/gtest.h>

#include "recto/param/poisson.h"
#include "recto/param/triangle_frames.h"
#include "sheet_meshes.h"

namespace recto::param {
namespace {

// A smooth non-affine flat map of the crumpled sheet's parameter grid.
Eigen::MatrixX2d knownMap(const Eigen::MatrixX3d& grid2d) {
  Eigen::MatrixX2d uv(grid2d.rows(), 2);
  for (Eigen::Index v = 0; v < grid2d.rows(); ++v) {
    const double x = grid2d(v, 0), y = grid2d(v, 1);
    uv.row(v) << 1.1 * x + 0.6 * std::sin(0.15 * y), 0.9 * y + 0.004 * x * x;
  }
  return uv;
}

struct Problem {
  mesh::TriangleMesh flat, sheet;
  Eigen::MatrixX2d truth;
  std::vector<Eigen::Matrix2d> targets;
};

Problem problem() {
  Problem p;
  p.flat = test::planarGrid(40, 30, 1.0);
  p.sheet = test::crumpledSheet(40, 30, 1.0, 0.8, 23.0);
  p.truth = knownMap(p.flat.V);
  p.targets = mapJacobians(triangleFrames(p.sheet.V, p.sheet.F), p.sheet.F, p.truth);
  return p;
}

TEST(Poisson, TargetsOfAKnownMapRecoverIt) {
  const Problem p = problem();
  auto r = poissonInversion(p.sheet.V, p.sheet.F, p.targets, {});
  ASSERT_TRUE(r) << r.error().message;
  // Without pins only the translation is free (held at vertex F(0,0)).
  const Eigen::RowVector2d shift = p.truth.row(p.sheet.F(0, 0)) - r->uv.row(p.sheet.F(0, 0));
  EXPECT_LT(((r->uv.rowwise() + shift) - p.truth).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(r->energy, 1e-16);
  EXPECT_EQ(r->flipped, 0);
  // With a pin the map is recovered in place.
  FlatConstraints pins;
  pins.pinned.push_back({{100, Eigen::Vector3d(0.2, 0.3, 0.5)}, Eigen::Vector2d::Zero()});
  for (int k = 0; k < 3; ++k) pins.pinned[0].uv += pins.pinned[0].point.barycentric(k) * p.truth.row(p.sheet.F(100, k)).transpose();
  auto rp = poissonInversion(p.sheet.V, p.sheet.F, p.targets, pins);
  ASSERT_TRUE(rp) << rp.error().message;
  EXPECT_LT((rp->uv - p.truth).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(Poisson, LineAndMarginConstraintsAreExact) {
  const Problem p = problem();
  FlatConstraints c;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> face(0, int(p.sheet.F.rows()) - 1);
  std::uniform_real_distribution<double> uni(0.05, 1.0);
  auto randomPoint = [&] {
    Eigen::Vector3d b(uni(rng), uni(rng), uni(rng));
    return SurfacePoint{face(rng), b / b.sum()};
  };
  for (int line = 0; line < 5; ++line) {
    c.sameV.emplace_back();
    for (int i = 0; i < 12; ++i) c.sameV.back().push_back(randomPoint());
  }
  c.sameU.emplace_back();
  for (int i = 0; i < 8; ++i) c.sameU.back().push_back(randomPoint());
  c.pinned.push_back({randomPoint(), Eigen::Vector2d(3, 4)});
  auto r = poissonInversion(p.sheet.V, p.sheet.F, p.targets, c);
  ASSERT_TRUE(r) << r.error().message;
  auto at = [&](const SurfacePoint& s) {
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) x += s.barycentric(k) * r->uv.row(p.sheet.F(s.face, k)).transpose();
    return x;
  };
  for (const auto& line : c.sameV) {
    for (const auto& s : line) EXPECT_LT(std::abs(at(s).y() - at(line[0]).y()), 1e-9);
  }
  for (const auto& s : c.sameU[0]) EXPECT_LT(std::abs(at(s).x() - at(c.sameU[0][0]).x()), 1e-9);
  EXPECT_LT((at(c.pinned[0].point) - Eigen::Vector2d(3, 4)).norm(), 1e-9);
  EXPECT_LT(r->constraintResidual, 1e-9);
  EXPECT_GT(r->energy, 0);  // the constraints are not met by the known map
  // Re-solving with the same structure and another pin position reuses the factorization.
  PoissonSolver solver;
  ASSERT_TRUE(solver.analyze(p.sheet.V, p.sheet.F, c));
  c.pinned[0].uv << -7, 1;
  auto r2 = solver.solve(p.targets, c);
  ASSERT_TRUE(r2);
  EXPECT_NEAR(r2->uv.row(0).x() - r->uv.row(0).x(), -10, 1e-8);  // pure translation of the solution
}

TEST(Poisson, ConflictingOrInvalidConstraintsAreErrors) {
  const Problem p = problem();
  const SurfacePoint a{10, Eigen::Vector3d(0.2, 0.3, 0.5)}, b{500, Eigen::Vector3d(1, 0, 0)};
  {
    FlatConstraints c;  // one point pinned to two places
    c.pinned = {{a, {0, 0}}, {a, {1, 0}}};
    auto r = poissonInversion(p.sheet.V, p.sheet.F, p.targets, c);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("conflict"), std::string::npos) << r.error().message;
  }
  {
    FlatConstraints c;  // two pins on one text line at different heights
    c.sameV = {{a, b}};
    c.pinned = {{a, {0, 0}}, {b, {5, 1}}};
    auto r = poissonInversion(p.sheet.V, p.sheet.F, p.targets, c);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("conflict"), std::string::npos);
    c.pinned[1].uv.y() = 0;  // consistent: fine
    EXPECT_TRUE(poissonInversion(p.sheet.V, p.sheet.F, p.targets, c));
  }
  {
    FlatConstraints c;
    c.sameV = {{a}};
    EXPECT_FALSE(poissonInversion(p.sheet.V, p.sheet.F, p.targets, c));
    c.sameV = {{a, {int(p.sheet.F.rows()), Eigen::Vector3d(1, 0, 0)}}};
    EXPECT_FALSE(poissonInversion(p.sheet.V, p.sheet.F, p.targets, c));
    c.sameV = {{a, {3, Eigen::Vector3d(0.5, 0.9, 0.0)}}};
    EXPECT_FALSE(poissonInversion(p.sheet.V, p.sheet.F, p.targets, c));
  }
  std::vector<Eigen::Matrix2d> bad = p.targets;
  bad[4](0, 1) = std::nan("");
  EXPECT_FALSE(poissonInversion(p.sheet.V, p.sheet.F, bad, {}));
  bad.pop_back();
  EXPECT_FALSE(poissonInversion(p.sheet.V, p.sheet.F, bad, {}));
}

}  // namespace
}  // namespace recto::param
