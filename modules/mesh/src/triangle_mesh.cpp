#include "recto/mesh/triangle_mesh.h"

#include <Eigen/Geometry>

#include <cmath>

namespace recto::mesh {

Eigen::MatrixX3d faceNormals(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  Eigen::MatrixX3d N(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    N.row(f) = length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  }
  return N;
}

Eigen::VectorXd faceAreas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  Eigen::VectorXd A(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    A(f) = 0.5 * (b - a).cross(c - a).norm();
  }
  return A;
}

Eigen::MatrixX3d vertexNormals(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d weighted = (b - a).cross(c - a);  // length = 2 × area
    for (int k = 0; k < 3; ++k) N.row(F(f, k)) += weighted.transpose();
  }
  for (Eigen::Index v = 0; v < N.rows(); ++v) {
    const double length = N.row(v).norm();
    if (length > 0) N.row(v) /= length;
  }
  return N;
}

double boundingBoxDiagonal(const Eigen::MatrixX3d& V) {
  if (V.rows() == 0) return 0.0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

double loopLength(const Eigen::MatrixX3d& V, const std::vector<int>& loop) {
  double length = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) length += (V.row(loop[i]) - V.row(loop[(i + 1) % loop.size()])).norm();
  return length;
}

Status validateMesh(const TriangleMesh& mesh) {
  const Eigen::Index nv = mesh.V.rows();
  for (Eigen::Index v = 0; v < nv; ++v) {
    if (!mesh.V.row(v).allFinite()) {
      return Error{ErrorCode::BadInput, "vertex " + std::to_string(v) + " has a non-finite position"};
    }
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv) {
        return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " refers to vertex " +
                                              std::to_string(mesh.F(f, k)) + " of " + std::to_string(nv)};
      }
    }
    if (mesh.F(f, 0) == mesh.F(f, 1) || mesh.F(f, 1) == mesh.F(f, 2) || mesh.F(f, 0) == mesh.F(f, 2)) {
      return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " repeats a vertex"};
    }
  }
  auto sized = [&](Eigen::Index rows, Eigen::Index expected, const char* what) -> Status {
    if (rows != 0 && rows != expected) {
      return Error{ErrorCode::BadInput, std::string(what) + " has " + std::to_string(rows) + " rows, expected " +
                                            std::to_string(expected)};
    }
    return {};
  };
  if (auto s = sized(mesh.N.rows(), nv, "normals"); !s) return s;
  if (auto s = sized(mesh.C.rows(), nv, "colours"); !s) return s;
  if (auto s = sized(mesh.FTC.rows(), mesh.F.rows(), "texture faces"); !s) return s;
  for (Eigen::Index f = 0; f < mesh.FTC.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.FTC(f, k) < 0 || mesh.FTC(f, k) >= mesh.TC.rows()) {
        return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " has an invalid texture coordinate index"};
      }
    }
  }
  for (const auto& [name, values] : mesh.vertexScalars) {
    if (auto s = sized(values.rows(), nv, ("vertex property " + name).c_str()); !s) return s;
  }
  for (const auto& [name, values] : mesh.faceScalars) {
    if (auto s = sized(values.rows(), mesh.F.rows(), ("face property " + name).c_str()); !s) return s;
  }
  // Zero area relative to the mesh's scale: a sliver 1e-12 of the squared diagonal.
  const double diagonal = boundingBoxDiagonal(mesh.V);
  const Eigen::VectorXd areas = faceAreas(mesh.V, mesh.F);
  for (Eigen::Index f = 0; f < areas.rows(); ++f) {
    if (!(areas(f) > 1e-12 * diagonal * diagonal)) {
      return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " has zero area"};
    }
  }
  return {};
}

}  // namespace recto::mesh
