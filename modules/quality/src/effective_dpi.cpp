#include "recto/quality/effective_dpi.h"

#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace recto::quality {
namespace {

// Any unit vector orthogonal to n.
Eigen::Vector3d orthogonal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(axis).normalized();
}

}  // namespace

Sampling samplingAt(const reconstruct::Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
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

DpiMaps computeDpiMaps(const Eigen::MatrixX3d& V, const Eigen::MatrixX3d& N,
                       const std::vector<reconstruct::Camera>& cameras, const reconstruct::Visibility& visibility,
                       const reconstruct::ViewSelection& views, double mmPerUnit) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DpiMaps maps;
  maps.dpi = Eigen::VectorXd::Constant(V.rows(), nan);
  maps.anisotropy = Eigen::VectorXd::Constant(V.rows(), nan);
  maps.camera = Eigen::VectorXi::Constant(V.rows(), -1);
  maps.bestDpi = Eigen::VectorXd::Constant(V.rows(), nan);
  maps.bestAnisotropy = Eigen::VectorXd::Constant(V.rows(), nan);
  maps.bestCamera = Eigen::VectorXi::Constant(V.rows(), -1);
#pragma omp parallel for schedule(dynamic, 1024)
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Eigen::Vector3d p = V.row(v), n = N.row(v);
    const int weighted = views.best(v);
    if (weighted < 0) continue;
    const Sampling s = samplingAt(cameras[std::size_t(weighted)], p, n, mmPerUnit);
    maps.dpi(v) = s.dpi;
    maps.anisotropy(v) = s.anisotropy;
    maps.camera(v) = weighted;
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (!visibility.sees(c, v)) continue;
      const Sampling candidate = samplingAt(cameras[c], p, n, mmPerUnit);
      if (!(candidate.dpi <= maps.bestDpi(v))) {  // also true while bestDpi is NaN
        maps.bestDpi(v) = candidate.dpi;
        maps.bestAnisotropy(v) = candidate.anisotropy;
        maps.bestCamera(v) = int(c);
      }
    }
  }
  return maps;
}

}  // namespace recto::quality
