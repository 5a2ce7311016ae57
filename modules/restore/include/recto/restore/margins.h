#pragma once
/// Margins from the writing (issue 7, "the margins vertical"): a text block is ruled, so the
/// first letters of its lines stand on one vertical and, when justified, so do the last ones.
/// The automatic mode finds where the ink of every traced line begins and ends, places those
/// points in a first restoration, and chains the ends that line up from one line to the next
/// into Vertical constraints. A margin fixes what letters and lines cannot: how much the
/// parchment sheared across the text, which a block's u drifts by from top to bottom.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/restore/baseline_tracer.h"
#include "recto/restore/constraints.h"
#include "recto/restore/text_image.h"

namespace recto::restore {

/// Options of the margin detector; lengths in x-heights of the writing.
struct MarginOptions {
  double inkThreshold = 0.6;   ///< background-flattened brightness below this is ink
  double bandLow = 0.15;       ///< the x-band searched for ink: from this far above the baseline…
  double bandHigh = 0.85;      ///< …to this far, x-heights
  double endReach = 4.0;       ///< ink ends are looked for this far inside the traced line's ends…
  double endLead = 2.0;        ///< …and this far beyond them (the tracer may stop short of the last letter)
  double endGap = 2.0;         ///< an end needs bare parchment this long beyond it (word gaps are ~1.5)
  double tolerance = 0.5;      ///< ends of neighbouring lines this close in u (restored mm / x-height) share a margin
  double maxLineGap = 7.0;     ///< neighbouring lines are at most this far apart in v (bridges one missed line)
  double maxBridge = 16.0;     ///< two chains this far apart in v join when one straight line through both
                               ///< keeps every end within `tolerance` (a few lines without a clean end)
  int minLines = 4;            ///< a margin chains at least this many line ends
  [[nodiscard]] Status Check() const;
};

/// Where a traced line's ink begins and ends, in text-image pixels on its baseline (nullopt
/// where the ink runs on past the search, e.g. a line the tracer split).
struct LineInkEnds {
  std::optional<Eigen::Vector2d> start, end;
};

/// The ends of `line`'s ink in `image` (text-aligned, the tracer's image): the first and last
/// ink in the x-band above the baseline within options.endReach of the traced ends, each
/// with options.endGap of bare parchment beyond it.
LineInkEnds lineInkEnds(const GreyImage& image, const TracedBaseline& line, const WritingScale& scale,
                        const MarginOptions& options = {});

/// The ends of one side of every line (starts or ends) as surface points: `ends[i]` of line i,
/// nullopt where it has none.
using LineEndPoints = std::vector<std::optional<SurfacePoint>>;

/// Chains line ends whose positions in `uv` (#V×2 restored page, mm, u right, v up) agree
/// within options.tolerance × xHeightMm from one line to the next (at most maxLineGap
/// x-heights apart in v), joins chains up to maxBridge apart that one straight line fits
/// within that tolerance, and returns every chain of at least minLines ends as a Vertical
/// (top to bottom), ids `idPrefix`-1, -2, … BadInput for a non-positive x-height.
Result<std::vector<Vertical>> chainAlignedEnds(const LineEndPoints& ends, const Eigen::MatrixX3i& F,
                                               const Eigen::MatrixX2d& uv, double xHeightMm, const std::string& idPrefix,
                                               const MarginOptions& options = {});

}  // namespace recto::restore
