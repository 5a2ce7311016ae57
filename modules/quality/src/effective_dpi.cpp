#include "recto/quality/effective_dpi.h"

#include <cmath>
#include <limits>

namespace recto::quality {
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
    const reconstruct::Sampling s = reconstruct::samplingAt(cameras[std::size_t(weighted)], p, n, mmPerUnit);
    maps.dpi(v) = s.dpi;
    maps.anisotropy(v) = s.anisotropy;
    maps.camera(v) = weighted;
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (!visibility.sees(c, v)) continue;
      const reconstruct::Sampling candidate = reconstruct::samplingAt(cameras[c], p, n, mmPerUnit);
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
