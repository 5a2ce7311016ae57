// The locally injective solve: adversarial targets that fold the linear solution, near-zero
// targets, hard constraints, warm starts, and explicit failure where no flip-free map exists.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <iostream>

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

TEST(Injective, NearlyDegenerateLinearSolutionIsNotTakenAsTheStart) {
  // Targets of a flip-free map in which one triangle is all but flat (det 10⁻¹¹): the linear
  // solve reproduces that map exactly. As Newton's start its barrier curvature (~10²⁴) would
  // make the Newton system lose positive definiteness to rounding; the solve must start
  // elsewhere and still return a flip-free map that follows the targets away from there.
  const Sheet s;
  Eigen::Index t = 0;
  for (Eigen::Index u = 1; u < s.flat.F.rows(); ++u) {
    if ((s.centroid(u) - Eigen::RowVector2d(15, 15)).norm() < (s.centroid(t) - Eigen::RowVector2d(15, 15)).norm()) t = u;
  }
  const int v = s.flat.F(t, 0), a = s.flat.F(t, 1), b = s.flat.F(t, 2);
  Eigen::MatrixX2d map = s.flat.V.leftCols(2);
  const Eigen::Vector2d pa = map.row(a), pb = map.row(b), pv = map.row(v);
  const Eigen::Vector2d mid = 0.5 * (pa + pb), along = (pb - pa).normalized();
  Eigen::Vector2d inward(-along.y(), along.x());
  if (inward.dot(pv - mid) < 0) inward = -inward;
  const double area3d = triangleFrames(s.sheet.V, s.sheet.F).area(t);
  map.row(v) = mid + 2 * 1e-11 * area3d / (pb - pa).norm() * inward;
  const auto T = mapJacobians(triangleFrames(s.sheet.V, s.sheet.F), s.sheet.F, map);
  ASSERT_EQ(countFlipped(s.sheet.F, map), 0);
  ASSERT_GT(T[std::size_t(t)].determinant(), 0);
  ASSERT_LT(T[std::size_t(t)].determinant(), 1e-10);
  auto r = injectiveInversion(s.sheet.V, s.sheet.F, T, {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->linearFlipped, 0);
  EXPECT_NE(r->start, InjectiveStart::LinearSolution);
  EXPECT_EQ(countFlipped(s.sheet.F, r->uv), 0);
  EXPECT_GT(r->minDeterminant, 1e-4);
  // Away from the flat triangle the map is the targets' (up to the translation the solve fixes).
  Eigen::RowVector2d shift = Eigen::RowVector2d::Zero();
  std::vector<int> far;
  for (int u = 0; u < int(map.rows()); ++u) {
    if ((map.row(u) - map.row(v)).norm() > 6) far.push_back(u);
  }
  for (int u : far) shift += r->uv.row(u) - map.row(u);
  shift /= double(far.size());
  double worst = 0;
  for (int u : far) worst = std::max(worst, (r->uv.row(u) - map.row(u) - shift).norm());
  EXPECT_LT(worst, 0.05);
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


// Targets of a smooth map whose rows wave (so a text-line constraint really moves the map),
// optionally mirrored in u inside a disc (so the linear solve folds there).
std::vector<Eigen::Matrix2d> wavyTargets(const Sheet& s, double mirrorRadius, double wave = 0.8) {
  Eigen::MatrixX2d truth(s.flat.V.rows(), 2);
  for (Eigen::Index v = 0; v < s.flat.V.rows(); ++v) {
    const double x = s.flat.V(v, 0), y = s.flat.V(v, 1);
    truth.row(v) << 1.05 * x + wave * std::sin(y / 6), 0.95 * y + wave * std::sin(x / 5);
  }
  std::vector<Eigen::Matrix2d> T = mapJacobians(triangleFrames(s.sheet.V, s.sheet.F), s.sheet.F, truth);
  const Eigen::Matrix2d mirror = Eigen::Vector2d(-1, 1).asDiagonal();
  for (Eigen::Index t = 0; t < s.sheet.F.rows(); ++t) {
    if ((s.centroid(t) - Eigen::RowVector2d(11, 15)).norm() < mirrorRadius) T[std::size_t(t)] = mirror * T[std::size_t(t)];
  }
  return T;
}

// Text lines along grid rows (points in the lower triangle of quads (i, row)) and one pin.
FlatConstraints textLines(const std::vector<int>& rows, bool pin = true) {
  FlatConstraints c;
  const Eigen::Vector3d mid(0.3, 0.3, 0.4);
  for (int row : rows) {
    c.sameV.emplace_back();
    for (int i = 2; i < 28; i += 3) c.sameV.back().push_back({2 * (row * 30 + i), mid});
  }
  if (pin) c.pinned.push_back({{2 * (15 * 30 + 15), mid}, Eigen::Vector2d(15.4, 15.3)});
  return c;
}

void expectLinesHold(const Sheet& s, const FlatConstraints& c, const Eigen::MatrixX2d& uv) {
  auto v = [&](const SurfacePoint& p) {
    double x = 0;
    for (int k = 0; k < 3; ++k) x += p.barycentric(k) * uv(s.sheet.F(p.face, k), 1);
    return x;
  };
  for (const auto& line : c.sameV) {
    for (const auto& p : line) EXPECT_LT(std::abs(v(p) - v(line[0])), 1e-9);
  }
}

TEST(Injective, AddingALineOnAReusedSolverMatchesAFreshSolver) {
  // setConstraints with a new text line (a changed constraint structure) must leave the solver
  // exactly as a fresh analyze would: the same cold and warm results.
  // Both orders: the editor's (nested dissection) adapts its last order to the new pattern.
  const Sheet s;
  for (int variant = 0; variant < 8; ++variant) {
    SCOPED_TRACE(variant);
    InjectiveOptions options;
    options.ordering = variant < 4 ? FactorOrdering::MinimumDegree : FactorOrdering::NestedDissection;
    const double mirrorRadius = variant % 2 == 1 ? 5.0 : 0.0;
    // Variants 2, 3 (6, 7): no pin (a gauge vertex holds the translation), stronger waves, and the
    // added line between lines far apart, as in the restorer's edits.
    const bool pin = variant % 4 < 2;
    const std::vector<Eigen::Matrix2d> T = wavyTargets(s, mirrorRadius, pin ? 0.8 : 2.5);
    const FlatConstraints before = pin ? textLines({4, 12, 24}) : textLines({3, 27}, false);
    const FlatConstraints after = pin ? textLines({4, 12, 18, 24}) : textLines({3, 15, 27}, false);
    InjectiveSolver reused(options);
    ASSERT_TRUE(reused.analyze(s.sheet.V, s.sheet.F, before));
    auto first = reused.solve(T);
    ASSERT_TRUE(first) << first.error().message;
    ASSERT_TRUE(reused.setConstraints(after));
    auto warm = reused.solveFrom(first->uv, T);
    ASSERT_TRUE(warm) << warm.error().message;
    auto cold = reused.solve(T);
    ASSERT_TRUE(cold) << cold.error().message;

    InjectiveSolver fresh(options);
    ASSERT_TRUE(fresh.analyze(s.sheet.V, s.sheet.F, after));
    auto freshCold = fresh.solve(T);
    ASSERT_TRUE(freshCold) << freshCold.error().message;
    auto freshWarm = fresh.solveFrom(first->uv, T);
    ASSERT_TRUE(freshWarm) << freshWarm.error().message;
    std::cout << "variant " << variant << " first " << first->energy << " warm " << warm->energy << " cold "
              << cold->energy << " fresh cold " << freshCold->energy << " fresh warm " << freshWarm->energy
              << " linear " << freshCold->linearEnergy << " flipped " << freshCold->linearFlipped << " starts "
              << int(warm->start) << int(freshCold->start) << " iterations " << warm->report.iterations << " "
              << freshCold->report.iterations << "\n";
    EXPECT_LT((cold->uv - freshCold->uv).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((warm->uv - freshWarm->uv).cwiseAbs().maxCoeff(), 1e-9);
    // A flip-free linear solution of the new constraints is the optimum: taken warm too.
    if (freshCold->linearFlipped == 0) {
      EXPECT_EQ(warm->start, InjectiveStart::LinearSolution);
      EXPECT_NEAR(warm->energy, warm->linearEnergy, 1e-9 * warm->linearEnergy);
    }
    // The edit moved the map, the warm re-solve reaches the fresh solve's energy.
    EXPECT_GT((warm->uv - first->uv).cwiseAbs().maxCoeff(), 0.05);
    EXPECT_LE(warm->energy, freshCold->energy * (1 + 1e-3) + 1e-9);
    for (const auto* r : {&*warm, &*cold}) {
      EXPECT_EQ(countFlipped(s.sheet.F, r->uv), 0);
      EXPECT_GT(minDet(s.sheet.V, s.sheet.F, r->uv), 0);
      expectLinesHold(s, after, r->uv);
    }
  }
}

TEST(Injective, LargeEditWarmStartReachesTheColdEnergy) {
  // A pin dragged far across a sheet whose targets fold the linear solve: the previous map
  // cannot be projected onto the new constraints without folding, so the warm solve walks;
  // it must still end where a cold solve of the same problem ends.
  const Sheet s;
  const std::vector<Eigen::Matrix2d> T = wavyTargets(s, 5.0);
  FlatConstraints c = textLines({4, 12, 24});
  // A second pin, so that moving the first one deforms the map instead of translating it.
  c.pinned.push_back({{2 * (26 * 30 + 26), Eigen::Vector3d(0.3, 0.3, 0.4)}, Eigen::Vector2d(26.9, 25.0)});
  InjectiveSolver solver;
  ASSERT_TRUE(solver.analyze(s.sheet.V, s.sheet.F, c));
  auto first = solver.solve(T);
  ASSERT_TRUE(first) << first.error().message;
  c.pinned[0].uv += Eigen::Vector2d(-5.0, -3.0);
  ASSERT_TRUE(solver.setConstraints(c));
  auto warm = solver.solveFrom(first->uv, T);
  ASSERT_TRUE(warm) << warm.error().message;
  auto cold = solver.solve(T);
  ASSERT_TRUE(cold) << cold.error().message;
  std::cout << "large edit: first " << first->energy << " warm " << warm->energy << " (" << warm->substeps
            << " sub-steps, " << warm->report.iterations << " iterations) cold " << cold->energy << " start "
            << int(cold->start) << "\n";
  EXPECT_EQ(countFlipped(s.sheet.F, warm->uv), 0);
  EXPECT_LT(warm->constraintResidual, 1e-9);
  EXPECT_LE(warm->energy, cold->energy * 1.01);
}

TEST(Injective, ReflectedDiscWithTextLinesSolvesFlipFree) {
  // The benchmark's adversarial case at test size: smooth anisotropic targets, u mirrored in a
  // disc a fifth of the sheet high (the linear solve folds there), 10 text lines and a pin.
  const int n = 64, m = 40;
  const mesh::TriangleMesh flat = test::planarGrid(n, m, 1.0);
  const mesh::TriangleMesh sheet = test::crumpledSheet(n, m, 1.0, 0.8, n / 5.0, 0.02 * m);
  Eigen::MatrixX2d truth(flat.V.rows(), 2);
  for (Eigen::Index v = 0; v < flat.V.rows(); ++v) {
    truth.row(v) << 1.05 * flat.V(v, 0) + 2 * std::sin(flat.V(v, 1) / 10), 0.95 * flat.V(v, 1) + 2 * std::sin(flat.V(v, 0) / 13);
  }
  std::vector<Eigen::Matrix2d> T = mapJacobians(triangleFrames(sheet.V, sheet.F), sheet.F, truth);
  const Eigen::Matrix2d mirror = Eigen::Vector2d(-1, 1).asDiagonal();
  for (Eigen::Index t = 0; t < sheet.F.rows(); ++t) {
    const Eigen::RowVector2d c = (flat.V.row(flat.F(t, 0)) + flat.V.row(flat.F(t, 1)) + flat.V.row(flat.F(t, 2))).leftCols<2>() / 3;
    if ((c - Eigen::RowVector2d(n / 3.0, m / 2.0)).norm() < m / 10.0) T[std::size_t(t)] = mirror * T[std::size_t(t)];
  }
  FlatConstraints lines;
  const Eigen::Vector3d mid(0.3, 0.3, 0.4);
  for (int line = 0; line < 10; ++line) {
    lines.sameV.emplace_back();
    const int row = 2 + line * (m - 4) / 10;
    for (int i = 0; i < 20; ++i) lines.sameV.back().push_back({2 * (row * n + 2 + i * (n - 4) / 20), mid});
  }
  lines.pinned.push_back({{2 * ((m / 2) * n + n / 2), mid}, Eigen::Vector2d(n / 2.0, m / 2.0)});
  InjectiveSolver solver;
  ASSERT_TRUE(solver.analyze(sheet.V, sheet.F, lines));
  auto r = solver.solve(T);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_GT(r->linearFlipped, 20);
  // The start already meets the constraints: no walk from a Tutte embedding (at the
  // benchmark's 50k triangles that walk ran out of sub-steps after minutes and refused).
  EXPECT_EQ(r->start, InjectiveStart::ZeroedTargets);
  EXPECT_EQ(r->substeps, 0);
  EXPECT_EQ(countFlipped(sheet.F, r->uv), 0);
  EXPECT_GT(minDet(sheet.V, sheet.F, r->uv), 0);
  EXPECT_LT(r->constraintResidual, 1e-9);
  for (const auto& line : lines.sameV) {
    for (const auto& p : line) {
      double dv = 0;
      for (int k = 0; k < 3; ++k) {
        dv += p.barycentric(k) * r->uv(sheet.F(p.face, k), 1) - line[0].barycentric(k) * r->uv(sheet.F(line[0].face, k), 1);
      }
      EXPECT_LT(std::abs(dv), 1e-9);
    }
  }
  // Outside the mirrored disc the map follows the targets: the energy stays within the disc's
  // own share (each mirrored triangle costs about A·‖T − mirror·T‖² ≤ 4·A·‖T‖² at worst).
  double discBound = 0;
  const TriangleFrames fr = triangleFrames(sheet.V, sheet.F);
  for (Eigen::Index t = 0; t < sheet.F.rows(); ++t) {
    const Eigen::RowVector2d c = (flat.V.row(flat.F(t, 0)) + flat.V.row(flat.F(t, 1)) + flat.V.row(flat.F(t, 2))).leftCols<2>() / 3;
    if ((c - Eigen::RowVector2d(n / 3.0, m / 2.0)).norm() < m / 10.0 + 2) discBound += 4 * fr.area(t) * T[std::size_t(t)].squaredNorm();
  }
  EXPECT_LT(r->energy, r->linearEnergy + discBound);
  // Warm re-solve after the pin moves keeps all of it.
  lines.pinned[0].uv += Eigen::Vector2d(0.7, 0.4);
  ASSERT_TRUE(solver.setConstraints(lines));
  auto w = solver.solveFrom(r->uv, T);
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(countFlipped(sheet.F, w->uv), 0);
  EXPECT_LT(w->constraintResidual, 1e-9);
  EXPECT_NEAR(w->energy, r->energy, 1e-6 * r->energy);  // one pin only: the edit is a translation
  std::cout << "reflected disc: energy " << r->energy << " linear " << r->linearEnergy << " start " << int(r->start)
            << " iterations " << r->report.iterations << " sub-steps " << r->substeps << " warm iterations "
            << w->report.iterations << "\n";
}

}  // namespace
}  // namespace recto::param
