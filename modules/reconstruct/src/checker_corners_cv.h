#pragma once
// Private: refineCheckerCorners on an image already in memory (detectColourChecker has it).
#include <opencv2/core.hpp>

#include "recto/reconstruct/checker_corners.h"

namespace recto::reconstruct::detail {

// `grey`: the full-resolution photograph, one channel, 8-bit or float.
Result<CheckerCornerRefinement> refineCheckerCorners(const cv::Mat& grey, const std::array<Eigen::Vector2d, 4>& start,
                                                     const CheckerGrid& grid, const Intrinsics* camera);

}  // namespace recto::reconstruct::detail
