#pragma once
/// Combinatorial structure of a triangle mesh: edges, boundaries, components, manifoldness,
/// and the disc test every flattening needs.
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::mesh {

/// Undirected edges with their incident faces, built once per face set.
struct EdgeTopology {
  Eigen::MatrixX2i edges;        ///< #E×2 vertex indices, edges(e,0) < edges(e,1)
  Eigen::MatrixX2i edgeFaces;    ///< #E×2 incident faces (-1 when on the boundary)
  Eigen::MatrixX3i faceEdges;    ///< #F×3: faceEdges(f,k) is the edge opposite corner k
  std::vector<int> nonManifoldEdges;  ///< edges with more than two faces
  [[nodiscard]] bool isBoundary(int e) const { return edgeFaces(e, 1) < 0; }
};

/// Builds the edge structure; vertexCount bounds the indices in F.
EdgeTopology edgeTopology(const Eigen::MatrixX3i& F, int vertexCount);

/// Boundary loops as vertex cycles (in the faces' orientation), longest first.
std::vector<std::vector<int>> boundaryLoops(const Eigen::MatrixX3i& F, int vertexCount);

/// Component id per face (faces connected through shared edges) and the component count.
std::vector<int> faceComponents(const Eigen::MatrixX3i& F, int vertexCount, int* count = nullptr);

/// Vertices used by no face.
std::vector<int> unreferencedVertices(const Eigen::MatrixX3i& F, int vertexCount);

/// Whether every vertex's faces form one fan (no bow-tie vertices); lists the offenders.
std::vector<int> nonManifoldVertices(const Eigen::MatrixX3i& F, int vertexCount);

/// What describeTopology found.
struct TopologySummary {
  int vertices = 0, faces = 0, edges = 0;
  int components = 0;
  int boundaryLoops = 0;
  int nonManifoldEdges = 0;
  int nonManifoldVertices = 0;
  int unreferencedVertices = 0;
  int eulerCharacteristic = 0;  ///< V − E + F over referenced vertices
  int genus = 0;                ///< of a single connected orientable surface
};
TopologySummary describeTopology(const Eigen::MatrixX3i& F, int vertexCount);

/// Ok when the faces form one connected surface without non-manifold edges or bow-tie
/// vertices — what every flattening needs, holes allowed. BadInput saying what is wrong.
Status checkConnectedManifold(const TopologySummary& summary);

/// Ok when the faces form one connected, manifold surface with exactly one boundary loop and
/// genus 0 (a topological disc). Otherwise BadInput saying what is wrong, e.g. "the mesh has
/// 11 boundary loops (holes); a disc has one".
Status checkDisc(const Eigen::MatrixX3i& F, int vertexCount);

}  // namespace recto::mesh
