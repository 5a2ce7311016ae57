#pragma once
/// Intact page edges (issue 7, the unwritten margins): a book's leaves were trimmed straight,
/// and where the fire did not reach, the sheet's outline is still that cut. So a long straight
/// stretch of the outline was a straight line on the page, along the text (top and bottom
/// edges) or along the margins (left and right). Burnt edges are ragged at every scale and
/// never pass. These constraints reach into the margins, where no writing says how the
/// parchment shrank, and hold the page's shape there.
///
/// Straightness is judged in a first restoration (lines, letters, margins), where an intact
/// edge is nearly straight and nearly along u or v; its remaining bend is what the constraint
/// then removes.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/restore/constraints.h"

namespace recto::restore {

/// Options of findIntactEdges; lengths in restored page mm.
struct PageEdgeOptions {
  double windowMm = 40.0;       ///< straightness is judged on outline stretches this long
  double toleranceMm = 0.35;    ///< RMS distance of a stretch from its fitted line (burnt edges: mm)
  double maxAngleDeg = 12.0;    ///< an edge runs within this angle of u (top, bottom) or v (sides)
  double minLengthMm = 60.0;    ///< shortest straight run kept as a constraint
  double pointSpacingMm = 10.0; ///< spacing of the constraint's points along a run
  [[nodiscard]] Status Check() const;
};

/// The intact edges found: top and bottom edges as TextLines (their points share v), left and
/// right edges as Verticals (they share u), ids `idPrefix`-top-1, -left-1, … ordered along
/// the outline, points in the order of the page (left to right, top to bottom).
struct PageEdges {
  std::vector<TextLine> horizontals;
  std::vector<Vertical> verticals;
};

/// Finds the straight runs of the outer boundary loop of (F, uv), uv #V×2 a restored page in
/// mm (u right, v up): vertices whose outline stretch of options.windowMm fits a line within
/// options.toleranceMm at an angle within options.maxAngleDeg of u or v, in runs of at least
/// options.minLengthMm. Each point is a boundary vertex (a corner of one of its faces).
/// BadInput for bad options or a uv of the wrong size; none found is not an error.
Result<PageEdges> findIntactEdges(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv, const std::string& idPrefix,
                                  const PageEdgeOptions& options = {});

}  // namespace recto::restore
