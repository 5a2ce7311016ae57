#pragma once
/// View-dependent blended texture (DESIGN.md, Texturing): every triangle gets its own region of
/// an atlas, laid out with its true shape at a resolution set by the best camera's sampling
/// there, padded so no seam bleeds; each texel is the Unstructured-Lumigraph blend of the
/// vertex cameras' photographs, read through OpenImageIO's texture cache (never whole).
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/reconstruct/camera.h"
#include "recto/reconstruct/view_selection.h"

namespace recto::reconstruct {

/// Options of buildTextureAtlas.
struct TextureAtlasOptions {
  /// Upper bound of the texel density, pixels per millimetre (default 24 ≈ 600 DPI).
  double maxTexelsPerMm = 600.0 / 25.4;
  /// Upper bound of the atlas size in texels (default 64 M); densities shrink to fit.
  double maxTexels = 64e6;
  /// Texels of padding around each triangle (default 2).
  int padding = 2;
  /// Millimetres per model unit (default 1: the mesh is in mm).
  double mmPerUnit = 1.0;
  [[nodiscard]] Status Check() const;
};

/// An RGB atlas with per-corner texture coordinates.
struct TextureAtlas {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width × height × 3, rows top to bottom
  Eigen::MatrixX2d TC;            ///< #F·3 × 2 texture coordinates, v up (OBJ)
  Eigen::MatrixX3i FTC;           ///< #F × 3 indices into TC
  double texelsPerMm = 0.0;       ///< the largest density used
};

/// Builds the atlas for mesh (V, F) from `cameras` whose photographs are `imageFolder /
/// camera.imageName`, blending with `views` (from selectViews). Errors name a photograph that
/// cannot be read.
Result<TextureAtlas> buildTextureAtlas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                       const std::vector<Camera>& cameras, const std::filesystem::path& imageFolder,
                                       const ViewSelection& views, const TextureAtlasOptions& options,
                                       const JobContext& context);

}  // namespace recto::reconstruct
