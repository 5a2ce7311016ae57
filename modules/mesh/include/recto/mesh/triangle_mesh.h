#pragma once
/// The triangle mesh every Recto stage passes around: positions, faces, and the optional
/// attributes the pipeline attaches (normals, colours, texture coordinates, named scalars).
#include <cstdint>
#include <map>
#include <string>

#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::mesh {

/// A triangle mesh. Optional attributes have 0 rows when absent.
struct TriangleMesh {
  Eigen::MatrixX3d V;  ///< #V×3 vertex positions (millimetres for a sheet in its metric frame)
  Eigen::MatrixX3i F;  ///< #F×3 vertex indices, counter-clockwise seen from the front
  Eigen::MatrixX3d N;  ///< #V×3 unit vertex normals, or 0 rows
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 3> C;  ///< #V×3 RGB vertex colours, or 0 rows
  Eigen::MatrixX2d TC;   ///< #T×2 texture coordinates in [0,1]², v up (OBJ convention), or 0 rows
  Eigen::MatrixX3i FTC;  ///< #F×3 indices into TC per face corner, or 0 rows
  std::string texture;   ///< texture image file, relative to the mesh file's folder, or empty
  std::map<std::string, Eigen::VectorXd> vertexScalars;  ///< named #V values (flat_x, dpi, …)
  std::map<std::string, Eigen::VectorXd> faceScalars;    ///< named #F values

  [[nodiscard]] Eigen::Index vertexCount() const { return V.rows(); }
  [[nodiscard]] Eigen::Index faceCount() const { return F.rows(); }
  [[nodiscard]] bool hasTexture() const { return TC.rows() > 0 && FTC.rows() == F.rows(); }
};

/// Checks that indices are in range, every position is finite, attributes have matching
/// sizes and no triangle has zero area (relative to the mesh's size). BadInput naming the
/// first offending vertex or face.
Status validateMesh(const TriangleMesh& mesh);

/// #F×3 unit face normals (zero for degenerate faces).
Eigen::MatrixX3d faceNormals(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
/// #F face areas, in the square of V's unit.
Eigen::VectorXd faceAreas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
/// #V×3 area-weighted unit vertex normals.
Eigen::MatrixX3d vertexNormals(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
/// Length of the bounding box diagonal.
double boundingBoxDiagonal(const Eigen::MatrixX3d& V);
/// Length of a closed polyline through rows of V (e.g. a boundary loop), last back to first.
double loopLength(const Eigen::MatrixX3d& V, const std::vector<int>& loop);

}  // namespace recto::mesh
