// Intact page edges against constructed sheets: the straight sides of a rectangular sheet are
// found as the page's top, bottom, left and right, point by point on those sides; a ragged
// (burnt) side, a side far off the page's axes and a sheet too small for a window are not.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../mesh/grid_mesh.h"
#include "recto/restore/page_edges.h"

namespace recto::restore {
namespace {

constexpr double kWidth = 200, kHeight = 300, kStep = 2.5;

struct Sheet {
  Eigen::MatrixX3i F;
  Eigen::MatrixX2d uv;  // page mm, v up: (0, 0) bottom left
};

// A grid sheet of kWidth × kHeight mm; `ragged` moves the right and top sides' vertices in and
// out by a product of sines at the burnt edges' scales (16 and 45 mm, up to 3 mm).
Sheet rectangle(bool ragged) {
  const int nx = int(kWidth / kStep), ny = int(kHeight / kStep);
  const mesh::TriangleMesh grid = mesh::test::gridMesh(nx, ny, kStep);
  Sheet s{grid.F, grid.V.leftCols(2)};
  const auto burnt = [](double t) {
    return 1.5 + 1.5 * std::sin(t / 16.0 * 2 * std::numbers::pi) * std::cos(t / 45.0 * 2 * std::numbers::pi);
  };
  for (Eigen::Index v = 0; ragged && v < s.uv.rows(); ++v) {
    const double x = s.uv(v, 0), y = s.uv(v, 1);
    if (v % (nx + 1) == nx) s.uv(v, 0) -= burnt(y);
    if (v / (nx + 1) == ny) s.uv(v, 1) -= burnt(x);
  }
  return s;
}

Eigen::Vector2d position(const Sheet& s, const SurfacePoint& p) {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) q += p.barycentric(k) * s.uv.row(s.F(p.face, k)).transpose();
  return q;
}

TEST(PageEdges, TheStraightSidesOfASheetAreItsEdges) {
  const Sheet s = rectangle(false);
  auto edges = findIntactEdges(s.F, s.uv, "edge");
  ASSERT_TRUE(edges.isOk()) << edges.error().message;
  ASSERT_EQ(edges->horizontals.size(), 2u);
  ASSERT_EQ(edges->verticals.size(), 2u);
  const PageEdgeOptions options;
  const auto check = [&](const std::vector<SurfacePoint>& points, const std::string& id, bool horizontal) {
    const double side = id.find("top") != std::string::npos ? kHeight : id.find("right") != std::string::npos ? kWidth : 0.0;
    double lo = 1e9, hi = -1e9;
    for (const SurfacePoint& p : points) {
      const Eigen::Vector2d q = position(s, p);
      EXPECT_NEAR(horizontal ? q.y() : q.x(), side, 1e-9) << id;
      lo = std::min(lo, horizontal ? q.x() : q.y());
      hi = std::max(hi, horizontal ? q.x() : q.y());
    }
    // The run stops where the corner's stretch bends: within a window of each end.
    EXPECT_GE(hi - lo, (horizontal ? kWidth : kHeight) - 2 * options.windowMm) << id;
    for (std::size_t k = 1; k < points.size(); ++k) {
      const Eigen::Vector2d a = position(s, points[k - 1]), b = position(s, points[k]);
      // Page order: left to right, top to bottom, about pointSpacingMm apart.
      EXPECT_GT(horizontal ? b.x() - a.x() : a.y() - b.y(), 0.0) << id;
      EXPECT_LE((b - a).norm(), options.pointSpacingMm + kStep + 1e-9) << id;
    }
  };
  for (const TextLine& line : edges->horizontals) check(line.points, line.id, true);
  for (const Vertical& v : edges->verticals) check(v.points, v.id, false);
  EXPECT_TRUE((edges->horizontals[0].id == "edge-top-1") != (edges->horizontals[1].id == "edge-top-1"));
  EXPECT_TRUE((edges->verticals[0].id == "edge-left-1") != (edges->verticals[1].id == "edge-left-1"));
}

TEST(PageEdges, ARaggedSideIsNoEdge) {
  const Sheet s = rectangle(true);
  auto edges = findIntactEdges(s.F, s.uv, "edge");
  ASSERT_TRUE(edges.isOk()) << edges.error().message;
  ASSERT_EQ(edges->horizontals.size(), 1u);
  EXPECT_EQ(edges->horizontals[0].id, "edge-bottom-1");
  ASSERT_EQ(edges->verticals.size(), 1u);
  EXPECT_EQ(edges->verticals[0].id, "edge-left-1");
  // The straight sides reach the burnt ones, but do not turn along them.
  for (const SurfacePoint& p : edges->horizontals[0].points) EXPECT_NEAR(position(s, p).y(), 0.0, 1e-9);
  double top = 0;
  for (const SurfacePoint& p : edges->verticals[0].points) {
    EXPECT_NEAR(position(s, p).x(), 0.0, 1e-9);
    top = std::max(top, position(s, p).y());
  }
  EXPECT_GT(top, kHeight - PageEdgeOptions{}.windowMm);
}

TEST(PageEdges, OnlySidesAlongTheTextOrTheMarginsCount) {
  const Sheet s = rectangle(false);
  for (const double deg : {5.0, 30.0}) {
    const double a = deg * std::numbers::pi / 180;
    Eigen::Matrix2d R;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    const Eigen::MatrixX2d turned = s.uv * R.transpose();
    auto edges = findIntactEdges(s.F, turned, "edge");
    ASSERT_TRUE(edges.isOk()) << edges.error().message;
    const std::size_t expected = deg < PageEdgeOptions{}.maxAngleDeg ? 2u : 0u;
    EXPECT_EQ(edges->horizontals.size(), expected) << deg << "°";
    EXPECT_EQ(edges->verticals.size(), expected) << deg << "°";
  }
}

TEST(PageEdges, BadInputIsRefused) {
  const Sheet s = rectangle(false);
  EXPECT_FALSE(findIntactEdges(s.F, s.uv.topRows(10), "edge").isOk());
  Eigen::MatrixX2d broken = s.uv;
  broken(0, 0) = std::nan("");
  EXPECT_FALSE(findIntactEdges(s.F, broken, "edge").isOk());
  PageEdgeOptions options;
  options.maxAngleDeg = 60;
  EXPECT_FALSE(findIntactEdges(s.F, s.uv, "edge", options).isOk());
  // A sheet shorter than two windows has no edge, and that is no error.
  options = {};
  options.windowMm = 600;
  auto none = findIntactEdges(s.F, s.uv, "edge", options);
  ASSERT_TRUE(none.isOk());
  EXPECT_TRUE(none->horizontals.empty() && none->verticals.empty());
}

}  // namespace
}  // namespace recto::restore
