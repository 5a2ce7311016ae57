#pragma once
// PatchMatch stereo of one reference image against its source views: the per-pixel plane
// search behind denseStereo. Private to the dense-stereo sources.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "dense_image.h"
#include "recto/core/job_context.h"
#include "recto/reconstruct/dense_stereo.h"

namespace recto::reconstruct::dense {

/// Depth and normal per pixel of a reference image; depth 0 where there is none.
struct DepthMap {
  int width = 0, height = 0;
  std::vector<float> depth;            ///< along the camera's z axis, model units
  std::vector<Eigen::Vector3f> normal; ///< unit, camera coordinates, facing the camera
  std::vector<float> cost;             ///< 1 − NCC over the best source views, 0…2
};

/// Runs PatchMatch on `ref` against `sources` within [minDepth, maxDepth]: random planes
/// (options.viewFacingSeedShare of them near `facing`, a unit normal in ref's camera
/// coordinates; zero: all random),
/// `options.iterations` red-black sweeps of propagation (the lowest-cost of the opposite-colour
/// pixels at distance 1, 3 and 5 in each of the four directions, its plane carried over) and
/// random refinement at shrinking scales. Pixels within the window radius of the border, in
/// untextured windows, or whose final cost exceeds options.maxMatchingCost get depth 0.
/// Returns false, leaving `map` unfinished, when `context` asks to stop between half-sweeps.
bool patchMatch(const StereoImage& ref, const std::vector<const StereoImage*>& sources, double minDepth,
                double maxDepth, const Eigen::Vector3f& facing, const DenseOptions& options, std::uint64_t seed,
                int threads, const JobContext& context, DepthMap& map);

}  // namespace recto::reconstruct::dense
