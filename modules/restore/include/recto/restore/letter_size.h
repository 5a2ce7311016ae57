#pragma once
/// Letter size from the writing (issue 7): a template of the commonest x-height letter cut
/// from the folio itself (isolated glyph-sized ink components near the median size,
/// clustered by shape, aligned on their boxes and averaged), then normalised cross-
/// correlation over INDEPENDENT horizontal and vertical scales at every glyph-sized
/// component. Fire shrink is not conformal, so the two scales are the along- and
/// across-text scales α, β (relative to the template) at that letter. All sizes are
/// converted to the surface with the text image's per-face Jacobian. Templates are saved as
/// PNG + JSON so the folios of one book can share them.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/restore/text_image.h"

namespace recto::restore {

/// A letter template: ink darkness over the letter's box plus a margin.
struct LetterTemplate {
  std::string name;        ///< e.g. "auto-1"
  int width = 0;           ///< template pixels
  int height = 0;
  std::vector<float> ink;  ///< row-major, 0 parchment … 1 ink
  double margin = 0.15;    ///< margin around the box on each side, as a fraction of the box
  double widthMm = 0;      ///< box width on the surface it was cut from, mm
  double xHeightMm = 0;    ///< box height on the surface (the x-height for an x-height letter), mm
  std::string source;      ///< where it was cut (mesh file or description)
  int members = 0;         ///< glyphs averaged
};

/// Writes `pngPath` (8-bit grey, ink dark) and a sidecar `pngPath` with extension .json
/// (format recto-letter-template/1: name, width_mm, x_height_mm, margin, source, members).
Status saveLetterTemplate(const std::filesystem::path& pngPath, const LetterTemplate& letter);
/// Reads a template written by saveLetterTemplate. BadInput for a missing or malformed file.
Result<LetterTemplate> loadLetterTemplate(const std::filesystem::path& pngPath);

/// Options of letter template building and detection.
struct LetterSizeOptions {
  int templateHeight = 32;  ///< template pixels across the box height (plus margins)
  int clusters = 10;        ///< shape clusters (k-means) among x-height glyphs
  /// Detections below this correlation are dropped: at 0.6 the template of an "a" also fits
  /// n, o, u at their own widths (log along/across off by 0.27 RMS on synthetic folios), at
  /// 0.9 only the letter itself (0.04–0.07).
  double minNcc = 0.9;
  double scaleSearch = 0.2; ///< search ±this fraction around the box-based scale, per axis
  /// A detection whose along or across scale differs from the median of its neighbours (within
  /// neighbourRadius line pitches, at least 5 of them) by more than this, in log, is another
  /// letter the template also fits (a t is a fifth taller than an a): the stretch of the
  /// parchment varies by a few per cent over that distance, not by a fifth.
  double maxNeighbourDeviation = 0.12;
  double neighbourRadius = 3.0;
  [[nodiscard]] Status Check() const;
};

/// One template match.
struct LetterDetection {
  Eigen::Vector2d centrePx;  ///< box centre in the text image
  double along = 0;          ///< horizontal scale relative to the template (surface lengths)
  double across = 0;         ///< vertical scale relative to the template
  double xHeightMm = 0;      ///< across × template x-height: the x-height on the surface, mm
  double ncc = 0;
};

/// Cuts the template of the commonest x-height letter out of `image`. BadInput when too few
/// letters are found.
Result<LetterTemplate> buildLetterTemplate(const TextImage& image, const WritingScale& scale,
                                           const LetterSizeOptions& options = {}, const std::string& source = "");

/// Multi-scale NCC of `letter` at every glyph-sized ink component of `image`, without the
/// matches whose scales stand out from their neighbours' (LetterSizeOptions::maxNeighbourDeviation).
std::vector<LetterDetection> detectLetters(const TextImage& image, const WritingScale& scale, const LetterTemplate& letter,
                                           const LetterSizeOptions& options = {});

}  // namespace recto::restore
