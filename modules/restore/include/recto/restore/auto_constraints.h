#pragma once
/// The automatic mode of the restoration constraints (`recto-cli restore --auto`): on the
/// textured mesh alone, the text-aligned flat image (text_image.h), every baseline traced
/// (baseline_tracer.h), a letter template cut from the folio or given, its multi-scale NCC
/// detections (letter_size.h) and the spacing of neighbouring baselines, turned into a
/// ConstraintSet. All scales are surface lengths (the text image's per-face Jacobian converts
/// image lengths), relative to one common factor:
///  - Letter: along, across = the template's horizontal, vertical scale at the letter;
///    xHeightMm = across × template x-height (surface mm).
///  - LinePitch: across = surface distance between neighbouring baselines divided by the
///    sheet's median pitch-to-x-height ratio times the template x-height, so it is in the
///    same unit as the Letter across (pitch/x-height is a constant of the book's ruling).
///  - Slant: the stems' lean on the surface, window by window along each line (slant.h).
///  - Vertical: the margins (margins.h), from where the lines' ink begins and ends, chained in
///    a first restoration with the lines and scales above; the constraints are then those of
///    the second.
///  - TextLine and Vertical along the intact page edges (page_edges.h): the straight runs of
///    the outline in the same first restoration.
#include <memory>
#include <string>
#include <vector>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/restore/baseline_tracer.h"
#include "recto/restore/constraints.h"
#include "recto/restore/flat_raster.h"
#include "recto/restore/letter_size.h"
#include "recto/restore/margins.h"
#include "recto/restore/page_edges.h"
#include "recto/restore/restoration.h"
#include "recto/restore/slant.h"
#include "recto/restore/text_image.h"

namespace recto::restore {

/// Options of detectConstraints.
struct AutoConstraintOptions {
  TextImageOptions textImage;        ///< working resolution and orientation search
  BaselineTracerOptions tracer;      ///< dynamic-programming tracer
  LetterSizeOptions letters;         ///< template building and NCC detection
  double pointSpacingMm = 10.0;      ///< spacing of a TextLine's points (text-image mm ≈ surface mm); denser lines over-constrain the inversion
  double pitchSpacingMm = 8.0;       ///< spacing of LinePitch samples along each line
  bool findSlant = true;             ///< measure the stems' lean (the shear of the parchment)
  SlantOptions slant;                ///< its windows and search
  bool findMargins = true;           ///< detect the text block's margins as verticals
  MarginOptions margins;             ///< ink ends and their chaining
  bool findEdges = true;             ///< constrain the intact (straight) page edges (needs findMargins' first restoration)
  PageEdgeOptions edges;             ///< their straightness test
  std::vector<LetterTemplate> templates;  ///< reuse these (the first is used); empty: cut one from the folio
  std::string source;                ///< recorded in a template cut from this folio
  [[nodiscard]] Status Check() const;
};

/// Everything the automatic mode found, for inspection and tests.
struct AutoConstraintDetails {
  ConstraintSet constraints;
  TextImage image;
  WritingScale scale;                     ///< in text-image pixels
  std::vector<TracedBaseline> baselines;  ///< in text-image pixels, as the first constraints.lines (the edges follow)
  LetterTemplate letter;                  ///< the template used
  std::vector<LetterDetection> letters;   ///< as the Letter samples, in order
  std::vector<SlantDetection> slants;     ///< as the Slant samples, in order
  std::vector<LineInkEnds> lineEnds;      ///< per baseline, in text-image pixels (with findMargins)
  PageEdges edges;                        ///< the intact page edges, as added to constraints (with findEdges)
  /// The Restorer of the margins' first restoration (default RestoreOptions; holes closed, field
  /// analysed, its solution kept), so the caller's solve with all the constraints starts warm
  /// instead of building another; null when no first restoration ran.
  std::shared_ptr<Restorer> restorer;
};

/// The whole automatic mode with its intermediate results. BadInput when the mesh cannot be
/// flattened or holds no measurable writing; Cancelled when stopped.
Result<AutoConstraintDetails> detectConstraintsDetailed(const mesh::TriangleMesh& mesh, const TextureImage& texture,
                                                        const AutoConstraintOptions& options = {},
                                                        const JobContext& context = JobContext::none());

/// The constraints of detectConstraintsDetailed.
Result<ConstraintSet> detectConstraints(const mesh::TriangleMesh& mesh, const TextureImage& texture,
                                        const AutoConstraintOptions& options = {},
                                        const JobContext& context = JobContext::none());

}  // namespace recto::restore
