#pragma once
// Meshes with known flattenings for the param tests and benchmarks: planar grids placed in
// 3D, cylinder patches, and crumpled sheets (a developable extrusion of a wavy curve, with an
// optional smooth non-developable bump field).
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "recto/mesh/triangle_mesh.h"

namespace recto::param::test {

/// (n+1)×(m+1) grid of spacing h in the xy-plane, quads split along alternating diagonals;
/// `jitter` moves interior vertices by up to jitter·h (still a valid planar mesh).
inline mesh::TriangleMesh planarGrid(int n, int m, double h = 1.0, double jitter = 0.0, unsigned seed = 1) {
  mesh::TriangleMesh mesh;
  mesh.V.resize((n + 1) * (m + 1), 3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int j = 0; j <= m; ++j) {
    for (int i = 0; i <= n; ++i) {
      double x = i * h, y = j * h;
      if (jitter > 0 && i > 0 && i < n && j > 0 && j < m) x += jitter * h * uni(rng), y += jitter * h * uni(rng);
      mesh.V.row(j * (n + 1) + i) << x, y, 0.0;
    }
  }
  mesh.F.resize(2 * n * m, 3);
  int f = 0;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      if ((i + j) % 2 == 0) {
        mesh.F.row(f++) << a, b, d;
        mesh.F.row(f++) << a, d, c;
      } else {
        mesh.F.row(f++) << a, b, c;
        mesh.F.row(f++) << b, d, c;
      }
    }
  }
  return mesh;
}

/// The same vertices mapped by x → (x(u), y, z(u)) along a unit-speed planar curve whose
/// tangent angle is θ(s) = amplitude·sin(2π s / wavelength): every quad stays a planar
/// rectangle, so the mesh is exactly developable and its flattening is the grid itself.
/// `bump` adds a smooth non-developable height field of that amplitude (0: none).
inline mesh::TriangleMesh crumpledSheet(int n, int m, double h, double amplitude, double wavelength, double bump = 0.0) {
  mesh::TriangleMesh mesh = planarGrid(n, m, h);
  // Integrate the curve exactly per segment between grid columns (straight chords).
  std::vector<Eigen::Vector2d> curve(std::size_t(n) + 1);
  curve[0] = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) * h, theta = amplitude * std::sin(2 * M_PI * s / wavelength);
    curve[std::size_t(i) + 1] = curve[std::size_t(i)] + h * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  }
  for (int j = 0; j <= m; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double y = j * h;
      double z = curve[std::size_t(i)].y();
      if (bump != 0) z += bump * std::sin(0.37 * i * h) * std::cos(0.23 * y);
      mesh.V.row(j * (n + 1) + i) << curve[std::size_t(i)].x(), y, z;
    }
  }
  return mesh;
}

/// Patch of a cylinder of radius R: angles [0, angle], height [0, height], n×m quads. Its
/// unrolling is the rectangle of chord width 2R sin(Δθ/2) per column, exactly.
inline mesh::TriangleMesh cylinderPatch(int n, int m, double R, double angle, double height) {
  mesh::TriangleMesh mesh = planarGrid(n, m, 1.0);
  for (int j = 0; j <= m; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double t = angle * i / n;
      mesh.V.row(j * (n + 1) + i) << R * std::sin(t), height * j / m, R * (1 - std::cos(t));
    }
  }
  return mesh;
}

/// A rigid motion applied to all positions (a plane in general position).
inline Eigen::MatrixX3d rigidlyMoved(const Eigen::MatrixX3d& V) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  return (V * R.transpose()).rowwise() + Eigen::RowVector3d(5, -3, 2);
}

/// Max distance between uv and reference after the best rigid motion (scale = false) or
/// similarity (scale = true) of uv onto reference (Procrustes / Umeyama, no reflection).
inline double alignedError(const Eigen::MatrixX2d& uv, const Eigen::MatrixX2d& reference, bool scale) {
  const Eigen::RowVector2d ca = uv.colwise().mean(), cb = reference.colwise().mean();
  const Eigen::MatrixX2d a = uv.rowwise() - ca, b = reference.rowwise() - cb;
  const Eigen::Matrix2d M = a.transpose() * b;  // Σ a_i b_iᵀ
  const double angle = std::atan2(M(0, 1) - M(1, 0), M(0, 0) + M(1, 1));
  Eigen::Matrix2d R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  Eigen::MatrixX2d rotated = a * R.transpose();
  if (scale) rotated *= (rotated.array() * b.array()).sum() / rotated.squaredNorm();
  return (rotated - b).rowwise().norm().maxCoeff();
}

}  // namespace recto::param::test
