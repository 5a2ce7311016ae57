#pragma once
/// Sub-pixel corners of the colour checker in one photograph. mcc's "box" comes from its card
/// model fitted to the patches it segmented; those corners scatter by a few pixels, which
/// across a card a few hundred pixels wide is a scale error of up to about 1 %. Here the patch
/// grid itself is aligned to the image: a homography from the card plane to the image,
/// started at mcc's box and refined by ECC (Evangelidis & Psarakis 2008, OpenCV's
/// findTransformECC) against a rendering of the grid (patches light, gaps dark), so every patch
/// edge of the card takes part. The rendering needs no patch colours, so a card that mcc saw
/// turned by 180° aligns the same way.
#include <array>
#include <filesystem>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/reconstruct/camera.h"

namespace recto::reconstruct {

/// Size of mcc's MCC24 "box" in patch pitches: its model puts the box 1.5 units beyond the
/// outer patch centres on a 2.75-unit pitch (box 16.75 × 11.25 units).
inline constexpr double kCheckerBoxWidthPitches = 16.75 / 2.75;
inline constexpr double kCheckerBoxHeightPitches = 11.25 / 2.75;

/// The card's printed grid: 6 × 4 square patches.
struct CheckerGrid {
  double pitchMm = 18.0;  ///< centre-to-centre distance of neighbouring patches, mm
  double patchMm = 16.0;  ///< side of one patch, mm (smaller than the pitch: the dark gaps)
  [[nodiscard]] Status Check() const;
};

/// Refined corners of mcc's box (the corners of a rectangle 16.75 × 11.25 / 2.75 pitches around
/// the patch grid, as CheckerObservation orders them).
struct CheckerCornerRefinement {
  std::array<Eigen::Vector2d, 4> corners;  ///< full-resolution pixels, pixel centres at +0.5
  double correlation = 0.0;                ///< ECC's correlation of the grid with the image, 0..1
  double shiftPx = 0.0;                    ///< largest corner move from the start, pixels
};

/// Aligns `grid` to the photograph `image`, starting from the box corners `start` (pixels,
/// centres at +0.5, order as CheckerObservation). With `camera` (the photograph's intrinsics)
/// the alignment runs in its undistorted pinhole image, where the card is a homography;
/// without, in the photograph as it is (exact only for a distortion-free lens). BadInput when the alignment does not
/// converge, correlates poorly (below 0.5) or moves a corner by more than half a pitch —
/// the start was not this card. Io for an unreadable image.
Result<CheckerCornerRefinement> refineCheckerCorners(const std::filesystem::path& image,
                                                     const std::array<Eigen::Vector2d, 4>& start,
                                                     const CheckerGrid& grid = {}, const Intrinsics* camera = nullptr);

}  // namespace recto::reconstruct
