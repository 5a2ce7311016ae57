// Screened Poisson meshing through COLMAP and trimming to the points, on an analytic wavy sheet
// whose true surface z = f(x, y) is known everywhere.
#include "recto/reconstruct/surface_mesher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "recto/core/child_process.h"
#include "recto/mesh/topology.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {

double height(double x, double y) { return 4.0 * std::sin(x / 15.0) * std::cos(y / 20.0); }

// Oriented samples of z = height(x, y) over [−r, r]² with Gaussian noise (mm) and a few outliers.
mesh::TriangleMesh wavySheet(double r, int n, double noise, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-r, r);
  std::normal_distribution<double> g(0.0, noise);
  mesh::TriangleMesh cloud;
  cloud.V.resize(n, 3);
  cloud.N.resize(n, 3);
  cloud.C.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng);
    const double zx = 4.0 / 15.0 * std::cos(x / 15.0) * std::cos(y / 20.0);
    const double zy = -4.0 / 20.0 * std::sin(x / 15.0) * std::sin(y / 20.0);
    const Eigen::Vector3d nrm = Eigen::Vector3d(-zx, -zy, 1).normalized();
    cloud.V.row(i) << x + g(rng), y + g(rng), height(x, y) + g(rng);
    cloud.N.row(i) = nrm.transpose();
    cloud.C.row(i) << 200, 180, 150;
  }
  return cloud;
}

TEST(SurfaceMesher, MedianSpacingOfAGrid) {
  Eigen::MatrixX3d V(400, 3);
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) V.row(i * 20 + j) << 0.5 * i, 0.5 * j, 0.0;
  }
  EXPECT_NEAR(medianPointSpacing(V), 0.5, 1e-9);
  EXPECT_EQ(medianPointSpacing(Eigen::MatrixX3d(1, 3)), 0.0);
}

TEST(SurfaceMesher, PoissonSurfaceFollowsTheSheetAndEndsAtItsEdge) {
  if (!programAvailable("colmap")) GTEST_SKIP() << "colmap is not installed";
  recto::test::TempDir dir;
  const double r = 30;
  const mesh::TriangleMesh cloud = wavySheet(r, 20000, 0.05, 7);
  SurfaceMeshOptions options;
  options.threads = 2;
  auto result = meshPointCloud(cloud, dir.path(), options);
  ASSERT_TRUE(result.isOk()) << result.error().message;
  const auto& m = result->mesh;
  std::cout << "Poisson depth " << result->depth << ", " << result->poissonFaces << " faces, " << m.F.rows()
            << " after trimming, spacing " << result->pointSpacing << ", " << result->seconds << " s\n";
  EXPECT_NEAR(result->pointSpacing, 2 * r / std::sqrt(20000.0) * 0.5, 0.05);
  ASSERT_GT(m.F.rows(), 1000);
  EXPECT_LT(m.F.rows(), result->poissonFaces);  // Poisson's closed surface was trimmed
  double sq = 0, worstOut = 0;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const double dz = m.V(v, 2) - height(m.V(v, 0), m.V(v, 1));
    sq += dz * dz;
    worstOut = std::max(worstOut, std::max(std::abs(m.V(v, 0)), std::abs(m.V(v, 1))) - r);
  }
  EXPECT_LT(std::sqrt(sq / double(m.V.rows())), 0.1);
  EXPECT_LT(worstOut, 4 * result->pointSpacing);  // no skirt beyond the data
  // Covers the sheet: the area is close to that of the true surface over the square.
  const double area = mesh::faceAreas(m.V, m.F).sum();
  EXPECT_GT(area, 0.95 * 4 * r * r);
  EXPECT_LT(area, 1.10 * 4 * r * r);
  int components = 0;
  mesh::faceComponents(m.F, int(m.V.rows()), &components);
  EXPECT_EQ(components, 1);
  EXPECT_EQ(m.C.rows(), m.V.rows());
  EXPECT_TRUE(std::filesystem::exists(result->logFile));
}

