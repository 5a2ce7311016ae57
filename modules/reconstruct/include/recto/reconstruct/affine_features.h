#pragma once
/// Affine-simulated SIFT (ASIFT, Morel & Yu 2009) for photographs that plain SIFT cannot tie
/// to the others: a steep close-up of a fold's underside sees the parchment foreshortened by
/// 3–5×, beyond what SIFT's similarity-invariant descriptors survive. The image is warped by
/// a set of tilts and rotations, SIFT runs on each warp, and the keypoints are mapped back.
#include <filesystem>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/reconstruct/colmap_database.h"

namespace recto::reconstruct {

struct AffineFeatureOptions {
  /// SIFT keypoints kept per simulated view (default 500; a full set has about 40 views).
  int featuresPerView = 500;
  /// Largest simulated tilt, 1/cos of the view angle (default 5, as in OpenCV and the paper).
  int maxTilt = 5;
  /// Images whose longer side exceeds this are downscaled first, as COLMAP's extractor does
  /// (default 3200); keypoints are returned in full-resolution pixels.
  int maxImageSize = 3200;
  [[nodiscard]] Status Check() const;
};

/// ASIFT keypoints and descriptors of one photograph in COLMAP's layout, so they can stand in
/// for COLMAP's own features of it. Io for an unreadable image.
Result<ColmapFeatures> detectAffineFeatures(const std::filesystem::path& image, const AffineFeatureOptions& options,
                                            const JobContext& context);

}  // namespace recto::reconstruct
