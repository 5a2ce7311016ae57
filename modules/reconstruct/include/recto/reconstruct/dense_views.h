#pragma once
/// Which photographs a dense-stereo reference image is matched against, and the depth range it
/// is searched over.
///
/// Scene samples of a reference image are the sparse points it sees (in front, inside the
/// image); a model without points (a synthetic truth, or a very sparse one) uses instead a 16×12
/// grid of its pixels back-projected to its fallback depth (below). A candidate source view's
/// score is the sum, over the samples it also sees, of w(θ), θ the angle between the two
/// viewing rays at the sample: w = 0 below `minTriangulationAngleDeg` (no depth information)
/// and above 60° (the NCC window deforms too much to match), min(1, θ / 10°) between, so wider
/// baselines are preferred up to 10° and equally good beyond; times a resolution weight
/// (Goesele et al. 2007) of the ratio q of the source's pixel footprint at the sample to the
/// reference's: 1/q for a coarser source, 1 up to twice as fine, 2q for a finer one. Without
/// it, a view into a fold lost its partner view into the fold, the one other view that sees
/// under the flap, to the overviews, which see all of its samples at a third of its resolution.
/// The `count` best-scoring views with a positive score are the sources, best first.
///
/// Depth range: the 2nd to 98th percentile of the samples' depths, widened by a factor 1.25 on
/// either side. Without sparse points the fallback depth is the median, over the other cameras,
/// of the distance along this camera's axis to the point where its axis passes closest to the
/// other's (cameras of one scene look at it), and the range is 0.5 to 1.5 times that.
#include <vector>

#include "recto/reconstruct/colmap_model.h"

namespace recto::reconstruct {

/// Sources and depth range of one reference image.
struct DenseViewPlan {
  std::vector<int> sources;  ///< indices into model.cameras, best first
  double minDepth = 0;       ///< along the camera's z axis, model units
  double maxDepth = 0;
};

/// Plans every camera of `model` (see the file comment). `maxImageSize` is the stereo images'
/// longest side (DenseOptions::maxImageSize; 0: the photographs' own size), so that footprints
/// compare as the stereo sees them when photographs differ in size. Precondition: count ≥ 1, at
/// least two cameras.
std::vector<DenseViewPlan> planDenseViews(const SparseModel& model, int count, double minTriangulationAngleDeg,
                                          int maxImageSize = 0);

}  // namespace recto::reconstruct
