#pragma once
/// Small previews of photographs for thumbnail grids, with their pixels in memory.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "recto/core/result.h"

namespace recto::capture {

/// An 8-bit RGB image, rows top to bottom, 3 bytes per pixel, no padding.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< width × height × 3
};

/// Reads `path` and scales it to fit within maxEdge × maxEdge pixels (aspect kept, never
/// enlarged), with a filtered downsample. Works for every format probeImage accepts.
Result<RgbImage> readThumbnail(const std::filesystem::path& path, int maxEdge);

/// Writes an RGB image as PNG or JPEG (by extension) through a temporary and a rename.
Status writeRgbImage(const std::filesystem::path& path, const RgbImage& image);

}  // namespace recto::capture
