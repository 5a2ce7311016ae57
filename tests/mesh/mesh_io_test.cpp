#include "recto/mesh/mesh_io.h"

#include <gtest/gtest.h>

#include "grid_mesh.h"
#include "test_support.h"

namespace recto::mesh {
namespace {

TriangleMesh decoratedGrid() {
  TriangleMesh mesh = test::gridMesh(4, 3, 2.5);
  mesh.V.col(2) = mesh.V.col(0).array().sin();
  mesh.N = vertexNormals(mesh.V, mesh.F);
  mesh.C.resize(mesh.V.rows(), 3);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) mesh.C.row(v) << std::uint8_t(v), std::uint8_t(2 * v), 7;
  mesh.vertexScalars["flat_x"] = mesh.V.col(0);
  mesh.vertexScalars["dpi"] = Eigen::VectorXd::LinSpaced(mesh.V.rows(), 300, 700);
  mesh.faceScalars["j00"] = Eigen::VectorXd::LinSpaced(mesh.F.rows(), 0.5, 1.0);
  return mesh;
}

void expectSame(const TriangleMesh& a, const TriangleMesh& b, double tolerance) {
  ASSERT_EQ(a.V.rows(), b.V.rows());
  ASSERT_EQ(a.F, b.F);
  EXPECT_LT((a.V - b.V).cwiseAbs().maxCoeff(), tolerance);
  ASSERT_EQ(a.N.rows(), b.N.rows());
  if (a.N.rows() > 0) {
    EXPECT_LT((a.N - b.N).cwiseAbs().maxCoeff(), tolerance);
  }
  EXPECT_EQ(a.C, b.C);
  ASSERT_EQ(a.vertexScalars.size(), b.vertexScalars.size());
  for (const auto& [name, values] : a.vertexScalars) EXPECT_LT((values - b.vertexScalars.at(name)).cwiseAbs().maxCoeff(), tolerance * 1e3) << name;
  for (const auto& [name, values] : a.faceScalars) EXPECT_LT((values - b.faceScalars.at(name)).cwiseAbs().maxCoeff(), tolerance) << name;
}

TEST(MeshIo, PlyRoundTripsBinaryAsciiAndDouble) {
  recto::test::TempDir dir;
  const TriangleMesh mesh = decoratedGrid();
  for (auto [encoding, precise] : {std::pair{PlyEncoding::BinaryLittleEndian, false}, std::pair{PlyEncoding::Ascii, false},
                                   std::pair{PlyEncoding::BinaryLittleEndian, true}}) {
    PlyWriteOptions options;
    options.encoding = encoding;
    options.doublePrecision = precise;
    ASSERT_TRUE(writePly(dir / "m.ply", mesh, options).isOk());
    auto back = readPly(dir / "m.ply");
    ASSERT_TRUE(back.isOk()) << back.error().message;
    expectSame(mesh, *back, precise ? 1e-12 : 1e-5);
  }
}

TEST(MeshIo, PlyPolygonsAreFannedAndGarbageIsRejected) {
  recto::test::TempDir dir;
  recto::test::writeFile(dir / "quad.ply",
                         "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar int vertex_index\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  auto quad = readPly(dir / "quad.ply");
  ASSERT_TRUE(quad.isOk()) << quad.error().message;
  EXPECT_EQ(quad->F.rows(), 2);
  EXPECT_NEAR(faceAreas(quad->V, quad->F).sum(), 1.0, 1e-12);
  recto::test::writeFile(dir / "bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n0\n");
  auto bad = readPly(dir / "bad.ply");
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.error().message.find("truncated"), std::string::npos) << bad.error().message;
  recto::test::writeFile(dir / "index.ply",
                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n");
  EXPECT_FALSE(readPly(dir / "index.ply").isOk());
  recto::test::writeFile(dir / "text.ply", "hello");
  EXPECT_FALSE(readPly(dir / "text.ply").isOk());
}

TEST(MeshIo, ObjRoundTripsWithTexture) {
  recto::test::TempDir dir;
  TriangleMesh mesh = test::gridMesh(3, 2);
  mesh.TC = mesh.V.leftCols(2) / 3.0;
  mesh.FTC = mesh.F;
  mesh.texture = "folio.png";
  ASSERT_TRUE(writeObj(dir / "folio.obj", mesh).isOk());
  EXPECT_TRUE(std::filesystem::exists(dir / "folio.mtl"));
  auto back = readObj(dir / "folio.obj");
  ASSERT_TRUE(back.isOk()) << back.error().message;
  EXPECT_EQ(back->F, mesh.F);
  EXPECT_EQ(back->FTC, mesh.FTC);
  EXPECT_LT((back->V - mesh.V).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((back->TC - mesh.TC).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(back->texture, "folio.png");
}

TEST(MeshIo, ObjNegativeIndicesAndErrorsWithLineNumbers) {
  recto::test::TempDir dir;
  recto::test::writeFile(dir / "neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  auto neg = readObj(dir / "neg.obj");
  ASSERT_TRUE(neg.isOk());
  EXPECT_EQ(neg->F.row(0), Eigen::RowVector3i(0, 1, 2));
  recto::test::writeFile(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  auto bad = readObj(dir / "bad.obj");
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.error().message.find(":3:"), std::string::npos) << bad.error().message;
}

TEST(MeshIo, ReadsTheSharedRealMeshes) {
  auto data = recto::test::sharedData();
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  auto lion = readMesh(*data / "meshes/libigl_lion.off");
  ASSERT_TRUE(lion.isOk()) << lion.error().message;
  EXPECT_GT(lion->F.rows(), 1000);
  auto sceaux = readMesh(*data / "meshes/openmvs_sceaux_scene_mesh.ply");
  ASSERT_TRUE(sceaux.isOk()) << sceaux.error().message;
  EXPECT_GT(sceaux->F.rows(), 14000);
}

TEST(MeshIo, ValidateFindsNaNAndDegenerateFaces) {
  TriangleMesh mesh = test::gridMesh(2, 2);
  EXPECT_TRUE(validateMesh(mesh).isOk());
  TriangleMesh nan = mesh;
  nan.V(4, 1) = std::nan("");
  EXPECT_NE(validateMesh(nan).error().message.find("vertex 4"), std::string::npos);
  TriangleMesh flat = mesh;
  flat.V.row(4) = flat.V.row(0);  // collapses faces onto a line
  EXPECT_FALSE(validateMesh(flat).isOk());
  TriangleMesh out = mesh;
  out.F(1, 2) = 99;
  EXPECT_NE(validateMesh(out).error().message.find("face 1"), std::string::npos);
}

}  // namespace
}  // namespace recto::mesh
