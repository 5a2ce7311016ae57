#pragma once
/// Hard linear constraints on a flat map (u, v): points that share v (a text line), points
/// that share u (a margin), pinned points. Used by the Poisson and locally injective solvers.
#include <vector>

#include <Eigen/Core>

namespace recto::param {

/// A point on a mesh: a face and barycentric weights (w0, w1, w2) of its corners, summing to 1.
struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Constant(1.0 / 3.0);
};

/// A point held at a flat position (u, v), in the flat map's unit (millimetres).
struct PinnedPoint {
  SurfacePoint point;
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
};

/// The hard constraints of one inversion. Each set in sameV / sameU needs at least two points.
struct FlatConstraints {
  std::vector<std::vector<SurfacePoint>> sameV;  ///< each set: points with one common v (text line)
  std::vector<std::vector<SurfacePoint>> sameU;  ///< each set: points with one common u (margin)
  std::vector<PinnedPoint> pinned;               ///< points with a fixed (u, v)
  [[nodiscard]] bool empty() const { return sameV.empty() && sameU.empty() && pinned.empty(); }
};

}  // namespace recto::param
