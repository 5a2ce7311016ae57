#include "recto/param/triangle_frames.h"

#include <Eigen/Geometry>

namespace recto::param {

TriangleFrames triangleFrames(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  TriangleFrames fr;
  const Eigen::Index nf = F.rows();
  fr.e1.resize(nf, 3);
  fr.e2.resize(nf, 3);
  fr.normal.resize(nf, 3);
  fr.area.resize(nf);
  fr.gradient.setZero(nf, 6);
  fr.corners.setZero(nf, 6);
  for (Eigen::Index t = 0; t < nf; ++t) {
    const Eigen::Vector3d p0 = V.row(F(t, 0)), p1 = V.row(F(t, 1)), p2 = V.row(F(t, 2));
    const Eigen::Vector3d a = p1 - p0, b = p2 - p0;
    const Eigen::Vector3d n = a.cross(b);
    const double twiceArea = n.norm(), la = a.norm();
    if (!(twiceArea > 0) || !(la > 0)) {
      fr.e1.row(t).setZero();
      fr.e2.row(t).setZero();
      fr.normal.row(t).setZero();
      fr.area(t) = 0;
      continue;
    }
    const Eigen::Vector3d nn = n / twiceArea, e1 = a / la, e2 = nn.cross(e1);
    fr.e1.row(t) = e1;
    fr.e2.row(t) = e2;
    fr.normal.row(t) = nn;
    fr.area(t) = 0.5 * twiceArea;
    const double x1 = la, x2 = b.dot(e1), y2 = b.dot(e2);
    fr.corners.row(t) << 0, 0, x1, 0, x2, y2;
    // Gradient of the hat functions on the triangle (0,0), (x1,0), (x2,y2): 1/(2A)·rot90(opposite edge).
    const double inv = 1.0 / (x1 * y2);
    // Opposite edges e_k = p_{k+2} − p_{k+1}; grad φ_k = (−e_k.y, e_k.x)/(2A) for CCW triangles.
    const double ex[3] = {x2 - x1, 0 - x2, x1 - 0};
    const double ey[3] = {y2 - 0, 0 - y2, 0 - 0};
    for (int k = 0; k < 3; ++k) {
      fr.gradient(t, k) = -ey[k] * inv;
      fr.gradient(t, 3 + k) = ex[k] * inv;
    }
  }
  return fr;
}

std::vector<Eigen::Matrix2d> mapJacobians(const TriangleFrames& frames, const Eigen::MatrixX3i& F,
                                          const Eigen::MatrixX2d& UV) {
  std::vector<Eigen::Matrix2d> J(static_cast<std::size_t>(F.rows()));
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    Eigen::Matrix2d j = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 3; ++k) {
      const double gx = frames.gradient(t, k), gy = frames.gradient(t, 3 + k);
      const double u = UV(F(t, k), 0), v = UV(F(t, k), 1);
      j(0, 0) += u * gx;
      j(0, 1) += u * gy;
      j(1, 0) += v * gx;
      j(1, 1) += v * gy;
    }
    J[std::size_t(t)] = j;
  }
  return J;
}

}  // namespace recto::param
