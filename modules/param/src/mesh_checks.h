#pragma once
// Input checks shared by the solvers: data problems become BadInput with a reason.
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::param::detail {

enum class TopologyRequirement {
  Disc,                 // one component, manifold, one boundary loop, genus 0
  ConnectedWithBoundary, // one component, manifold, at least one boundary loop
  ManifoldEdges          // any number of pieces and boundaries; no edge with more than two faces
};

/// What the linear-time topology pass found about a mesh (filled by validateForParam when the
/// mesh is edge- and vertex-manifold and consistently oriented; `valid` says so).
struct MeshTopologyInfo {
  bool valid = false;
  /// Undirected edges (v0 < v1) with their faces (f1 = −1 on the boundary).
  std::vector<int> edgeV0, edgeV1, edgeF0, edgeF1;
  /// Boundary loops as vertex cycles in the faces' orientation, longest first, each starting at
  /// its smallest vertex (as mesh::boundaryLoops orders them).
  std::vector<std::vector<int>> loops;
  int components = 0;
};

/// Finite positions, indices in range, no repeated corner, no zero-area face (relative to the
/// bounding box), then the topology requirement. One sort-free pass over the half-edges decides
/// the common (valid, oriented, manifold) case; anything else falls back to recto::mesh's
/// checks for the exact reason. `info`, when given, receives the pass's findings.
Status validateForParam(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, TopologyRequirement requirement,
                        MeshTopologyInfo* info = nullptr);

/// The linear-time topology pass alone (indices must be valid). info.valid is false when the
/// mesh is not edge-manifold, vertex-manifold and consistently oriented.
void analyzeTopology(const Eigen::MatrixX3i& F, int vertexCount, MeshTopologyInfo& info);

}  // namespace recto::param::detail
