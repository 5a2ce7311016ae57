#pragma once
/// Least-squares conformal maps (Lévy, Petitjean, Ray, Maillot 2002) of a disc-shaped mesh or
/// of a patch, with two pinned vertices or a free (natural) boundary.
#include <array>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/param/solve_report.h"

namespace recto::param {

/// How the boundary of an LSCM flattening is treated.
enum class LscmBoundary {
  /// Natural boundary conditions: two boundary vertices far apart are pinned only to remove
  /// the similarity null space, then the map is scaled so its area equals the surface area.
  Free,
  /// The two vertices in LscmOptions::pinnedVertices are held at LscmOptions::pinnedUv.
  Pinned,
};

/// What the mesh given to lscm() must be.
enum class LscmTopology {
  Disc,                  ///< one component, manifold, one boundary loop, genus 0 (whole sheets)
  ConnectedWithBoundary, ///< one manifold component with at least one boundary (patches with holes)
};

/// Options of lscm().
struct LscmOptions {
  LscmBoundary boundary = LscmBoundary::Free;  ///< free boundary (default) or two pins
  std::array<int, 2> pinnedVertices{-1, -1};    ///< with Pinned: two distinct vertex indices
  Eigen::Matrix2d pinnedUv = Eigen::Matrix2d::Zero();  ///< with Pinned: row i = (u, v) of pin i, V's unit
  LscmTopology topology = LscmTopology::Disc;  ///< topology required of the input
  [[nodiscard]] Status Check() const;
};

/// A flat map and how it was computed.
struct LscmResult {
  Eigen::MatrixX2d uv;             ///< #V×2 flat positions in V's unit (millimetres for a sheet)
  std::array<int, 2> pinned{-1, -1};  ///< the two vertices that were pinned
  SolveReport report;
};

/// Flattens (V #V×3, F #F×3 counter-clockwise) conformally in the least-squares sense. With
/// LscmBoundary::Free the result is the conformal map with natural boundary, scaled to the
/// surface's area (so a developable sheet comes out isometric, in V's unit); orientation:
/// front side up (faces counter-clockwise in (u, v)). BadInput for non-finite positions,
/// zero-area faces, non-manifold or non-disc input (as LscmOptions::topology demands).
Result<LscmResult> lscm(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const LscmOptions& options = {},
                        const JobContext& context = JobContext::none());

}  // namespace recto::param
