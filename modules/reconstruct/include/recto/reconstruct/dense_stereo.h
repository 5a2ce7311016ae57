#pragma once
/// Recto's CPU multi-view stereo (issue 5, step 2): for each registered photograph a depth and
/// normal map by PatchMatch stereo (Bleyer et al. 2011, "PatchMatch Stereo"; multi-view with
/// red-black propagation after Galliani et al. 2015, "Gipuma", and Xu & Tao 2019, "ACMH"),
/// filtered by geometric consistency across views and fused into an oriented, coloured point
/// cloud. Debian's COLMAP has no CUDA and so no patch_match_stereo; this replaces it.
///
/// Pipeline: the photographs are downscaled to `maxImageSize` and undistorted to pinhole images
/// through the camera model (camera.h); each reference image gets `neighbourViews` source views
/// (dense_views.h); PatchMatch finds per pixel the plane (depth, normal) that maximises the
/// photometric NCC (each window sample weighted by its grey level and distance from the centre),
/// warped by the plane's homography, over the best two source views; a pixel
/// survives when enough source depth maps agree with it; survivors are back-projected, averaged
/// with the source points that agree, and merged on a voxel grid of one pixel footprint.
#include <cstdint>
#include <filesystem>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/reconstruct/colmap_model.h"

namespace recto::reconstruct {

/// Options of denseStereo. Pixels and angles refer to the downscaled stereo images.
struct DenseOptions {
  /// Longest image side used for stereo, pixels (default 800, COLMAP's "max_image_size"):
  /// photographs are downscaled to it, never enlarged. Sets the point spacing (one per pixel
  /// footprint) and, roughly quadratically, the time.
  int maxImageSize = 800;
  /// Half size of the NCC window, pixels (default 4: a 9×9 window).
  int windowRadius = 4;
  /// Window sampled every `windowStep` pixels (default 2: 5×5 samples of the 9×9 window), which
  /// keeps the window's support at a quarter of the cost, as Gipuma does.
  int windowStep = 2;
  /// Bilateral weights of the window's samples (Yoon and Kweon; COLMAP's PatchMatch): a sample
  /// counts by exp(−Δ²/2σ²) for its grey-level difference Δ from the centre pixel, and by a
  /// Gaussian of its distance with σ = windowRadius; 0: every sample counts fully. The texture
  /// test then sees mostly the samples like the centre, so inside a uniform ink stroke a pixel
  /// may get no depth (the fused cloud had 428k points against 450k). Default 20
  /// grey levels: velvet beside a sheet's edge hardly counts for the sheet's pixels, nor the
  /// sheet for the velvet's. On the crumpled folio with the true cameras (bench_dense, then
  /// bench_remesh and bench_reconstruct_eval) the sheet's RMS went from 0.41 mm (off) to 0.25 mm
  /// (20); 10 gave 0.19 mm but fewer points and 1 % less of the sheet within 1 mm. 0 or ≥ 1.
  double bilateralSigmaGrey = 20;
  /// PatchMatch iterations, each a red and a black half-sweep (default 4).
  int iterations = 4;
  /// Share of pixels whose first plane faces the cameras as a whole (its normal within about
  /// 10° of the mean of the directions from the scene toward the cameras) instead of a
  /// uniformly random direction (default 0: all random; 0 to 1). A side is photographed
  /// from its front, so on the whole the sheet faces that way. In the grazing views into a fold
  /// a random normal is rarely near the sheet's, and propagation has few good planes to spread:
  /// with the true cameras of the crumpled folio, these seeds alone gave 8 % more consistent
  /// pixels, and 22 % of the sheet under the flap had a point within 1 mm, against 19 %. Where
  /// the cameras surround the scene, so that no direction is common to them, all seeds are random.
  /// Off by default: in full chains with 0.5 (and capSourcesThatCannotJudge), the restoration
  /// of 2 of 4 sheets failed on a degenerate triangle, against none of 10 sheets without.
  double viewFacingSeedShare = 0;
  /// Source views per reference image (default 4).
  int neighbourViews = 4;
  /// Views whose rays meet the reference's at less than this angle, degrees, add no depth
  /// information and are not chosen as sources (default 3).
  double minTriangulationAngleDeg = 3;
  /// Source costs averaged per hypothesis: the best `bestViews` of the source views (default 2),
  /// so a view that is occluded or sees a highlight does not spoil a good match.
  int bestViews = 2;
  /// A source's cost counts at most this much (default 0.6, an NCC of 0.4; 2: no cap), so that
  /// a source that sees another surface there, as the views from above see the flap over the
  /// sheet under a fold, costs a pixel that the other best source matches well no more than a
  /// poor match: with the defaults (two best views, maxMatchingCost 0.5) the mean stays under
  /// maxMatchingCost when that source's cost is under 0.4. Must exceed maxMatchingCost.
  double sourceCostCap = 0.6;
  /// A source that cannot judge a pixel (outside its photograph, or a flat patch there) counts
  /// as sourceCostCap, as long as one source can, instead of as no match (default false). In the
  /// grazing views into a fold the other sources often do not see the spot, and one good match
  /// then keeps it. Off by default for the reason given at viewFacingSeedShare.
  bool capSourcesThatCannotJudge = false;
  /// Pixels whose final matching cost (the mean over the best views of 1 − NCC, each capped at
  /// sourceCostCap) is above this are dropped (default 0.5).
  double maxMatchingCost = 0.5;
  /// Geometric consistency: source depth maps that must agree with a pixel (default 2).
  int minConsistentViews = 2;
  /// Fewer agreeing maps suffice (default 1) where some source sees a nearer surface there and
  /// none sees through the point: the point is hidden from the others, e.g. the sheet under a
  /// fold's flap, which only the views into the fold see. minConsistentViews or more: no exception.
  int minConsistentViewsWhereHidden = 1;
  /// Agreement: relative depth difference (default 0.01), normal angle in degrees (default 10),
  /// forward-backward reprojection error in stereo pixels (default 1).
  double maxDepthRelError = 0.01, maxNormalAngleDeg = 10, maxReprojPx = 1.0;
  /// Fusion voxel edge as a multiple of the median pixel footprint (default 1): one fused point
  /// per footprint of surface.
  double voxelFootprints = 1.0;
  /// Worker threads (default 0: all cores).
  int threads = 0;
  /// Seed of the random initialisation and refinement; the result does not depend on `threads`.
  std::uint64_t seed = 1;
  [[nodiscard]] Status Check() const;
};

/// Times and counts of one denseStereo run, for benchmarks and logs.
struct DenseStats {
  double loadSeconds = 0;     ///< reading, downscaling and undistorting the images
  double stereoSeconds = 0;   ///< PatchMatch over all reference images
  double fusionSeconds = 0;   ///< consistency filtering and fusion
  int stereoWidth = 0, stereoHeight = 0;  ///< size of the first stereo image, pixels
  std::int64_t depthPixels = 0;       ///< pixels with a depth after the photometric test
  std::int64_t consistentPixels = 0;  ///< pixels that passed geometric consistency
  double voxelSize = 0;               ///< fusion voxel edge, model units
};

/// An oriented, coloured point cloud, in the model's units and frame.
struct DenseCloud {
  Eigen::MatrixX3d points;   ///< #P×3 positions
  Eigen::MatrixX3d normals;  ///< #P×3 unit normals, facing the cameras that saw the point
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 3> colours;  ///< #P×3 RGB
  Eigen::VectorXi views;     ///< #P number of views that agreed on the point (reference included)
  DenseStats stats;
};

/// Dense reconstruction of `model` (cameras with their images in `imageFolder`, named by
/// Camera::imageName; the model's sparse points, when there are any, set each image's depth
/// range and neighbours). BadInput with the reason for a model with fewer than two cameras, an
/// image that cannot be read or whose aspect ratio does not match its camera, or no view pairs
/// with enough baseline; Cancelled on a stop request (checked per image and iteration).
/// Progress per reference image ("dense stereo"), then "dense fusion".
Result<DenseCloud> denseStereo(const SparseModel& model, const std::filesystem::path& imageFolder,
                               const DenseOptions& options, const JobContext& context = JobContext::none());

/// Writes the cloud as a binary PLY with x y z nx ny nz red green blue views (what COLMAP's
/// poisson_mesher reads), through a temporary file and a rename.
Status writeDenseCloudPly(const std::filesystem::path& path, const DenseCloud& cloud);

}  // namespace recto::reconstruct
