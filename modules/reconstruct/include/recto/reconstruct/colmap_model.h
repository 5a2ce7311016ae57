#pragma once
/// COLMAP sparse models on disk (cameras, images, points3D; .bin or .txt) as Recto types.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/reconstruct/camera.h"

namespace recto::reconstruct {

/// A triangulated scene point with its colour and track length.
struct SparsePoint {
  std::int64_t id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix<std::uint8_t, 3, 1> colour = Eigen::Matrix<std::uint8_t, 3, 1>::Zero();
  double error = 0.0;    ///< mean reprojection error, pixels
  /// COLMAP image ids of the images observing it, its track (empty where the model has no
  /// tracks, as a synthetic truth).
  std::vector<int> trackImageIds;
};

/// A sparse reconstruction: registered cameras and scene points.
struct SparseModel {
  std::vector<Camera> cameras;  ///< sorted by image name
  std::vector<SparsePoint> points;
  /// Mean reprojection error over all points, pixels.
  [[nodiscard]] double meanReprojectionError() const;
};

/// Reads a model folder with cameras.bin/images.bin/points3D.bin or their .txt versions
/// (binary preferred when both exist). BadInput naming the file for a malformed model.
Result<SparseModel> readColmapModel(const std::filesystem::path& folder);

/// Writes cameras.txt, images.txt and points3D.txt into `folder`: a whole COLMAP model, each
/// image with its observations and each point with the track they give.
Status writeColmapModelText(const std::filesystem::path& folder, const SparseModel& model);

/// COLMAP's cameras.txt for the model's intrinsics, one line per camera id.
std::string colmapCamerasText(const SparseModel& model);

}  // namespace recto::reconstruct