TEST(SurfaceMesher, TheRobustBoxLeavesOutOnlyPointsFarOffTheScene) {
  // A 100 × 80 sheet of 8000 points 0–5 mm high, 20 points at 12 mm (0.25 %, a fold's
  // flap) and 5 stray points 300 mm off.
  Eigen::MatrixX3d V(8025, 3);
  for (int i = 0; i < 8000; ++i) V.row(i) << (i % 100) * 1.0, (i / 100) * 1.0, (i % 7) * 5.0 / 6;
  for (int i = 0; i < 20; ++i) V.row(8000 + i) << 10 + i, 10, 12;
  for (int i = 0; i < 5; ++i) V.row(8020 + i) << 400 + i, -300, 200;
  const std::vector<char> inside = insideRobustBox(V, 0.005, 0.1);
  for (int i = 0; i < 8020; ++i) ASSERT_TRUE(inside[std::size_t(i)]) << "point " << i;
  for (int i = 8020; i < 8025; ++i) EXPECT_FALSE(inside[std::size_t(i)]) << "point " << i;
  // The flap is above the 99.5 % height (5 mm); the margin of 0.1 × 99 mm keeps it.
  const std::vector<char> noMargin = insideRobustBox(V, 0.005, 0.0);
  EXPECT_FALSE(noMargin[8000]);
  // Quantile 0 spans every point.
  const std::vector<char> all = insideRobustBox(V, 0.0, 0.0);
  EXPECT_EQ(std::count(all.begin(), all.end(), 1), 8025);
}

TEST(SurfaceMesher, StrayPointsFarOffDoNotSetThePoissonVoxel) {
  if (!programAvailable("colmap")) GTEST_SKIP() << "colmap is not installed";
  recto::test::TempDir dir;
  const double r = 30;
  mesh::TriangleMesh cloud = wavySheet(r, 20000, 0.05, 7);
  const Eigen::Index n = cloud.V.rows();
  cloud.V.conservativeResize(n + 10, 3);
  cloud.N.conservativeResize(n + 10, 3);
  cloud.C.conservativeResize(n + 10, 3);
  for (int i = 0; i < 10; ++i) {
    cloud.V.row(n + i) << 600.0 + i, -400.0, 300.0;
    cloud.N.row(n + i) << 0, 0, 1;
    cloud.C.row(n + i) << 20, 20, 20;
  }
  SurfaceMeshOptions options;
  options.threads = 2;
  auto result = meshPointCloud(cloud, dir.path(), options);
  ASSERT_TRUE(result.isOk()) << result.error().message;
  EXPECT_EQ(result->strayPoints, 10);
  // The sheet's own depth: a voxel of 1.5 spacings over its cube of 1.1 × 60 mm, spacing 0.21.
  const double spacing = 2 * r / std::sqrt(20000.0) * 0.5;
  EXPECT_EQ(result->depth, int(std::ceil(std::log2(1.1 * 2 * r / (1.5 * spacing)))));
  EXPECT_LT(result->mesh.V.col(0).maxCoeff(), r + 4 * result->pointSpacing);
  // With every point kept, the cube spans the strays and the depth is another.
  options.outlierQuantile = 0;
  auto all = meshPointCloud(cloud, dir.path() / "all", options);
  ASSERT_TRUE(all.isOk()) << all.error().message;
  EXPECT_EQ(all->strayPoints, 0);
  EXPECT_NE(all->depth, result->depth);
}

// A 2 × 1 strip of two squares, and points 0.1 apart over the left square only.
struct TwoSquareStrip {
  mesh::TriangleMesh surface, cloud;
  TwoSquareStrip() {
    surface.V.resize(6, 3);
    surface.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0;
    surface.F.resize(4, 3);
    surface.F << 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4;
    cloud.V.resize(121, 3);
    for (int i = 0; i <= 10; ++i) {
      for (int j = 0; j <= 10; ++j) cloud.V.row(i * 11 + j) << 0.1 * i, 0.1 * j, 0.0;
    }
  }
};

TEST(SurfaceMesher, TrimRemovesFacesFarFromThePoints) {
  const TwoSquareStrip strip;
  const auto out = trimToPoints(strip.surface, strip.cloud, 0.1, PointTrimOptions{});
  EXPECT_EQ(out.F.rows(), 2);
  EXPECT_EQ(out.V.rows(), 4);
  EXPECT_LE(out.V.col(0).maxCoeff(), 1.0);
}

TEST(SurfaceMesher, TheDensityTestCutsWhereOnlyLonePointsAre) {
  // A lone point on each of the right square's two outer corners: the distance test keeps the
  // right square; a density test of 3 points within 4 spacings cuts it (one point there), and
  // without one (the default) it stays.
  TwoSquareStrip strip;
  strip.cloud.V.conservativeResize(123, 3);
  strip.cloud.V.row(121) << 2, 0, 0;
  strip.cloud.V.row(122) << 2, 1, 0;
  PointTrimOptions trim;
  EXPECT_EQ(trimToPoints(strip.surface, strip.cloud, 0.1, trim).F.rows(), 4);
  trim.minNeighbours = 3;
  const auto cut = trimToPoints(strip.surface, strip.cloud, 0.1, trim);
  EXPECT_EQ(cut.F.rows(), 2);
  EXPECT_LE(cut.V.col(0).maxCoeff(), 1.0);
}

