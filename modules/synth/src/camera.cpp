#include "recto/synth/camera.h"

namespace recto::synth {

const char* imageRoleName(ImageRole role) {
  switch (role) {
    case ImageRole::Overview: return "overview";
    case ImageRole::CloseUp: return "close-up";
    case ImageRole::Fold: return "fold";
  }
  return "?";
}

Eigen::Vector2d Camera::distort(const Eigen::Vector2d& u) const {
  const double r2 = u.squaredNorm();
  return u * (1 + k1 * r2 + k2 * r2 * r2);
}

Eigen::Vector2d Camera::undistort(const Eigen::Vector2d& d) const {
  Eigen::Vector2d u = d;
  for (int i = 0; i < 30; ++i) {
    const double r2 = u.squaredNorm();
    const Eigen::Vector2d next = d / (1 + k1 * r2 + k2 * r2 * r2);
    if ((next - u).squaredNorm() < 1e-26) return next;
    u = next;
  }
  return u;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& X) const {
  const Eigen::Vector3d c = R * X + t;
  if (c.z() <= 1e-9) return std::nullopt;
  const Eigen::Vector2d d = distort(Eigen::Vector2d(c.x() / c.z(), c.y() / c.z()));
  return Eigen::Vector2d(f * d.x() + cx, f * d.y() + cy);
}

Eigen::Vector3d Camera::rayDirection(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d u = undistort(Eigen::Vector2d((pixel.x() - cx) / f, (pixel.y() - cy) / f));
  return (R.transpose() * Eigen::Vector3d(u.x(), u.y(), 1.0)).normalized();
}

Eigen::Matrix<double, 2, 3> Camera::projectionJacobian(const Eigen::Vector3d& X) const {
  const Eigen::Vector3d c = R * X + t;
  const double iz = 1.0 / c.z();
  const Eigen::Vector2d u(c.x() * iz, c.y() * iz);
  Eigen::Matrix<double, 2, 3> du;
  du << iz, 0, -c.x() * iz * iz, 0, iz, -c.y() * iz * iz;
  const double r2 = u.squaredNorm();
  const double s = 1 + k1 * r2 + k2 * r2 * r2;
  const Eigen::Matrix2d dd = s * Eigen::Matrix2d::Identity() + u * ((2 * k1 + 4 * k2 * r2) * u).transpose();
  return f * dd * du * R;
}

}  // namespace recto::synth
