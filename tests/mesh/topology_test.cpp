#include "recto/mesh/topology.h"

#include <gtest/gtest.h>

#include "grid_mesh.h"
#include "recto/mesh/mesh_io.h"
#include "test_support.h"

namespace recto::mesh {
namespace {

TEST(Topology, GridIsADiscWithKnownCounts) {
  const TriangleMesh grid = test::gridMesh(4, 3);
  const TopologySummary s = describeTopology(grid.F, int(grid.V.rows()));
  EXPECT_EQ(s.vertices, 20);
  EXPECT_EQ(s.faces, 24);
  EXPECT_EQ(s.edges, 4 * 4 + 5 * 3 + 12);  // horizontal + vertical + diagonals
  EXPECT_EQ(s.eulerCharacteristic, 1);
  EXPECT_EQ(s.boundaryLoops, 1);
  EXPECT_EQ(s.genus, 0);
  EXPECT_TRUE(checkDisc(grid.F, int(grid.V.rows())).isOk());
  const auto loops = boundaryLoops(grid.F, int(grid.V.rows()));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 14u);  // perimeter vertices of a 4×3 grid
}

TEST(Topology, HoleAndPiecesAreReported) {
  TriangleMesh grid = test::gridMesh(3, 3);
  // Remove the two faces of the centre square: a hole.
  Eigen::MatrixX3i F(grid.F.rows() - 2, 3);
  for (int f = 0, g = 0; f < grid.F.rows(); ++f) {
    if (f != 8 && f != 9) F.row(g++) = grid.F.row(f);
  }
  auto status = checkDisc(F, int(grid.V.rows()));
  ASSERT_FALSE(status.isOk());
  EXPECT_NE(status.error().message.find("2 boundary loops"), std::string::npos) << status.error().message;

  Eigen::MatrixX3i two(2, 3);
  two << 0, 1, 4, 10, 11, 14;
  int count = 0;
  faceComponents(two, int(grid.V.rows()), &count);
  EXPECT_EQ(count, 2);
  EXPECT_NE(checkDisc(two, int(grid.V.rows())).error().message.find("disconnected"), std::string::npos);
}

TEST(Topology, NonManifoldEdgesAndBowTiesAreFound) {
  Eigen::MatrixX3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  Eigen::MatrixX3i fin(3, 3);
  fin << 0, 1, 2, 1, 0, 3, 0, 1, 4;  // edge 0-1 shared by three faces
  EXPECT_EQ(edgeTopology(fin, 5).nonManifoldEdges.size(), 1u);
  EXPECT_NE(checkDisc(fin, 5).error().message.find("non-manifold edges"), std::string::npos);
  Eigen::MatrixX3i bowtie(2, 3);
  bowtie << 0, 1, 2, 0, 3, 4;  // two triangles meeting at vertex 0 only
  EXPECT_EQ(nonManifoldVertices(bowtie, 5), std::vector<int>{0});
}

TEST(Topology, ClosedSurfaceHasNoBoundary) {
  Eigen::MatrixX3i tetra(4, 3);
  tetra << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  const TopologySummary s = describeTopology(tetra, 4);
  EXPECT_EQ(s.boundaryLoops, 0);
  EXPECT_EQ(s.eulerCharacteristic, 2);
  EXPECT_NE(checkDisc(tetra, 4).error().message.find("closed"), std::string::npos);
}

TEST(Topology, SharedMeshesDiscsAndTheBeetleWithHoles) {
  auto data = recto::test::sharedData();
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  for (const char* disc : {"meshes/libigl_camelhead.off", "meshes/libigl_lion.off"}) {
    auto mesh = readMesh(*data / disc);
    ASSERT_TRUE(mesh.isOk());
    EXPECT_TRUE(checkDisc(mesh->F, int(mesh->V.rows())).isOk()) << disc << ": " << checkDisc(mesh->F, int(mesh->V.rows())).error().message;
  }
  auto beetle = readMesh(*data / "meshes/libigl_beetle.off");
  ASSERT_TRUE(beetle.isOk());
  const TopologySummary s = describeTopology(beetle->F, int(beetle->V.rows()));
  EXPECT_EQ(s.boundaryLoops, 11);
  EXPECT_FALSE(checkDisc(beetle->F, int(beetle->V.rows())).isOk());
}

}  // namespace
}  // namespace recto::mesh
