#pragma once
/// Effective sampling resolution of a reconstructed surface, as archives judge digitisation
/// (DESIGN.md, Quality). At a surface point p with unit normal n seen by a camera, the
/// camera's perspective mapping between image and surface is modelled as locally affine;
/// its Jacobian J (pixels per inch on the tangent plane at p) gives the mean density
/// d = sqrt(det J) in DPI and the anisotropy a = κ(J) = σ_max/σ_min, so the sampling is
/// d·√a DPI along the best-sampled direction and d/√a across it.
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/reconstruct/camera.h"
#include "recto/reconstruct/camera_sampling.h"
#include "recto/reconstruct/view_selection.h"

namespace recto::quality {

using reconstruct::Sampling;
using reconstruct::samplingAt;

/// Per-vertex maps: DPI and anisotropy in the most-weighted camera (the view selection's
/// best), and DPI in the best-resolution camera among those that see the vertex. NaN where no
/// camera sees a vertex.
struct DpiMaps {
  Eigen::VectorXd dpi;             ///< #V, most-weighted camera
  Eigen::VectorXd anisotropy;      ///< #V, most-weighted camera
  Eigen::VectorXi camera;          ///< #V index of the most-weighted camera, −1 if none
  Eigen::VectorXd bestDpi;         ///< #V, best-resolution camera
  Eigen::VectorXd bestAnisotropy;  ///< #V, best-resolution camera
  Eigen::VectorXi bestCamera;      ///< #V index of the best-resolution camera, −1 if none
};

/// Computes DpiMaps for vertices V (#V×3) with normals N, given the cameras, their visibility
/// and the view selection (see recto/reconstruct/view_selection.h).
DpiMaps computeDpiMaps(const Eigen::MatrixX3d& V, const Eigen::MatrixX3d& N,
                       const std::vector<reconstruct::Camera>& cameras, const reconstruct::Visibility& visibility,
                       const reconstruct::ViewSelection& views, double mmPerUnit);

}  // namespace recto::quality
