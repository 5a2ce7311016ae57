#pragma once
/// Distortion of a flat map (u, v) of a surface mesh: per-triangle singular values of the
/// Jacobian surface → plane, area ratio, conformal distortion, and the L2 / L∞ stretch of
/// Sander, Snyder, Gortler, Hoppe 2001 ("Texture mapping progressive meshes").
#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::param {

/// Per-triangle and whole-map distortion.
struct Distortion {
  Eigen::VectorXd sigmaMax;     ///< #F larger singular value of J_t (flat length per surface length)
  Eigen::VectorXd sigmaMin;     ///< #F smaller singular value, negative when the triangle is flipped
  Eigen::VectorXd areaRatio;    ///< #F det J_t = flat area / surface area (negative when flipped)
  Eigen::VectorXd conformal;    ///< #F σmax/|σmin| ≥ 1 (1 = angle preserving; +∞ when degenerate)
  int flipped = 0;              ///< triangles with det J_t ≤ 0
  /// Sander's L2 stretch of the inverse map (plane → surface), area-weighted by the surface and
  /// normalised by sqrt(flat area / surface area), so 1 means isometric up to scale.
  double l2Stretch = 0;
  /// Sander's L∞ stretch: max over triangles of 1/σmin, with the same normalisation.
  double lInfStretch = 0;
  double flatArea = 0;          ///< Σ signed flat areas
  double surfaceArea = 0;       ///< Σ surface areas
};

/// Distortion of uv (#V×2) over V (#V×3), F (#F×3). BadInput for size mismatches,
/// non-finite values or zero-area surface triangles.
Result<Distortion> distortion(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv);

}  // namespace recto::param
