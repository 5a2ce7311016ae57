#pragma once
/// Baseline tracing by dynamic programming (issue 7, DESIGN.md "Global restoration"): a
/// baseline is a path along a minimum of the vertical derivative-of-Gaussian response of the
/// text-aligned image (ink above, parchment below), found column by column with a unary cost
/// from the response, a step cost k per row changed and steps above a maximum forbidden.
/// Semi-automatic (traceFrom: from a start point and optional user points, propose the next
/// stretch) and automatic (traceAll: seed from row-profile peaks over the whole sheet, reject
/// lines that jump between rows). Works on any text-aligned GreyImage (an LSCM text image or
/// a plain photograph).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/restore/text_image.h"

namespace recto::restore {

/// Options of the tracer; lengths in x-heights of the writing, so they fit any resolution.
struct BaselineTracerOptions {
  double sigmaAcross = 0.12;    ///< derivative-of-Gaussian σ across the line, x-heights
  double sigmaAlong = 0.8;      ///< Gaussian σ along the line (bridges letter and word gaps), x-heights
  double columnStep = 0.25;     ///< DP column spacing, x-heights
  int maxRowStep = 1;           ///< rows a path may move between two columns (pixels)
  double stepCost = 0.15;       ///< cost per row changed, in units of the response's robust scale
  double stretch = 25.0;        ///< length of one proposal, x-heights
  double maxGap = 3.0;          ///< a line ends after this long without baseline evidence, x-heights
  double evidence = 0.25;       ///< response (robust units) that counts as baseline evidence
  double minLength = 6.0;       ///< shorter automatic lines are dropped, x-heights
  double maxKink = 0.3;         ///< automatic lines are cut where they bend by more than this
                                ///< (x-heights over ±3 x-heights): a jump between rows
  double seedStrip = 20.0;      ///< width of the strips whose row profiles give seeds, x-heights
  [[nodiscard]] Status Check() const;
};

/// A traced baseline in image pixels (left to right, one point per DP column).
struct TracedBaseline {
  std::vector<Eigen::Vector2d> points;
  double meanResponse = 0;  ///< mean evidence along the line (robust units; higher is surer)
};

/// The row of a traced line at column x (linear between its points), NaN outside it.
double baselineRowAt(const TracedBaseline& line, double x);

/// The tracer over one image: the response is computed once and reused for every trace.
class BaselineTracer {
 public:
  /// `image` text-aligned (writing along +x, upright); `scale` its writing scale in pixels.
  BaselineTracer(const GreyImage& image, const WritingScale& scale, const BaselineTracerOptions& options = {});

  /// Semi-automatic: the baseline through `start` (a pixel position near a baseline) and the
  /// given user points (forced, in any order; the path passes through each), traced both
  /// ways; from the last user point on either side the engine proposes one stretch
  /// (options.stretch) or up to the end of the writing, whichever comes first. With
  /// `toEnd` the proposal goes on stretch after stretch to the end of the writing.
  [[nodiscard]] TracedBaseline traceFrom(const Eigen::Vector2d& start, const std::vector<Eigen::Vector2d>& userPoints = {},
                                         bool toEnd = false) const;

  /// Automatic: seeds and traces every line of the image; lines that jump rows are cut at
  /// the jump, lines shorter than options.minLength dropped, pieces of one line across a gap
  /// of up to 12 x-heights joined (joinPiecesOfOneLine), and each line's ends carried on
  /// along its course while it curves gently and has evidence. Top to bottom.
  [[nodiscard]] Result<std::vector<TracedBaseline>> traceAll(const JobContext& context = JobContext::none()) const;

  /// Response (robust units; negative at a baseline) at a pixel.
  [[nodiscard]] double response(int x, int y) const;
  [[nodiscard]] const WritingScale& scale() const { return scale_; }

 private:
  // One direction (+1 right, −1 left) from `from`, through `forced` points (sorted along dir),
  // then proposing until the end (or one stretch). `occupied` rows are forbidden (traceAll).
  std::vector<Eigen::Vector2d> traceDirection(const Eigen::Vector2d& from, std::vector<Eigen::Vector2d> forced, int dir,
                                              bool toEnd, const std::vector<std::vector<int>>* occupied) const;
  // The DP over columns from (x0, y0) in direction dir for `columns` columns; if `target` is
  // set the path ends at it. Returns rows per column.
  std::vector<double> solve(double x0, double y0, int dir, int columns, std::optional<double> targetRow,
                            const std::vector<std::vector<int>>* occupied, double slope = 0.0) const;
  // Carries an automatic line on from its end (dir +1 right, −1 left) along the course of its
  // last x-heights, for lines that curve more steeply than the row steps allow.
  void extendAlongCourse(TracedBaseline& line, int dir, std::vector<std::vector<int>>& occupied) const;
  // Whether (x, y) lies within half a line pitch of a row a traced line holds (traceAll).
  [[nodiscard]] bool rowHeld(const std::vector<std::vector<int>>& occupied, double x, double y) const;
  // Marks the rows a polyline holds, per pixel column between its points.
  void holdRows(std::vector<std::vector<int>>& occupied, const std::vector<Eigen::Vector2d>& points) const;
  // Drops the free end of `points` (after `committed`) while it leaves the straight course of
  // the points one to two windows before it by more than maxKink.
  void trimEndHook(std::vector<Eigen::Vector2d>& points, std::size_t committed) const;
  [[nodiscard]] bool evidenceAt(double x, double y) const;
  [[nodiscard]] bool onSheet(double x, double y) const;

  const GreyImage& image_;
  WritingScale scale_;
  BaselineTracerOptions options_;
  double step_ = 1;  // column step, pixels
  std::vector<float> response_;
};

/// Splits `line` where it bends by more than maxKinkPx measured over ±windowPx (a jump
/// between rows), keeping the pieces of at least minLengthPx.
std::vector<TracedBaseline> splitAtKinks(const TracedBaseline& line, double windowPx, double maxKinkPx, double minLengthPx);

/// Joins the pieces of one line that a hole, a stain or a gap in the writing cut: a piece that
/// starts at most maxGapPx right of another's end, where each one's straight course over its
/// last (first) fitPx, carried over the gap, meets the other within tolerancePx. The joined
/// line has no points in the gap (baselineRowAt interpolates across it).
std::vector<TracedBaseline> joinPiecesOfOneLine(std::vector<TracedBaseline> lines, double maxGapPx, double tolerancePx,
                                                double fitPx);

}  // namespace recto::restore
