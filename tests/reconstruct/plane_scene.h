#pragma once
// Analytic scenes for visibility and sampling tests: planar grids and pinhole cameras that
// look at a point from a given position.
#include <Eigen/Geometry>

#include "recto/mesh/triangle_mesh.h"
#include "recto/reconstruct/camera.h"

namespace recto::reconstruct::test {

/// An n×n grid over [x0, x0+size]² at height z, normal +z.
inline mesh::TriangleMesh planeGrid(int n, double size, double z = 0.0, double x0 = 0.0) {
  mesh::TriangleMesh mesh;
  mesh.V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) mesh.V.row(j * (n + 1) + i) << x0 + size * i / n, x0 + size * j / n, z;
  }
  mesh.F.resize(2 * n * n, 3);
  for (int j = 0, f = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      mesh.F.row(f++) << a, b, d;
      mesh.F.row(f++) << a, d, c;
    }
  }
  mesh.N = Eigen::MatrixX3d::Zero(mesh.V.rows(), 3);
  mesh.N.col(2).setOnes();
  return mesh;
}

/// A pinhole camera (focal f px, size w×h, principal point at the centre) at `centre` looking
/// at `target`, with image x roughly along world +x.
inline Camera lookAt(const Eigen::Vector3d& centre, const Eigen::Vector3d& target, double f, int w, int h, int id = 1) {
  const Eigen::Vector3d z = (target - centre).normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z * z.x();
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z * z.y();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  Camera c;
  c.imageId = id;
  c.imageName = "cam" + std::to_string(id) + ".png";
  c.intrinsics = {id, CameraModel::SimplePinhole, w, h, {f, w / 2.0, h / 2.0}};
  c.rotation = Eigen::Quaterniond(R);
  c.translation = -(R * centre);
  return c;
}

}  // namespace recto::reconstruct::test
