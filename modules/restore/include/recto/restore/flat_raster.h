#pragma once
/// Renders a textured mesh through a flat map (u, v per vertex, mm) into a raster: the
/// flattened image of a restoration, and the text-aligned images the detectors read.
/// Frame: pixel (col, row) covers flat [u0 + col/ppm, u0 + (col+1)/ppm) × [v0 + row/ppm, …),
/// so u grows to the right and v downwards, as on the page (page.png of a synthetic folio).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/param/flat_constraints.h"

namespace recto::restore {

/// An 8-bit RGB texture held in memory (atlases are at most a few hundred MB).
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major, top row first, 3 bytes per pixel
};

/// Reads `mesh.texture` (relative to `meshFolder`) through OpenImageIO as 8-bit RGB.
/// BadInput when the mesh has no texture or the image cannot be read.
Result<TextureImage> loadTexture(const mesh::TriangleMesh& mesh, const std::filesystem::path& meshFolder);

/// Options of renderFlatRaster.
struct FlatRasterOptions {
  double pixelsPerMm = 600.0 / 25.4;  ///< 600 DPI
  int marginPixels = 4;               ///< empty border around the sheet
  bool keepFaceMap = false;           ///< keep the face under each pixel (for surfacePointAt)
  std::int64_t maxPixels = 400'000'000;  ///< refuse rasters larger than this (memory guard)
  [[nodiscard]] Status Check() const;
};

/// A rendered flat raster with an alpha mask (0 outside the sheet, 255 inside).
struct FlatRaster {
  int width = 0;
  int height = 0;
  double pixelsPerMm = 1.0;
  Eigen::Vector2d originMm = Eigen::Vector2d::Zero();  ///< (u, v) of the top-left corner of pixel (0, 0)
  std::vector<std::uint8_t> rgba;   ///< row-major, 4 bytes per pixel
  std::vector<std::int32_t> face;   ///< per pixel the face under its centre or −1; empty unless kept
  /// Flat position (mm) of a pixel position (pixel centres at +0.5).
  [[nodiscard]] Eigen::Vector2d toFlat(const Eigen::Vector2d& pixel) const {
    return originMm + pixel / pixelsPerMm;
  }
  [[nodiscard]] Eigen::Vector2d toPixel(const Eigen::Vector2d& flatMm) const {
    return (flatMm - originMm) * pixelsPerMm;
  }
};

/// Renders `mesh` (with TC/FTC) textured by `texture` through `uv` (#V×2, mm) with bilinear
/// texture lookup; where the texture is finer than the raster each pixel averages the
/// lookups over its area inside its face (up to 8×8), so fine strokes are not aliased away.
/// BadInput for missing texture coordinates, wrong sizes, non-finite uv or a raster above
/// maxPixels; Cancelled when stopped.
Result<FlatRaster> renderFlatRaster(const mesh::TriangleMesh& mesh, const TextureImage& texture,
                                    const Eigen::MatrixX2d& uv, const FlatRasterOptions& options = {},
                                    const JobContext& context = JobContext::none());

/// The surface point under a pixel position (needs the face map), or nullopt outside the sheet.
std::optional<param::SurfacePoint> surfacePointAt(const FlatRaster& raster, const Eigen::MatrixX3i& F,
                                                  const Eigen::MatrixX2d& uv, const Eigen::Vector2d& pixel);

/// The flat position of a surface point under `uv`.
Eigen::Vector2d flatPosition(const param::SurfacePoint& point, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv);

/// Writes the raster as an 8-bit RGBA TIFF (alpha = sheet mask, resolution tags in DPI),
/// through a temporary file and a rename.
Status writeRasterTiff(const std::filesystem::path& path, const FlatRaster& raster);

}  // namespace recto::restore
