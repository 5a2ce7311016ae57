#pragma once
/// A per-triangle texture atlas of the damaged sheet, like the one reconstruction produces:
/// faces are packed in pairs into square cells (in the mesh's shuffled face order), each mapped
/// affinely onto a right triangle and resampled from the page, so the atlas layout reveals
/// nothing of the flat page coordinates.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/synth/page.h"

namespace recto::synth {

/// Options of makeTriangleAtlas.
struct AtlasOptions {
  /// Texels per millimetre of flat page (0: the page's own resolution).
  double texelsPerMm = 0.0;
  /// Largest atlas side in pixels (the cell size shrinks to fit; default 8192).
  int maxSide = 8192;
  /// Gutter between neighbouring triangles, pixels (default 1.5), filled by extrapolation so
  /// that bilinear look-ups at the edges do not bleed.
  double gutterPx = 1.5;
  /// Threads for resampling (0: all cores).
  int threads = 0;
  [[nodiscard]] Status Check() const;
};

/// The atlas image (sRGB, 8 bit, RGB, top row first) and the mesh's TC / FTC for it.
struct TextureAtlas {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Eigen::MatrixX2d TC;   ///< OBJ convention: v up
  Eigen::MatrixX3i FTC;
};

/// Builds the atlas of `sheet` (needs flat_x / flat_y) from `page`.
TextureAtlas makeTriangleAtlas(const mesh::TriangleMesh& sheet, const Page& page, const AtlasOptions& options = {});

}  // namespace recto::synth
