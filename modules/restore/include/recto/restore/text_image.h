#pragma once
/// The image the writing detectors read: the sheet flattened (ARAP from the global LSCM, or
/// the LSCM itself) and rendered as grey at a working resolution, rotated so the text runs
/// along +u (left to right, lines top to bottom with v down), with the mapping pixel →
/// surface point kept. Neither flattening is metric, so every length measured in the image is
/// converted to the surface with the map's per-face Jacobian (surfaceScale).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/restore/flat_raster.h"

namespace recto::restore {

/// A grey image with a validity mask: brightness in [0, 1] (parchment ≈ 1, ink dark) and
/// mask 1 where there is material. Pixel (x, y) is value[y * width + x], y down.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<float> value;
  std::vector<std::uint8_t> mask;
  [[nodiscard]] bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  [[nodiscard]] float at(int x, int y) const { return value[std::size_t(y) * width + x]; }
  [[nodiscard]] bool valid(int x, int y) const { return inside(x, y) && mask[std::size_t(y) * width + x] != 0; }
  /// Bilinear brightness at a pixel position (centres at +0.5), 1 (no ink) outside.
  [[nodiscard]] double sample(double x, double y) const;
};

/// Reads any image OpenImageIO can open as grey brightness (mask all ones), for running the
/// detectors on plain photographs. BadInput when it cannot be read.
Result<GreyImage> loadGreyImage(const std::filesystem::path& path);

/// Divides brightness by a smooth background (Gaussian of `sigmaPx` over valid pixels), so
/// scorch, stains and shading do not read as ink; the result is clamped to [0, 1] and
/// invalid pixels become 1.
GreyImage flattenBackground(const GreyImage& image, double sigmaPx);

/// Options of the text orientation search (DESIGN.md, text orientation field: rotate in
/// steps, maximise the variance of the row-projection profile).
struct OrientationOptions {
  double stepDeg = 1.0;         ///< angle step of the search over a half turn
  double tileSizePx = 600.0;    ///< profiles are taken on square tiles of this size, so curved
                                ///< lines still give sharp local profiles; their variances add
  double periodPx = 40.0;       ///< about the line pitch: the profile is high-passed at ~2 pitches
  [[nodiscard]] Status Check() const;
};

/// The axis of the writing in an image: the angle θ in [−π/2, π/2) (radians, image frame x
/// right, y down) such that the lines run along ±(cos θ, sin θ).
double textAxisAngle(const GreyImage& image, const OrientationOptions& options = {});

/// Whether writing along (cos θ, sin θ) stands upside down: Latin writing has more ascenders
/// than descenders, so down the page the ink drops more sharply at the baseline than it rises
/// at the x-line. Needs letters a few pixels tall with sharp edges (at 10 px/mm the cue clears
/// a tie by 5-11 % on synthetic pages and reconstructions; at 4 px/mm by 1-3 %).
bool textIsUpsideDown(const GreyImage& image, double angleRad, const OrientationOptions& options = {});

/// Rotates an image by −θ about its centre into a new canvas that holds all of it, so text
/// at angle θ becomes horizontal. `rotation` returns the 2×3 affine map from output pixels to
/// input pixels. Invalid (mask 0) outside the source.
GreyImage rotateImage(const GreyImage& image, double angleRad, Eigen::Matrix<double, 2, 3>* rotation = nullptr);

/// The scale of the writing in a text-aligned image, in pixels.
struct WritingScale {
  double linePitchPx = 0;  ///< distance between neighbouring baselines
  double xHeightPx = 0;    ///< median height of the x-band letters
};

/// Estimates line pitch (autocorrelation of tile row profiles of ink) and x-height (median
/// height of glyph-sized ink components) of a text-aligned image. BadInput when the image
/// holds no measurable writing.
Result<WritingScale> estimateWritingScale(const GreyImage& image);

/// How makeTextImage flattens the sheet.
enum class TextImageFlattening {
  Lscm,  ///< the global LSCM: conformal, fans the lines out where the sheet is folded
  Arap,  ///< ARAP from the LSCM (holes closed for the solve): nearly isometric, lines stay straight
};

/// Options of makeTextImage.
struct TextImageOptions {
  TextImageFlattening flattening = TextImageFlattening::Arap;
  double pixelsPerMm = 10.0;     ///< working resolution of the text image (x-height ~3.4 mm → ~30 px)
  double backgroundSigmaMm = 4.0;  ///< background flattening (scorch, stains)
  OrientationOptions orientation;  ///< tile size and period are set from pixelsPerMm when left at 0
  [[nodiscard]] Status Check() const;
};

/// The text-aligned flat image of a sheet and its mapping to the surface.
struct TextImage {
  Eigen::MatrixX2d uv;     ///< #V×2 the rotated flat map (its mm): text along +u, v down the page
  FlatRaster raster;       ///< the texture through uv, with face map
  GreyImage grey;          ///< background-flattened brightness of raster, mask = alpha
  double rotationRad = 0;  ///< angle of the text in the unrotated flat raster (before alignment)
  /// Per face: surface mm per uv mm along u (column 0) and along v (column 1).
  Eigen::MatrixX2d surfaceScale;
  /// The surface point under a pixel position, or nullopt off the sheet.
  [[nodiscard]] std::optional<param::SurfacePoint> surfacePoint(const Eigen::MatrixX3i& F, const Eigen::Vector2d& pixel) const {
    return surfacePointAt(raster, F, uv, pixel);
  }
  /// Surface mm per image pixel along x and y at a pixel position (nullopt off the sheet).
  [[nodiscard]] std::optional<Eigen::Vector2d> surfacePerPixel(const Eigen::Vector2d& pixel) const;
};

/// Flattens `mesh` (options.flattening; ARAP falls back to the LSCM when it fails), renders it
/// at options.pixelsPerMm, finds the text direction and re-renders rotated so the text runs
/// along +u. BadInput for a mesh LSCM rejects (not one connected piece with a boundary) or
/// without texture; Cancelled when stopped.
Result<TextImage> makeTextImage(const mesh::TriangleMesh& mesh, const TextureImage& texture,
                                const TextImageOptions& options = {}, const JobContext& context = JobContext::none());

/// Per face (#F×2): surface length per flat length along u and along v of the flat map `uv`.
Eigen::MatrixX2d flatToSurfaceScale(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv);

}  // namespace recto::restore
