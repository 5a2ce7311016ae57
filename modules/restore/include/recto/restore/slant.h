#pragma once
/// The slant of the writing (issue 7, shear): a scribe's stems keep one lean to their
/// baseline across the page, so where the stems of a stretch of line lean more or less than
/// the book's hand does, the parchment sheared there. The detector measures the lean of the
/// stems in the text image (nearly isometric, so angles there are the surface's) window by
/// window along each traced baseline: it leans the band above the baseline by a trial amount
/// and keeps the lean at which the column profile of its ink is sharpest (stems line up).
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/restore/baseline_tracer.h"
#include "recto/restore/text_image.h"

namespace recto::restore {

/// Options of the slant detector; lengths in x-heights of the writing.
struct SlantOptions {
  double window = 10.0;     ///< length of one measurement along the line
  double step = 5.0;        ///< windows start this far apart
  double bandLow = 0.15;    ///< the band searched: from this far above the baseline…
  double bandHigh = 1.4;    ///< …to this far (stems of the x-band and ascenders, not the line above)
  double maxLean = 0.6;     ///< leans searched, as tan of the angle from the baseline's normal
  double minInk = 0.06;     ///< a window needs this fraction of ink in its band
  double minSharpness = 0.15;  ///< and its best lean's profile this much sharper than the median lean's
  [[nodiscard]] Status Check() const;
};

/// One window's lean, in the text image.
struct SlantDetection {
  Eigen::Vector2d centrePx;  ///< on the baseline, the middle of the window
  Eigen::Vector2d alongPx;   ///< unit direction of the baseline there (image x right, y down)
  /// tan of the stems' lean: they run along up + lean · along, up = along turned to −y.
  double lean = 0;
  double sharpness = 0;  ///< best profile energy / median lean's − 1 (confidence)
};

/// The leans along every traced line of a text-aligned image (`scale` its writing scale).
/// Windows with too little ink, a blunt optimum or their best lean at the search's end are
/// left out.
std::vector<SlantDetection> detectSlants(const GreyImage& image, const std::vector<TracedBaseline>& lines,
                                         const WritingScale& scale, const SlantOptions& options = {});

/// The lean of the stems on the surface: with d the unit text direction there and d⊥ the
/// page's up, the stems run along d⊥ + lean · d. `toSurface` maps image vectors into the
/// face's tangent plane (2×2, any orientation; only angles matter). What of it is shear
/// depends on the hand's own lean (jacobian_field.h).
double surfaceLean(const SlantDetection& slant, const Eigen::Matrix2d& toSurface);

}  // namespace recto::restore
