// LSCM against truths: planar meshes (similarity), cylinder patches and developable crumples
// (isometric unrollings), pins, patches, and the degenerate inputs that must be refused.
#include <gtest/gtest.h>

#include "recto/mesh/mesh_io.h"
#include "recto/param/distortion.h"
#include "recto/param/lscm.h"
#include "recto/param/patch.h"
#include "recto/param/poisson.h"
#include "sheet_meshes.h"
#include "test_support.h"

namespace recto::param {
namespace {

TEST(Lscm, PlanarMeshIsReproducedUpToSimilarity) {
  const mesh::TriangleMesh grid = test::planarGrid(30, 20, 1.5, 0.3);
  const Eigen::MatrixX3d V = test::rigidlyMoved(grid.V);
  auto r = lscm(V, grid.F);
  ASSERT_TRUE(r) << r.error().message;
  const double size = 45.0;
  EXPECT_LT(test::alignedError(r->uv, grid.V.leftCols(2), true), 1e-8 * size);
  // Same units: the free boundary result is scaled to the surface area, so the similarity is rigid.
  EXPECT_LT(test::alignedError(r->uv, grid.V.leftCols(2), false), 1e-8 * size);
  EXPECT_EQ(countFlipped(grid.F, r->uv), 0);
}

TEST(Lscm, ALargePlaneTakesTheSupernodalFactorizationAndStaysExact) {
  // 103k unknowns: above sparse_cholesky's switch to the supernodal factorization.
  const mesh::TriangleMesh grid = test::planarGrid(330, 310, 1.0, 0.1);
  ASSERT_GT(grid.V.rows(), 100002);
  ASSERT_EQ(countFlipped(grid.F, grid.V.leftCols(2)), 0);  // a valid planar mesh to reproduce
  const Eigen::MatrixX3d V = test::rigidlyMoved(grid.V);
  auto r = lscm(V, grid.F);
  ASSERT_TRUE(r) << r.error().message;
  // Rounding grows with the system's conditioning: both factorizations land near 1e-8 of the
  // size here, while a folded or mis-solved map is off by whole grid cells.
  EXPECT_LT(test::alignedError(r->uv, grid.V.leftCols(2), false), 1e-7 * 330.0);
  EXPECT_LT(r->report.residual, 1e-10);
}

TEST(Lscm, CylinderPatchUnrollsIsometrically) {
  const int n = 40, m = 25;
  const double R = 12, angle = 2.5, height = 20;
  const mesh::TriangleMesh cyl = test::cylinderPatch(n, m, R, angle, height);
  auto r = lscm(cyl.V, cyl.F);
  ASSERT_TRUE(r) << r.error().message;
  Eigen::MatrixX2d truth(cyl.V.rows(), 2);
  const double chord = 2 * R * std::sin(angle / n / 2);
  for (int j = 0; j <= m; ++j) {
    for (int i = 0; i <= n; ++i) truth.row(j * (n + 1) + i) << i * chord, height * j / m;
  }
  EXPECT_LT(test::alignedError(r->uv, truth, false), 1e-8 * height);
}

TEST(Lscm, DevelopableCrumpleHasUnitStretch) {
  const mesh::TriangleMesh sheet = test::crumpledSheet(60, 40, 2.0, 0.9, 37.0);
  auto r = lscm(sheet.V, sheet.F);
  ASSERT_TRUE(r) << r.error().message;
  auto d = distortion(sheet.V, sheet.F, r->uv);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->l2Stretch, 1.0, 1e-8);
  EXPECT_NEAR(d->lInfStretch, 1.0, 1e-6);
  EXPECT_EQ(d->flipped, 0);
  EXPECT_NEAR(d->flatArea / d->surfaceArea, 1.0, 1e-9);
  // A non-developable crumple is still flattened without folds and with stretch near 1.
  const mesh::TriangleMesh bumpy = test::crumpledSheet(60, 40, 2.0, 0.9, 37.0, 1.5);
  auto rb = lscm(bumpy.V, bumpy.F);
  ASSERT_TRUE(rb);
  auto db = distortion(bumpy.V, bumpy.F, rb->uv);
  EXPECT_EQ(db->flipped, 0);
  EXPECT_LT(db->l2Stretch, 1.05);
  EXPECT_GT(db->l2Stretch, 1.0);
}

TEST(Lscm, PinnedVerticesStayWhereTheyArePut) {
  const mesh::TriangleMesh grid = test::planarGrid(10, 10, 1.0, 0.2);
  LscmOptions options;
  options.boundary = LscmBoundary::Pinned;
  options.pinnedVertices = {0, 10};
  options.pinnedUv << 1, 2, 1, 22;  // 20 units apart, rotated by 90°: a similarity with scale 2
  auto r = lscm(grid.V, grid.F, options);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_DOUBLE_EQ(r->uv(0, 0), 1);
  EXPECT_DOUBLE_EQ(r->uv(10, 1), 22);
  Eigen::MatrixX2d expected(grid.V.rows(), 2);
  for (Eigen::Index v = 0; v < grid.V.rows(); ++v) expected.row(v) << 1 - 2 * grid.V(v, 1), 2 + 2 * grid.V(v, 0);
  EXPECT_LT((r->uv - expected).cwiseAbs().maxCoeff(), 1e-8);
  options.pinnedVertices = {3, 3};
  EXPECT_FALSE(lscm(grid.V, grid.F, options));
}

TEST(Lscm, PatchWithinRadiusFlattensIsometrically) {
  const mesh::TriangleMesh sheet = test::crumpledSheet(80, 80, 1.0, 0.7, 25.0);
  PatchExtractor extractor(sheet.V, sheet.F);
  SurfacePoint centre{2 * (40 * 80 + 40), Eigen::Vector3d(0.2, 0.3, 0.5)};
  PatchOptions po;
  po.radius = 15;
  auto patch = extractor.extract(centre, po);
  ASSERT_TRUE(patch) << patch.error().message;
  EXPECT_GT(patch->F.rows(), 900);
  EXPECT_LT(patch->F.rows(), 2 * 31 * 31);
  ASSERT_GE(patch->centreFace, 0);
  EXPECT_EQ(patch->faces[std::size_t(patch->centreFace)], centre.face);
  LscmOptions options;
  options.topology = LscmTopology::ConnectedWithBoundary;
  auto r = lscm(patch->V, patch->F, options);
  ASSERT_TRUE(r) << r.error().message;
  Eigen::MatrixX2d truth(patch->V.rows(), 2);
  for (std::size_t i = 0; i < patch->vertices.size(); ++i) {
    const int v = patch->vertices[i];
    truth.row(Eigen::Index(i)) << v % 81, v / 81;
  }
  EXPECT_LT(test::alignedError(r->uv, truth, false), 1e-8 * 30);
  EXPECT_FALSE(extractor.extract({-1, Eigen::Vector3d(1, 0, 0)}, po));
  po.radius = -1;
  EXPECT_FALSE(extractor.extract(centre, po));
}

void expectBadInput(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::string& words) {
  auto r = lscm(V, F);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::BadInput);
  EXPECT_NE(r.error().message.find(words), std::string::npos) << r.error().message;
}

