#pragma once
/// Which cameras see which vertices of a mesh: ray casts with Embree against the mesh itself,
/// eroded so a vertex counts as visible only if all its incident triangles are (DESIGN.md,
/// Texturing: E_vis), which keeps texture from bleeding across occluding edges.
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/reconstruct/camera.h"

namespace recto::reconstruct {

/// Options of computeVisibility.
struct VisibilityOptions {
  /// Ray start offset along the normal and end offset before the camera, as a fraction of the
  /// mesh's bounding-box diagonal (default 1e-5), so a surface does not occlude itself.
  double rayOffset = 1e-5;
  /// Pixels kept clear of the image border (default 2).
  double borderPixels = 2.0;
  /// Apply the erosion (default true).
  bool erode = true;
  [[nodiscard]] Status Check() const;
};

/// visible[c] is a #V boolean mask for camera c.
struct Visibility {
  std::vector<std::vector<bool>> visible;
  [[nodiscard]] bool sees(std::size_t camera, Eigen::Index vertex) const { return visible[camera][std::size_t(vertex)]; }
};

/// Vertex normals turned, all together, to face the cameras: a mesh's winding may point
/// either way, and a sheet is photographed from its front. Returns N or −N, whichever has
/// more vertices facing at least one camera centre.
Eigen::MatrixX3d normalsFacingCameras(const Eigen::MatrixX3d& V, const Eigen::MatrixX3d& N,
                                      const std::vector<Camera>& cameras);

/// For every camera and vertex: in front of the camera, inside the image, facing it (by the
/// vertex normal N) and not occluded by the mesh. V #V×3, F #F×3, N #V×3 unit normals, all in
/// the cameras' frame. Progress per camera.
Result<Visibility> computeVisibility(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& N,
                                     const std::vector<Camera>& cameras, const VisibilityOptions& options,
                                     const JobContext& context);

}  // namespace recto::reconstruct
