#pragma once
// Geometric-consistency filtering of depth maps and their fusion into one point cloud. Private
// to the dense-stereo sources.
#include <vector>

#include "dense_image.h"
#include "dense_patchmatch.h"
#include "recto/reconstruct/dense_stereo.h"
#include "recto/reconstruct/dense_views.h"

namespace recto::reconstruct::dense {

/// Keeps the pixels of each depth map that at least options.minConsistentViews of its source
/// views' maps agree with — the source pixel it projects to has a depth within
/// options.maxDepthRelError of the projected depth, reprojects back within options.maxReprojPx
/// and has a normal within options.maxNormalAngleDeg — or options.minConsistentViewsWhereHidden
/// where some source's depth there is nearer (the point is hidden from it) and none is farther
/// (a source that sees through the point), back-projects each as the mean of its own
/// and the agreeing source points (normal and colour alike), and merges all of them on a voxel
/// grid of options.voxelFootprints median pixel footprints. images, maps and plans are indexed
/// alike (a map of width 0 is skipped). Fills cloud.stats.consistentPixels and voxelSize.
DenseCloud fuseDepthMaps(const std::vector<StereoImage>& images, const std::vector<DepthMap>& maps,
                         const std::vector<DenseViewPlan>& plans, const DenseOptions& options, int threads);

}  // namespace recto::reconstruct::dense
