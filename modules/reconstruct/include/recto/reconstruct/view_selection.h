#pragma once
/// Choosing and blending cameras per vertex as DESIGN.md's texturing method says: penalties
/// E_ang = acos(n·v) (v towards the camera), E_res = |p − O_C|, E_vis = ∞ when not visible,
/// E = w_ang·E_ang + w_res·E_res, and Unstructured-Lumigraph weights over the k best cameras.
/// The best camera per vertex is also what provenance and the DPI quality maps use.
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/reconstruct/camera.h"
#include "recto/reconstruct/visibility.h"

namespace recto::reconstruct {

/// Options of selectViews.
struct ViewSelectionOptions {
  /// Weight of the viewing-angle penalty, per radian (default 5).
  double angleWeight = 5.0;
  /// Weight of the distance penalty (default 1). Distances are divided by the vertex's
  /// nearest seeing camera's distance, so E_res = 1 for that camera and the two penalties
  /// are comparable in any unit of length.
  double distanceWeight = 1.0;
  /// Cameras blended per vertex (default 3, as in the thesis).
  int blendCount = 3;
  [[nodiscard]] Status Check() const;
};

/// Per vertex: the k best cameras (−1 when fewer see it) and their blending weights (sum 1).
struct ViewSelection {
  Eigen::MatrixXi cameras;  ///< #V×k camera indices, best first
  Eigen::MatrixXd weights;  ///< #V×k Unstructured-Lumigraph weights
  Eigen::VectorXd penalty;  ///< #V penalty of the best camera (∞ when none sees the vertex)
  /// The best camera of vertex v, or −1.
  [[nodiscard]] int best(Eigen::Index v) const { return cameras(v, 0); }
};

/// Penalty of camera `camera` for a point p with unit normal n, given the nearest seeing
/// camera's distance (see ViewSelectionOptions).
double viewPenalty(const Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double nearestDistance,
                   const ViewSelectionOptions& options);

/// Selects and weights cameras for every vertex (V, N as in computeVisibility).
Result<ViewSelection> selectViews(const Eigen::MatrixX3d& V, const Eigen::MatrixX3d& N,
                                  const std::vector<Camera>& cameras, const Visibility& visibility,
                                  const ViewSelectionOptions& options);

}  // namespace recto::reconstruct
