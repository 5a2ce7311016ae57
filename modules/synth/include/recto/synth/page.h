#pragma once
/// The flat written page: parchment albedo (discolouration, fibres, follicles, stains,
/// scorch, holes) with a ruled text block in a calligraphic font, and the ground truth of its
/// layout (baselines, x-height, margins, glyph boxes). Coordinates: flat page millimetres as
/// in damage.h (origin top-left, y down); page pixel (i, j) covers
/// [i, i+1) × [j, j+1) / pixelsPerMm().
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/synth/damage.h"

namespace recto::synth {

/// Options of the page generator.
struct PageOptions {
  /// Resolution of the page image in dots per inch (default 300; 50–600).
  double dpi = 300.0;
  /// Range of the number of ruled text lines (default 25–40).
  int minLines = 25;
  int maxLines = 40;
  /// A few short notes in the outer margin (default on).
  bool marginalia = true;
  /// A large red initial at the start of the text (default on).
  bool initial = true;
  /// The calligraphic font (default: URW Z003 from fonts-urw-base35).
  std::filesystem::path fontPath = "/usr/share/fonts/opentype/urw-base35/Z003-MediumItalic.otf";
  /// Threads for the pixel work (0: all cores).
  int threads = 0;
  [[nodiscard]] Status Check() const;
};

/// What a line of writing is.
enum class LineKind { Text, Marginal };

/// One written line: its baseline as a polyline in flat page mm (left to right) and its x-height.
struct TextLine {
  LineKind kind = LineKind::Text;
  std::vector<Eigen::Vector2d> baselineMm;
  double xHeightMm = 0.0;
};

/// One written glyph: its character and ink bounding box (flat page mm, min/max corners).
struct Glyph {
  char32_t character = 0;
  int line = -1;                 ///< index into Page::lines (-1 for the initial)
  Eigen::Vector2d minMm, maxMm;  ///< ink box
};

/// Margins of the text block, mm from each page edge.
struct Margins {
  double left = 0, right = 0, top = 0, bottom = 0;
};

/// A generated page: RGBA pixels (sRGB, 8 bit; alpha 0 where parchment is missing) and truth.
struct Page {
  double widthMm = 0, heightMm = 0, dpi = 0;
  int width = 0, height = 0;          ///< pixels
  std::vector<std::uint8_t> rgba;     ///< width × height × 4, row-major, top row first
  Margins margins;
  double lineSpacingMm = 0;
  std::vector<TextLine> lines;
  std::vector<Glyph> glyphs;
  [[nodiscard]] double pixelsPerMm() const { return dpi / 25.4; }
  /// Bilinear sample of RGB (0–1, sRGB-encoded) at a flat position in mm (clamped to the page).
  [[nodiscard]] Eigen::Vector3d sample(const Eigen::Vector2d& flatMm) const;
};

/// Renders the page for `damage` (burn and holes come from it). BadInput when the font
/// cannot be loaded; Cancelled when the context asks to stop.
Result<Page> makePage(const DamageModel& damage, const PageOptions& options, std::uint64_t seed,
                      const JobContext& context = JobContext::none());

}  // namespace recto::synth
