#pragma once
/// The effective resolution at which a photograph samples the sheet — DESIGN.md's quality
/// definition, written once here so that the synthetic truth (dpi.ply) and the quality stage
/// measure the same thing.
///
/// Best camera of a vertex p with unit normal n (texturing weights of DESIGN.md):
///   cost(C) = w_ang · acos(n · v) + w_res · |p − O_C| / d_min,   v = (O_C − p) / |O_C − p|,
/// with w_ang = 5 (per radian) and w_res = 1, where d_min is the distance of the nearest camera
/// that sees p (so the distance term is 1 for that camera and the two terms are comparable in
/// any unit), over the cameras that see p — the same rule as recto::reconstruct::viewPenalty; p is seen when it projects inside the image, faces the camera and is not
/// occluded, eroded so that it counts only if every incident triangle is seen (all three of its
/// corners seen).
///
/// Sampling Jacobian: with an orthonormal tangent frame (t1, t2) of the surface at p (mm),
///   J = 25.4 · ∂pixel / ∂(s1, s2)   (2×2, pixels per inch of surface),
/// the inverse of the differential of the image → surface mapping, including lens distortion.
/// Effective DPI d = sqrt(|det J|); anisotropy a = σ_max(J) / σ_min(J) ≥ 1 (its condition
/// number). A vertex no camera sees gets d = 0, a = 0 and best camera −1.
#include <vector>

#include <Eigen/Core>

#include "recto/mesh/triangle_mesh.h"
#include "recto/synth/camera.h"

namespace recto::synth {

/// Weights of the best-camera cost.
struct BestViewWeights {
  double angle = 5.0;     ///< per radian between normal and viewing direction
  double distance = 1.0;  ///< per multiple of the nearest seeing camera's distance
};

/// cost(C) above, for a point `p` (mm) with unit normal `n`, given d_min.
double viewCost(const Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double nearestDistance,
                const BestViewWeights& weights = {});

/// J above (pixels per inch), in the tangent frame t1 = normalised projection of the world x axis
/// (or y when x is nearly normal), t2 = n × t1.
Eigen::Matrix2d samplingJacobian(const Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n);

/// sqrt(|det J|), DPI.
double effectiveDpi(const Eigen::Matrix2d& J);
/// σ_max / σ_min of J (∞ when singular).
double anisotropy(const Eigen::Matrix2d& J);

/// Erodes raw per-vertex visibility: a vertex stays visible only if every incident face has
/// all three corners visible.
std::vector<char> erodeVisibility(const Eigen::MatrixX3i& F, const std::vector<char>& rawVisible);

/// Per-vertex truth of the sampling: best camera index (into `cameras`, −1 if unseen), its DPI
/// and anisotropy. `visible[c][v]` is the eroded visibility of vertex v in camera c.
struct VertexSampling {
  Eigen::VectorXi bestCamera;
  Eigen::VectorXd dpi;
  Eigen::VectorXd anisotropy;
};
VertexSampling vertexSampling(const mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras,
                              const std::vector<std::vector<char>>& visible, const BestViewWeights& weights = {});

}  // namespace recto::synth