// A flat 70 × 20 mm grid surface (0.5 mm) over points on [0, 60] × [0, 20] (0.2 mm) that miss
// a disc of radius 1.5 mm about (15, 10) and one of radius 6 mm about (45, 10).
struct GappedSheet {
  mesh::TriangleMesh surface, cloud;
  GappedSheet() {
    const int nx = 141, ny = 41;
    surface.V.resize(nx * ny, 3);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) surface.V.row(j * nx + i) << 0.5 * i, 0.5 * j, 0.0;
    }
    surface.F.resize(2 * (nx - 1) * (ny - 1), 3);
    int f = 0;
    for (int j = 0; j + 1 < ny; ++j) {
      for (int i = 0; i + 1 < nx; ++i) {
        const int a = j * nx + i;
        surface.F.row(f++) << a, a + 1, a + nx + 1;
        surface.F.row(f++) << a, a + nx + 1, a + nx;
      }
    }
    std::vector<Eigen::Vector3d> points;
    for (int j = 0; j <= 100; ++j) {
      for (int i = 0; i <= 300; ++i) {
        const Eigen::Vector3d p(0.2 * i, 0.2 * j, 0.0);
        if ((p.head<2>() - Eigen::Vector2d(15, 10)).norm() < 1.5 || (p.head<2>() - Eigen::Vector2d(45, 10)).norm() < 6) continue;
        points.push_back(p);
      }
    }
    cloud.V.resize(Eigen::Index(points.size()), 3);
    for (std::size_t i = 0; i < points.size(); ++i) cloud.V.row(Eigen::Index(i)) = points[i].transpose();
  }
  // The distance from `centre` to the nearest vertex of `m`.
  static double clearance(const mesh::TriangleMesh& m, const Eigen::Vector2d& centre) {
    double d = 1e9;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) d = std::min(d, (m.V.row(v).head<2>().transpose() - centre).norm());
    return d;
  }
};

TEST(SurfaceMesher, TrimKeepsSmallEnclosedGapsButNotHolesOrTheOutline) {
  const GappedSheet sheet;
  PointTrimOptions trim;
  trim.maxGapAreaSpacings = 0;
  const auto cut = trimToPoints(sheet.surface, sheet.cloud, 0.2, trim);
  EXPECT_GT(GappedSheet::clearance(cut, {15, 10}), 0.7);  // the small gap was cut out
  trim.maxGapAreaSpacings = 600;  // 24 mm²: the small gap's ≈ 7 mm², the hole's ≈ 113 mm²
  const auto kept = trimToPoints(sheet.surface, sheet.cloud, 0.2, trim);
  EXPECT_LT(GappedSheet::clearance(kept, {15, 10}), 1e-9);  // the small gap stays
  EXPECT_GT(GappedSheet::clearance(kept, {45, 10}), 5.0);   // the hole stays open to the points' edge
  EXPECT_LT(kept.V.col(0).maxCoeff(), 61.0);                // and the outline stays at the points'
  EXPECT_EQ(mesh::boundaryLoops(kept.F, int(kept.V.rows())).size(), 2u);  // outline and hole
}

TEST(SurfaceMesher, BadInputIsAClearError) {
  recto::test::TempDir dir;
  SurfaceMeshOptions options;
  mesh::TriangleMesh empty;
  auto r1 = meshPointCloud(empty, dir.path(), options);
  ASSERT_FALSE(r1.isOk());
  EXPECT_EQ(r1.error().code, ErrorCode::BadInput);
  mesh::TriangleMesh noNormals = wavySheet(10, 1000, 0.0, 1);
  noNormals.N.resize(0, 3);
  auto r2 = meshPointCloud(noNormals, dir.path(), options);
  ASSERT_FALSE(r2.isOk());
  EXPECT_NE(r2.error().message.find("normals"), std::string::npos);
  mesh::TriangleMesh same = wavySheet(10, 1000, 0.0, 1);
  same.V.rowwise() = same.V.row(0);
  auto r3 = meshPointCloud(same, dir.path(), options);
  ASSERT_FALSE(r3.isOk());
  EXPECT_EQ(r3.error().code, ErrorCode::BadInput);
  options.colmapExecutable = "/nonexistent/colmap";
  auto r4 = meshPointCloud(wavySheet(10, 1000, 0.0, 1), dir.path(), options);
  ASSERT_FALSE(r4.isOk());
  EXPECT_EQ(r4.error().code, ErrorCode::NotFound);
  EXPECT_NE(r4.error().message.find("COLMAP"), std::string::npos);
  options = {};
  options.depth = 20;
  EXPECT_FALSE(options.Check().isOk());
}

}  // namespace
}  // namespace recto::reconstruct
