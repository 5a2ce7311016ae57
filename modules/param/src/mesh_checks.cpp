#include <Eigen/Dense>

#include "mesh_checks.h"

#include <string>

#include "recto/mesh/topology.h"
#include "recto/mesh/triangle_mesh.h"

namespace recto::param::detail {

Status validateForParam(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, TopologyRequirement requirement) {
  if (F.rows() == 0) return Error{ErrorCode::BadInput, "the mesh has no faces"};
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    if (!V.row(v).allFinite()) {
      return Error{ErrorCode::BadInput, "vertex " + std::to_string(v) + " has a non-finite position"};
    }
  }
  const Eigen::Index nv = V.rows();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (F(f, k) < 0 || F(f, k) >= nv) {
        return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " refers to vertex " +
                                              std::to_string(F(f, k)) + " of " + std::to_string(nv)};
      }
    }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2)) {
      return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " repeats a vertex"};
    }
  }
  const double diagonal = mesh::boundingBoxDiagonal(V);
  const double minArea = 1e-12 * diagonal * diagonal;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    if (!(0.5 * (b - a).cross(c - a).norm() > minArea)) {
      return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " has zero area (a degenerate triangle)"};
    }
  }
  if (requirement == TopologyRequirement::Disc) return mesh::checkDisc(F, int(nv));
  if (requirement == TopologyRequirement::ManifoldEdges) {
    const mesh::EdgeTopology t = mesh::edgeTopology(F, int(nv));
    if (!t.nonManifoldEdges.empty()) {
      return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(t.nonManifoldEdges.size()) +
                                            " non-manifold edges (shared by more than two triangles)"};
    }
    return {};
  }
  const mesh::TopologySummary s = mesh::describeTopology(F, int(nv));
  if (s.nonManifoldEdges > 0) {
    return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(s.nonManifoldEdges) +
                                          " non-manifold edges (shared by more than two triangles)"};
  }
  if (s.nonManifoldVertices > 0) {
    return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(s.nonManifoldVertices) +
                                          " non-manifold (bow-tie) vertices"};
  }
  if (s.components != 1) {
    return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(s.components) + " disconnected pieces"};
  }
  if (s.boundaryLoops == 0) return Error{ErrorCode::BadInput, "the mesh is closed (no boundary); it cannot be flattened"};
  return {};
}

}  // namespace recto::param::detail
