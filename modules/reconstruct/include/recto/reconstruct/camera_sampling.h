#pragma once
/// How finely a camera samples a surface point: the Jacobian J of the camera's projection
/// (distortion included) along the surface's tangent plane, in pixels per inch; its singular
/// values give the densities along the best- and worst-sampled directions. Texturing sizes its
/// atlas from this, and the quality maps (modules/quality) report it as effective DPI.
#include <Eigen/Core>

#include "recto/reconstruct/camera.h"

namespace recto::reconstruct {

/// How one camera samples one surface point.
struct Sampling {
  double dpi = 0.0;         ///< sqrt(det J), pixels per inch
  double anisotropy = 0.0;  ///< κ(J) = σ_max/σ_min ≥ 1
  double dpiMajor = 0.0;    ///< σ_max, pixels per inch along the best-sampled direction
  double dpiMinor = 0.0;    ///< σ_min, across it
};

/// Sampling of point p (unit normal n) by `camera`, for a model in `mmPerUnit` millimetres per
/// unit. J is taken along an orthonormal tangent basis by central differences of 1e-4 of the
/// camera distance.
Sampling samplingAt(const Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double mmPerUnit);

}  // namespace recto::reconstruct
