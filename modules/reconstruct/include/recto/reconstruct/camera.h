#pragma once
/// A photograph's camera as COLMAP models it: intrinsics (model and parameters) and pose.
/// World → camera: x_c = R·X + t; camera looks along +z, image y down, pixel centres at +0.5.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "recto/core/result.h"

namespace recto::reconstruct {

/// COLMAP's camera models, with their ids in COLMAP's binary files.
enum class CameraModel {
  SimplePinhole = 0,  ///< f, cx, cy
  Pinhole = 1,        ///< fx, fy, cx, cy
  SimpleRadial = 2,   ///< f, cx, cy, k
  Radial = 3,         ///< f, cx, cy, k1, k2
  OpenCV = 4,         ///< fx, fy, cx, cy, k1, k2, p1, p2
};

/// COLMAP's name of a model ("SIMPLE_RADIAL"), and the parameter count.
const char* cameraModelName(CameraModel model);
int cameraModelParameterCount(CameraModel model);
/// Parses a model name or binary id; BadInput for models Recto does not handle (fisheye …).
Result<CameraModel> cameraModelFromName(const std::string& name);
Result<CameraModel> cameraModelFromId(int id);

/// Intrinsics of one physical camera set-up.
struct Intrinsics {
  int id = 0;                 ///< COLMAP camera id
  CameraModel model = CameraModel::SimpleRadial;
  int width = 0;              ///< pixels
  int height = 0;             ///< pixels
  std::vector<double> params;  ///< in COLMAP's order for the model

  /// Pixel of a point in camera coordinates (z > 0), with the model's distortion.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& cameraPoint) const;
  /// Mean focal length in pixels.
  [[nodiscard]] double focalLength() const;
  /// The inverse of project: normalised image coordinates (x/z, y/z) of the ray through
  /// `pixel`, by Gauss–Newton through the model's distortion from the pinhole inverse.
  [[nodiscard]] Eigen::Vector2d normalisedRay(const Eigen::Vector2d& pixel) const;
};

/// A feature of a photograph: its pixel and the sparse point it observes (−1: none).
struct Observation {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  std::int64_t pointId = -1;
};

/// One registered photograph.
struct Camera {
  int imageId = 0;          ///< COLMAP image id
  std::string imageName;    ///< file name relative to the image folder
  Intrinsics intrinsics;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< R (world → camera)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();         ///< t (world → camera)
  /// COLMAP's POINTS2D of the image (empty where the model has none, as a synthetic truth).
  std::vector<Observation> observations;

  [[nodiscard]] Eigen::Matrix3d R() const { return rotation.toRotationMatrix(); }
  /// Camera centre in world coordinates, −Rᵀt.
  [[nodiscard]] Eigen::Vector3d centre() const { return -(R().transpose() * translation); }
  /// Unit viewing direction (the camera's +z axis) in world coordinates.
  [[nodiscard]] Eigen::Vector3d viewDirection() const { return R().transpose().col(2); }
  /// Pixel of a world point, and whether it lies in front of the camera.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& world, bool* inFront = nullptr) const;
};

}  // namespace recto::reconstruct