TEST(Lscm, DegenerateInputsAreRefusedWithAReason) {
  mesh::TriangleMesh grid = test::planarGrid(6, 6);
  {  // zero-area triangle: three collinear corners
    Eigen::MatrixX3d V = grid.V;
    V.row(grid.F(20, 2)) = 0.5 * (V.row(grid.F(20, 0)) + V.row(grid.F(20, 1)));
    expectBadInput(V, grid.F, "zero area");
  }
  {  // NaN position
    Eigen::MatrixX3d V = grid.V;
    V(17, 1) = std::nan("");
    expectBadInput(V, grid.F, "non-finite");
  }
  {  // non-manifold edge: a third triangle on an interior edge
    Eigen::MatrixX3d V(grid.V.rows() + 1, 3);
    V << grid.V, Eigen::RowVector3d(3.5, 3.5, 2.0);
    Eigen::MatrixX3i F(grid.F.rows() + 1, 3);
    F << grid.F, Eigen::RowVector3i(grid.F(20, 0), grid.F(20, 1), int(grid.V.rows()));
    expectBadInput(V, F, "non-manifold");
  }
  {  // a hole: remove two interior triangles
    Eigen::MatrixX3i F(grid.F.rows() - 2, 3);
    F << grid.F.topRows(30), grid.F.bottomRows(grid.F.rows() - 32);
    expectBadInput(grid.V, F, "boundary loops");
  }
  {  // two pieces
    const mesh::TriangleMesh other = test::planarGrid(3, 3);
    Eigen::MatrixX3d V(grid.V.rows() + other.V.rows(), 3);
    V << grid.V, other.V.rowwise() + Eigen::RowVector3d(20, 0, 0);
    Eigen::MatrixX3i F(grid.F.rows() + other.F.rows(), 3);
    F << grid.F, other.F.array() + int(grid.V.rows());
    expectBadInput(V, F, "disconnected");
  }
  expectBadInput(grid.V, Eigen::MatrixX3i(0, 3), "no faces");
}

TEST(Lscm, SharedMeshes) {
  const auto data = recto::test::sharedData();
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  for (const char* name : {"meshes/libigl_camelhead.off", "meshes/libigl_lion.off", "meshes/openmvs_sceaux_scene_mesh.ply"}) {
    const auto path = *data / name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    auto mesh = mesh::readMesh(path);
    ASSERT_TRUE(mesh) << mesh.error().message;
    auto r = lscm(mesh->V, mesh->F);
    ASSERT_TRUE(r) << name << ": " << r.error().message;
    ASSERT_TRUE(r->uv.allFinite());
    auto d = distortion(mesh->V, mesh->F, r->uv);
    ASSERT_TRUE(d);
    EXPECT_NEAR(d->flatArea / d->surfaceArea, 1.0, 1e-9) << name;
    EXPECT_LT(d->flipped, mesh->F.rows() / 1000 + 1) << name;
    EXPECT_LT(r->report.residual, 1e-8) << name;
  }
  const auto beetle = *data / "meshes/libigl_beetle.off";
  if (std::filesystem::exists(beetle)) {
    auto mesh = mesh::readMesh(beetle);
    ASSERT_TRUE(mesh);
    auto r = lscm(mesh->V, mesh->F);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("11 boundary loops"), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace recto::param
