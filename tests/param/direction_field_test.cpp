// Direction fields: a constant field on a plane, and parallel transport across a bent strip.
#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <utility>

#include "recto/param/direction_field.h"
#include "sheet_meshes.h"

namespace recto::param {
namespace {

TEST(DirectionField, ReproducesAConstantFieldOnAPlane) {
  const mesh::TriangleMesh grid = test::planarGrid(20, 15, 1.0, 0.3);
  const Eigen::MatrixX3d V = test::rigidlyMoved(grid.V);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  const Eigen::Vector3d d = R * Eigen::Vector3d(1, 2, 0).normalized();
  const std::vector<int> faces{0, 101, 377, 599};
  Eigen::MatrixX3d dirs(4, 3);
  for (int i = 0; i < 4; ++i) dirs.row(i) = (i + 1.0) * d.transpose();  // lengths do not matter
  for (const double continuation : {0.0, 5.0}) {
    DirectionFieldOptions options;
    options.continuationLength = continuation;
    auto r = directionField(V, grid.F, faces, dirs, options);
    ASSERT_TRUE(r) << r.error().message;
    for (Eigen::Index f = 0; f < grid.F.rows(); ++f) EXPECT_LT((r->directions.row(f).transpose() - d).norm(), 1e-9) << f;
  }
}

TEST(DirectionField, RotatesConsistentlyAcrossABentStrip) {
  // A strip 60 long, 6 wide, rolled around the y axis with radius 12 (5 rad: more than a half turn).
  const int n = 60, m = 6;
  const double R = 12;
  mesh::TriangleMesh strip = test::planarGrid(n, m, 1.0, 0.0);
  for (Eigen::Index v = 0; v < strip.V.rows(); ++v) {
    const double x = strip.V(v, 0);
    strip.V.row(v) << R * std::sin(x / R), strip.V(v, 1), R * (1 - std::cos(x / R));
  }
  // Both orderings of the factorization: the editor's nested dissection must give the same field.
  for (const auto& [symmetry, ordering] : {std::pair{1, FactorOrdering::MinimumDegree}, std::pair{2, FactorOrdering::MinimumDegree},
                                           std::pair{1, FactorOrdering::NestedDissection}}) {
    DirectionFieldOptions options;
    options.symmetry = symmetry;
    options.ordering = ordering;
    // One constraint at the start, along the strip: the field must follow the bend.
    Eigen::MatrixX3d dirs(1, 3);
    dirs << 1, 0, 0;
    auto r = directionField(strip.V, strip.F, {0}, dirs, options);
    ASSERT_TRUE(r) << r.error().message;
    double worst = 0;
    for (Eigen::Index f = 0; f < strip.F.rows(); ++f) {
      double x = 0;
      for (int k = 0; k < 3; ++k) x += double(strip.F(f, k) % (n + 1)) / 3;  // unrolled x of the corners
      const Eigen::Vector3d tangent(std::cos(x / R), 0, std::sin(x / R));
      const double c = r->directions.row(f).dot(tangent);
      worst = std::max(worst, 1 - (symmetry == 2 ? std::abs(c) : c));
    }
    EXPECT_LT(worst, 1e-3) << "symmetry " << symmetry << ", ordering " << int(ordering);  // faces' own tangent vs the centroid's: O(h/R)²
    EXPECT_LT(r->report.residual, 1e-10);
  }
}

TEST(DirectionField, AContinuationLengthKeepsTheFieldTurningBeyondItsConstraints) {
  // A plane 60 × 12 whose field turns by 0.02 rad per unit of x, given on its first 6 columns:
  // the harmonic field levels off beyond them; with ℓ = 10 it carries the turn on for about ℓ.
  const int n = 60, m = 12;
  const mesh::TriangleMesh grid = test::planarGrid(n, m, 1.0, 0.0);
  const auto centreX = [&](Eigen::Index f) {
    double x = 0;
    for (int k = 0; k < 3; ++k) x += grid.V(grid.F(f, k), 0) / 3;
    return x;
  };
  const auto angle = [](double x) { return 0.02 * x; };
  std::vector<int> faces;
  for (Eigen::Index f = 0; f < grid.F.rows(); ++f) {
    if (centreX(f) < 6) faces.push_back(int(f));
  }
  Eigen::MatrixX3d dirs(Eigen::Index(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const double a = angle(centreX(faces[i]));
    dirs.row(Eigen::Index(i)) << std::cos(a), std::sin(a), 0;
  }
  std::vector<double> worst;
  for (const double continuation : {0.0, 10.0}) {
    DirectionFieldOptions options;
    options.continuationLength = continuation;
    auto r = directionField(grid.V, grid.F, faces, dirs, options);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_LT(r->report.residual, 1e-9);
    double w = 0;
    for (Eigen::Index f = 0; f < grid.F.rows(); ++f) {
      const double x = centreX(f);
      if (x < 6 || x > 16) continue;  // ℓ beyond the given columns
      w = std::max(w, std::abs(std::atan2(r->directions(f, 1), r->directions(f, 0)) - angle(x)));
    }
    std::cout << "continuation " << continuation << ": worst angle error " << w << " rad\n";
    worst.push_back(w);
  }
  // Harmonic: the field stays at the last given angle, 0.12, against 0.32 at x = 16 (0.2 off).
  // With ℓ the turn's rate decays over about ℓ, so within ℓ less than half of that is left
  // (0.09: a tension spline's 0.02·(10 − ℓ(1 − 1/e)) ≈ 0.07 plus the boundary's pull).
  EXPECT_GT(worst[0], 0.15);
  EXPECT_LT(worst[1], 0.5 * worst[0]);
}

TEST(DirectionField, ContinuationLengthIsChecked) {
  DirectionFieldOptions options;
  options.continuationLength = -1;
  EXPECT_FALSE(options.Check());
  options.continuationLength = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(options.Check());
}

TEST(DirectionField, CrossFieldTreatsQuarterTurnsAsTheSameDirection) {
  // Symmetry 4: constraints d and d turned by 90° (and 180°, 270°) describe one cross field,
  // so the smoothest field is that cross everywhere, with unit magnitude (z⁴ is the same
  // complex number on every constrained face) — the solve reuses one factorization for two
  // constraint sets.
  const mesh::TriangleMesh grid = test::planarGrid(18, 12, 1.0, 0.25);
  DirectionFieldOptions options;
  options.symmetry = 4;
  DirectionFieldSolver solver(options);
  const std::vector<int> faces{5, 120, 301};
  ASSERT_TRUE(solver.analyze(grid.V, grid.F, faces));
  for (double base : {0.3, -1.1}) {
    Eigen::MatrixX3d dirs(3, 3);
    for (int i = 0; i < 3; ++i) {
      const double a = base + i * M_PI / 2;
      dirs.row(i) << std::cos(a), std::sin(a), 0;
    }
    auto r = solver.solve(dirs);
    ASSERT_TRUE(r) << r.error().message;
    for (Eigen::Index f = 0; f < grid.F.rows(); ++f) {
      const double angle = std::atan2(r->directions(f, 1), r->directions(f, 0));
      const double turns = (angle - base) / (M_PI / 2);  // an integer for a member of the cross
      EXPECT_LT(std::abs(turns - std::round(turns)), 1e-9) << f;
      EXPECT_NEAR(r->magnitude(f), 1.0, 1e-9) << f;
      EXPECT_NEAR(r->directions(f, 2), 0.0, 1e-12) << f;
    }
  }
}

TEST(DirectionField, ErrorsAreClear) {
  const mesh::TriangleMesh grid = test::planarGrid(4, 4);
  Eigen::MatrixX3d normal(1, 3);
  normal << 0, 0, 1;  // not tangent to the (planar) face
  EXPECT_FALSE(directionField(grid.V, grid.F, {3}, normal));
  EXPECT_FALSE(directionField(grid.V, grid.F, {}, Eigen::MatrixX3d(0, 3)));
  EXPECT_FALSE(directionField(grid.V, grid.F, {99}, Eigen::MatrixX3d::Ones(1, 3)));
  DirectionFieldOptions bad;
  bad.symmetry = 0;
  EXPECT_FALSE(directionField(grid.V, grid.F, {3}, Eigen::MatrixX3d::Ones(1, 3), bad));
}

}  // namespace
}  // namespace recto::param
