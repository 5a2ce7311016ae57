#pragma once
/// Which photographs a dense-stereo reference image is matched against, and the depth range it
/// is searched over.
///
/// Scene samples of a reference image are the sparse points it observes (their tracks name it,
/// and they are inside its image). A reference that observes fewer than 8 tracked points (a
/// model written without tracks) uses instead the sparse points it sees (in front, inside the
/// image), and one that sees fewer than 8 of those (a synthetic truth, a very sparse model) a
/// 16×12 grid of its pixels back-projected to its fallback depth (below). A candidate source
/// view covers a sample when the sample's track names it (for the other two kinds of sample:
/// when the sample is inside its image) and w(θ) > 0, θ the angle between the two viewing rays
/// at the sample: w = 0 below `minTriangulationAngleDeg` (no depth information) and above 60°
/// (the NCC window deforms too much to match), min(1, θ / 10°) between, so wider baselines are
/// preferred up to 10° and equally good beyond.
///
/// Sources are picked one at a time, up to `count`: each pick is the view with the largest sum
/// of w over the samples, a sample counting in full while fewer than `coverViews` picked views
/// cover it and a tenth after. So the views that see most of the image come first, and a part
/// that few views see, such as the sheet under a fold's flap, still gets the views that see it.
/// Views with no positive score are never picked.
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

/// Plans every camera of `model` (see the file comment). Precondition: count ≥ 1,
/// coverViews ≥ 1, at least two cameras.
std::vector<DenseViewPlan> planDenseViews(const SparseModel& model, int count, double minTriangulationAngleDeg,
                                          int coverViews);

}  // namespace recto::reconstruct
