#pragma once
/// COLMAP's scratch database (colmap.db), as far as Recto edits it between COLMAP's steps:
/// which image has which id, and one image's features replaced, with its matches forgotten
/// so that COLMAP's matcher computes them again.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::reconstruct {

/// Features of one image in COLMAP's layout.
struct ColmapFeatures {
  /// Per keypoint x, y (COLMAP's pixels: the first pixel's centre at 0.5) and the affine
  /// frame a11, a12, a21, a22 (scale and orientation).
  Eigen::Matrix<float, Eigen::Dynamic, 6, Eigen::RowMajor> frames;
  /// Per keypoint a SIFT descriptor, L1-root normalised and stored as min(255, 512·x).
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 128, Eigen::RowMajor> descriptors;
};

/// Image ids by image name. NotFound when the file is missing, Corrupt when it is not a
/// COLMAP database.
Result<std::map<std::string, int>> readColmapImageIds(const std::filesystem::path& database);

/// Whether every camera in the database has its focal length from the photographs' EXIF
/// (COLMAP's prior_focal_length) rather than COLMAP's guess. False for an empty database.
Result<bool> colmapFocalLengthsFromExif(const std::filesystem::path& database);

/// Sets each named image's camera focal length (the first camera parameter, pixels) to the
/// given value and marks it a prior, in one transaction: COLMAP's own EXIF prior divides the
/// 35 mm equivalent by 35 rather than 36 mm. Images not in the database are skipped; returns
/// how many cameras changed.
Result<int> setColmapFocalPriors(const std::filesystem::path& database, const std::map<std::string, double>& focalPixels);

/// Replaces the keypoints and descriptors of image `imageId` and deletes its matches and
/// verified two-view geometries, in one transaction.
Status replaceColmapFeatures(const std::filesystem::path& database, int imageId, const ColmapFeatures& features);

}  // namespace recto::reconstruct
