#pragma once
/// Per-triangle orthonormal frames and gradient operators: the "local frame" in which
/// Jacobians and Poisson targets are expressed throughout recto_param.
#include <vector>

#include <Eigen/Core>

namespace recto::param {

/// Triangle t's frame: origin at corner 0, axis e1 along the edge corner 0 → corner 1, axis
/// e2 = normal × e1 (so (e1, e2, normal) is right-handed and the corners run counter-clockwise
/// in (x, y)). Shapes: #F×3 unit vectors in V's frame; areas in V's unit squared.
struct TriangleFrames {
  Eigen::MatrixX3d e1;      ///< #F×3
  Eigen::MatrixX3d e2;      ///< #F×3
  Eigen::MatrixX3d normal;  ///< #F×3
  Eigen::VectorXd area;     ///< #F
  /// #F×6 gradient operator: for a linear function with corner values (f0, f1, f2),
  /// ∂f/∂x = Σ_k gradient(t, k)·f_k and ∂f/∂y = Σ_k gradient(t, 3 + k)·f_k (1/V's unit).
  Eigen::Matrix<double, Eigen::Dynamic, 6> gradient;
  /// #F×6 corner coordinates in the frame: (x0, y0, x1, y1, x2, y2), x0 = y0 = y1 = 0.
  Eigen::Matrix<double, Eigen::Dynamic, 6> corners;
};

/// Builds the frames of every face. Degenerate faces get zero area and a zero gradient;
/// callers reject them first (see validateForParam).
TriangleFrames triangleFrames(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

/// Jacobian J_t (2×2) of the piecewise-linear map frame(t) → (u, v) given by `UV` (#V×2):
/// J = [∂u/∂x ∂u/∂y; ∂v/∂x ∂v/∂y]. det J_t > 0 means triangle t keeps its orientation.
std::vector<Eigen::Matrix2d> mapJacobians(const TriangleFrames& frames, const Eigen::MatrixX3i& F,
                                          const Eigen::MatrixX2d& UV);

}  // namespace recto::param
