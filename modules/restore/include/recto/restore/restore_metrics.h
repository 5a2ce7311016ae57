#pragma once
/// How good a restored flat map is against a synthetic folio's truth (issue 7's metrics):
/// after the best similarity alignment (Umeyama 1991, with scale, no reflection) of the flat
/// vertices onto the true page positions, the RMS vertex error; the straightness of the
/// restored true baselines (RMS distance from each one's fitted line, in x-heights) and their
/// parallelism; the coefficient of variation of the restored heights of x-height letters;
/// folded triangles. The same metrics for a global LSCM of the mesh (the earlier
/// document-flattening approach) give the comparison the issue asks for.
///
/// Frames: the truth is in page mm (x right, y DOWN, origin top-left, as page.json); restored
/// maps are given as Restorer returns them (u right, v UP) and compared as (u, −v).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/restore/constraints.h"

namespace recto::restore {

/// One glyph of the truth page (page mm).
struct TruthGlyph {
  char32_t character = 0;
  int line = -1;
  Eigen::Vector2d minMm = Eigen::Vector2d::Zero(), maxMm = Eigen::Vector2d::Zero();
};

/// The truth a synthetic folio carries (truth/mesh.ply + truth/page.json).
struct SyntheticTruth {
  Eigen::MatrixX2d flat;  ///< #V×2 true page position (flat_x, flat_y) per vertex, mm, y down
  std::vector<std::vector<Eigen::Vector2d>> baselines;  ///< text lines' baselines (page mm, left → right)
  std::vector<TruthGlyph> glyphs;
  double xHeightMm = 0;
  double lineSpacingMm = 0;
  double pageWidthMm = 0, pageHeightMm = 0;
  Eigen::Vector4d textBlockMm = Eigen::Vector4d::Zero();  ///< x0, y0, x1, y1 of the text block (zero: unknown)
};

/// Reads truth/mesh.ply's flat_x / flat_y and truth/page.json from a synthetic folio's truth
/// folder. BadInput / NotFound when they are missing or malformed.
Result<SyntheticTruth> readSyntheticTruth(const std::filesystem::path& truthFolder);

/// Whether a character's ink box spans the x-height (a c e m n o r s u v w x z).
bool isXHeightLetter(char32_t c);

/// Point location in a flat map: the face and barycentrics of a flat position, by a uniform
/// grid of face bounding boxes. For turning true page positions into surface points.
class FlatLocator {
 public:
  /// uv #V×2 (any orientation), F #F×3; cell size about the mean edge length.
  FlatLocator(const Eigen::MatrixX2d& uv, const Eigen::MatrixX3i& F);
  /// The surface point at `p`, or nullopt outside every face.
  [[nodiscard]] std::optional<SurfacePoint> locate(const Eigen::Vector2d& p) const;

 private:
  Eigen::MatrixX2d uv_;
  Eigen::MatrixX3i F_;
  Eigen::Vector2d lo_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> bins_;
};

/// A true deformation at one face in jacobian_field.h's terms: `along` and `up` are the
/// surface images of the page's unit vectors along the text and up the page (D e_x, −D e_y of
/// D = ∂world/∂page with page y down). The page's up lands along β(d⊥ + shear·d), d the unit
/// text direction, and ratio = α/β. NaN for a degenerate face.
struct TrueShear {
  double shear = 0;
  double ratio = 1;
};
TrueShear trueShear(const Eigen::Vector3d& along, const Eigen::Vector3d& up);

/// Options of constraintsFromTruth.
struct TruthConstraintOptions {
  double lineStepMm = 10.0;  ///< spacing of the points taken along each true baseline (denser sets fold the linear solution)
  int maxLetters = 2000;    ///< at most this many Letter samples (evenly thinned)
  [[nodiscard]] Status Check() const;
};

/// The constraints a perfect detector would produce: every true baseline as a TextLine of
/// surface points (located in the true flat map; points in holes skipped), and per x-height
/// letter a Letter sample at its box centre with across = |D e_y| of the true deformation
/// D = ∂world/∂page and xHeightMm = x-height · across, and beside it an Ellipse sample with
/// along / across = |D e_x| / |D e_y| (the absolute anisotropy, which template-relative
/// letters lack), and a Slant sample with the true shear as its lean (handLean = 0);
/// nominalXHeightMm = the page's x-height. For tests and benchmarks.
Result<ConstraintSet> constraintsFromTruth(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                           const SyntheticTruth& truth, const TruthConstraintOptions& options = {});

/// The metrics of one flat map.
struct RestoreMetrics {
  double rmsErrorMm = 0;           ///< RMS vertex distance after the similarity alignment
  double rmsErrorPercentWidth = 0; ///< the same as % of the page width
  double similarityScale = 0;      ///< scale of the alignment (1 = the map is in page mm)
  /// RMS error of the vertices inside the text block (same alignment), where the writing
  /// measures the deformation; NaN when the truth has no text block.
  double textBlockRmsErrorMm = 0;
  double textBlockRmsErrorPercentWidth = 0;
  double baselineRmsXHeight = 0;   ///< RMS distance of baseline points from their line's fit, in x-heights
  double worstBaselineXHeight = 0; ///< the largest per-baseline RMS, in x-heights
  double parallelismDeg = 0;       ///< RMS angle between fitted baselines and their mean direction
  double xHeightCv = 0;            ///< CV of restored / true heights of x-height letters
  int flipped = 0;                 ///< folded triangles of the map
  int baselines = 0, baselinePoints = 0, glyphs = 0;  ///< what was measured
};

/// Measures `uv` (#V×2, u right, v up) of (F) against `truth`. BadInput for size mismatches or
/// too little truth inside the mesh to measure.
Result<RestoreMetrics> measureRestoration(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv, const SyntheticTruth& truth);

/// Global LSCM of (V, F) (free boundary, holes allowed) measured the same way; `uv` receives the map.
Result<RestoreMetrics> measureLscm(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const SyntheticTruth& truth,
                                   Eigen::MatrixX2d* uv = nullptr);

}  // namespace recto::restore
