#include "recto/reconstruct/view_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace recto::reconstruct {

Status ViewSelectionOptions::Check() const {
  if (angleWeight < 0 || distanceWeight < 0 || angleWeight + distanceWeight <= 0) {
    return Error{ErrorCode::BadInput, "view selection weights must be non-negative and not both zero"};
  }
  if (blendCount < 1 || blendCount > 16) return Error{ErrorCode::BadInput, "ViewSelectionOptions.blendCount must be 1–16"};
  return {};
}

double viewPenalty(const Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double nearestDistance,
                   const ViewSelectionOptions& options) {
  const Eigen::Vector3d toCamera = camera.centre() - p;
  const double distance = toCamera.norm();
  const double angle = std::acos(std::clamp(n.dot(toCamera / distance), -1.0, 1.0));
  return options.angleWeight * angle + options.distanceWeight * distance / nearestDistance;
}

Result<ViewSelection> selectViews(const Eigen::MatrixX3d& V, const Eigen::MatrixX3d& N, const std::vector<Camera>& cameras,
                                  const Visibility& visibility, const ViewSelectionOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  if (visibility.visible.size() != cameras.size()) return Error{ErrorCode::BadInput, "visibility does not match the cameras"};
  const int k = options.blendCount;
  const double inf = std::numeric_limits<double>::infinity();
  ViewSelection out;
  out.cameras = Eigen::MatrixXi::Constant(V.rows(), k, -1);
  out.weights = Eigen::MatrixXd::Zero(V.rows(), k);
  out.penalty = Eigen::VectorXd::Constant(V.rows(), inf);
  std::vector<Eigen::Vector3d> centres;
  for (const Camera& c : cameras) centres.push_back(c.centre());

#pragma omp parallel for schedule(dynamic, 1024)
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Eigen::Vector3d p = V.row(v), n = N.row(v);
    double nearest = inf;
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (visibility.sees(c, v)) nearest = std::min(nearest, (centres[c] - p).norm());
    }
    if (!std::isfinite(nearest)) continue;
    std::vector<std::pair<double, int>> ranked;
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (visibility.sees(c, v)) ranked.emplace_back(viewPenalty(cameras[c], p, n, nearest, options), int(c));
    }
    std::sort(ranked.begin(), ranked.end());
    // Unstructured Lumigraph (Buehler et al. 2001): the (k+1)-th penalty is the threshold, so
    // weights fall to zero smoothly as a camera leaves the k best.
    const std::size_t used = std::min<std::size_t>(std::size_t(k), ranked.size());
    const double threshold = ranked.size() > used ? ranked[used].first : ranked[used - 1].first * 1.0001 + 1e-12;
    double sum = 0;
    for (std::size_t i = 0; i < used; ++i) {
      const double w = (1.0 - ranked[i].first / threshold) / std::max(ranked[i].first, 1e-12);
      out.cameras(v, Eigen::Index(i)) = ranked[i].second;
      out.weights(v, Eigen::Index(i)) = std::max(w, 0.0);
      sum += std::max(w, 0.0);
    }
    if (sum > 0) out.weights.row(v) /= sum;
    else out.weights(v, 0) = 1.0;  // all tied at the threshold: the best alone
    out.penalty(v) = ranked.front().first;
  }
  return out;
}

}  // namespace recto::reconstruct
