#include "recto/reconstruct/visibility.h"

#include <gtest/gtest.h>

#include "plane_scene.h"
#include "recto/reconstruct/view_selection.h"
#include "recto/mesh/topology.h"

namespace recto::reconstruct {
namespace {

// A 100 mm floor under a 20 mm square lid 50 mm above it, camera 400 mm over the middle.
struct OccluderScene {
  mesh::TriangleMesh floor = test::planeGrid(100, 100.0);
  mesh::TriangleMesh both;
  Camera camera = test::lookAt({50, 50, 400}, {50, 50, 0}, 4000, 6000, 6000);
  OccluderScene() {
    const mesh::TriangleMesh lid = test::planeGrid(10, 20.0, 50.0, 40.0);
    both.V.resize(floor.V.rows() + lid.V.rows(), 3);
    both.V << floor.V, lid.V;
    both.F.resize(floor.F.rows() + lid.F.rows(), 3);
    both.F << floor.F, (lid.F.array() + int(floor.V.rows())).matrix();
    both.N.resize(both.V.rows(), 3);
    both.N << floor.N, lid.N;
  }
  // Analytic shadow: the ray from floor point p to the camera crosses z = 50 inside the lid.
  [[nodiscard]] bool shadowed(const Eigen::Vector3d& p, double margin) const {
    const Eigen::Vector3d c = camera.centre();
    const Eigen::Vector3d q = p + (50.0 / c.z()) * (c - p);
    return q.x() > 40 - margin && q.x() < 60 + margin && q.y() > 40 - margin && q.y() < 60 + margin;
  }
};

TEST(Visibility, OcclusionMatchesTheAnalyticShadow) {
  OccluderScene scene;
  VisibilityOptions raw;
  raw.erode = false;
  auto vis = computeVisibility(scene.both.V, scene.both.F, scene.both.N, {scene.camera}, raw, JobContext::none());
  ASSERT_TRUE(vis.isOk()) << vis.error().message;
  int checked = 0, hidden = 0;
  for (Eigen::Index v = 0; v < scene.floor.V.rows(); ++v) {
    const Eigen::Vector3d p = scene.floor.V.row(v);
    if (scene.shadowed(p, 0.3) != scene.shadowed(p, -0.3)) continue;  // on the shadow's edge
    ++checked;
    hidden += scene.shadowed(p, 0);
    EXPECT_EQ(vis->sees(0, v), !scene.shadowed(p, 0)) << "floor vertex at " << p.transpose();
  }
  EXPECT_GT(checked, 9000);
  EXPECT_GT(hidden, 400);  // the lid hides a square of about 23 mm across
  for (Eigen::Index v = scene.floor.V.rows(); v < scene.both.V.rows(); ++v) EXPECT_TRUE(vis->sees(0, v));
}

TEST(Visibility, ErosionHidesTheRingAroundAnOcclusion) {
  OccluderScene scene;
  VisibilityOptions raw;
  raw.erode = false;
  auto plain = computeVisibility(scene.both.V, scene.both.F, scene.both.N, {scene.camera}, raw, JobContext::none());
  auto eroded = computeVisibility(scene.both.V, scene.both.F, scene.both.N, {scene.camera}, {}, JobContext::none());
  ASSERT_TRUE(plain.isOk() && eroded.isOk());
  int ring = 0;
  for (Eigen::Index v = 0; v < scene.floor.V.rows(); ++v) {
    EXPECT_TRUE(!eroded->sees(0, v) || plain->sees(0, v)) << "erosion only removes";
    ring += plain->sees(0, v) && !eroded->sees(0, v);
  }
  // One grid ring around the ~23 mm hidden square: about 4 × 24 vertices.
  EXPECT_GT(ring, 60);
  EXPECT_LT(ring, 140);
}

TEST(Visibility, BackFacingAndOutOfFrameAreInvisible) {
  const mesh::TriangleMesh floor = test::planeGrid(20, 100.0);
  const Camera below = test::lookAt({50, 50, -400}, {50, 50, 0}, 4000, 6000, 6000, 1);
  const Camera narrow = test::lookAt({50, 50, 400}, {50, 50, 0}, 40000, 6000, 6000, 2);  // 100 px/mm: sees ±30 mm
  auto vis = computeVisibility(floor.V, floor.F, floor.N, {below, narrow}, {}, JobContext::none());
  ASSERT_TRUE(vis.isOk());
  for (Eigen::Index v = 0; v < floor.V.rows(); ++v) {
    EXPECT_FALSE(vis->sees(0, v));
    const Eigen::Vector3d p = floor.V.row(v);
    const bool inside = std::abs(p.x() - 50) < 24 && std::abs(p.y() - 50) < 24;  // eroded by one 5 mm cell
    if (inside) {
      EXPECT_TRUE(vis->sees(1, v)) << p.transpose();
    }
    if (std::abs(p.x() - 50) > 31 || std::abs(p.y() - 50) > 31) {
      EXPECT_FALSE(vis->sees(1, v)) << p.transpose();
    }
  }
}

TEST(ViewSelection, PrefersTheFrontalCloseCameraAndWeightsSumToOne) {
  const mesh::TriangleMesh floor = test::planeGrid(10, 100.0);
  const Camera overhead = test::lookAt({50, 50, 400}, {50, 50, 0}, 4000, 6000, 6000, 1);
  const Camera oblique = test::lookAt({50 + 283, 50, 283}, {50, 50, 0}, 4000, 6000, 6000, 2);  // 45°, same distance
  const Camera far = test::lookAt({50, 50, 1200}, {50, 50, 0}, 12000, 6000, 6000, 3);         // frontal, 3× as far
  const std::vector<Camera> cameras = {oblique, far, overhead};
  auto vis = computeVisibility(floor.V, floor.F, floor.N, cameras, {}, JobContext::none());
  ASSERT_TRUE(vis.isOk());
  auto views = selectViews(floor.V, floor.N, cameras, *vis, {});
  ASSERT_TRUE(views.isOk()) << views.error().message;
  const Eigen::Index centre = 5 * 11 + 5;
  EXPECT_EQ(views->best(centre), 2);
  // E_oblique = 5·π/4 + 1 ≈ 4.93 > E_far = 0 + 3 > E_overhead = 1
  EXPECT_EQ(views->cameras(centre, 1), 1);
  EXPECT_EQ(views->cameras(centre, 2), 0);
  EXPECT_NEAR(views->weights.row(centre).sum(), 1.0, 1e-12);
  EXPECT_GT(views->weights(centre, 0), views->weights(centre, 1));
  EXPECT_GE(views->weights(centre, 1), views->weights(centre, 2));
  EXPECT_NEAR(views->penalty(centre), 1.0, 1e-9);
  ViewSelectionOptions one;
  one.blendCount = 1;
  auto single = selectViews(floor.V, floor.N, cameras, *vis, one);
  ASSERT_TRUE(single.isOk());
  EXPECT_DOUBLE_EQ(single->weights(centre, 0), 1.0);
}

}  // namespace
}  // namespace recto::reconstruct
