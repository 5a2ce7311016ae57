#include "recto/reconstruct/camera_sampling.h"

#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace recto::reconstruct {
namespace {

// Any unit vector orthogonal to n.
Eigen::Vector3d orthogonal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(axis).normalized();
}

}  // namespace

Sampling samplingAt(const Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                    double mmPerUnit) {
  const Eigen::Vector3d t1 = orthogonal(n), t2 = n.cross(t1);
  const double h = 1e-4 * (camera.centre() - p).norm();  // model units
  Eigen::Matrix2d J;  // pixels per model unit along (t1, t2)
  J.col(0) = (camera.project(p + h * t1) - camera.project(p - h * t1)) / (2 * h);
  J.col(1) = (camera.project(p + h * t2) - camera.project(p - h * t2)) / (2 * h);
  J *= 25.4 / mmPerUnit;  // → pixels per inch
  const Eigen::Vector2d sigma = Eigen::JacobiSVD<Eigen::Matrix2d>(J).singularValues();
  Sampling s;
  s.dpiMajor = sigma(0);
  s.dpiMinor = sigma(1);
  s.dpi = std::sqrt(sigma(0) * sigma(1));
  s.anisotropy = sigma(1) > 0 ? sigma(0) / sigma(1) : std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace recto::reconstruct
