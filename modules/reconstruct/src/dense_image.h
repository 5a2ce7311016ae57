#pragma once
// A photograph prepared for dense stereo: downscaled, undistorted to a pinhole camera, grey for
// matching and RGB for colouring the fused points. Private to the dense-stereo sources.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/reconstruct/camera.h"

namespace recto::reconstruct::dense {

/// An undistorted stereo image. Pixel (i, j) is the sample at index coordinates (i, j): the
/// intrinsics K map camera coordinates straight to those (COLMAP's pixel-centre +0.5 folded in).
struct StereoImage {
  int width = 0, height = 0;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity(), Kinv = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< world → camera rotation
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      ///< world → camera translation
  std::vector<float> grey;          ///< width × height luminance 0…255, NaN outside the photograph
  std::vector<std::uint8_t> rgb;    ///< width × height × 3

  [[nodiscard]] float at(int x, int y) const { return grey[std::size_t(y) * width + x]; }
  /// Bilinear luminance at index coordinates; NaN outside the image or the photograph.
  [[nodiscard]] float sample(float x, float y) const {
    if (!(x >= 0 && y >= 0 && x <= float(width - 1) && y <= float(height - 1))) return NAN;
    const int i = std::min(int(x), width - 2), j = std::min(int(y), height - 2);
    const float fx = x - float(i), fy = y - float(j);
    const float* p = &grey[std::size_t(j) * width + i];
    const float top = p[0] + fx * (p[1] - p[0]);
    const float bottom = p[width] + fx * (p[width + 1] - p[width]);
    return top + fy * (bottom - top);
  }
  /// Camera point → index coordinates (z > 0).
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& cameraPoint) const {
    const Eigen::Vector3d q = K * cameraPoint;
    return q.head<2>() / q.z();
  }
};

/// Reads `camera`'s photograph from `folder`, downscaled so its longest side is at most
/// `maxImageSize` (never enlarged; a photograph smaller than its camera stays small) and
/// resampled through the camera's distortion onto a pinhole image of the same size.
/// BadInput naming the file when it cannot be read or its aspect ratio differs from the camera's.
Result<StereoImage> loadStereoImage(const Camera& camera, const std::filesystem::path& folder, int maxImageSize);

}  // namespace recto::reconstruct::dense
