#pragma once
/// A photograph's camera as COLMAP describes it: the RADIAL model (f, cx, cy, k1, k2) and a
/// pose x_cam = R · X_world + t, with the camera looking along +z, x right, y down, and pixel
/// coordinates whose top-left pixel centre is (0.5, 0.5). Units: world millimetres, pixels.
#include <optional>
#include <string>

#include <Eigen/Core>

namespace recto::synth {

/// What a photograph is for, as the capture protocol names it.
enum class ImageRole { Overview, CloseUp, Fold };

/// "overview", "close-up", "fold".
const char* imageRoleName(ImageRole role);

/// One synthetic DSLR photograph's camera and capture settings.
struct Camera {
  int id = 1;                 ///< COLMAP camera and image id (1-based)
  std::string name;           ///< image file name, e.g. "IMG_0001.jpg"
  ImageRole role = ImageRole::Overview;
  int width = 0, height = 0;  ///< pixels
  double sensorWidthMm = 36.0;
  double focalMm = 50.0;      ///< lens focal length (what EXIF says)
  double f = 0;               ///< focal length in pixels = focalMm · width / sensorWidthMm
  double cx = 0, cy = 0;      ///< principal point, pixels
  double k1 = 0, k2 = 0;      ///< radial distortion of normalised coordinates
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< world → camera rotation
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      ///< world → camera translation, mm
  double focusDistanceMm = 500;  ///< distance to the aimed-at point
  double exposure = 1.0;         ///< relative exposure (1 = metered)
  double blurSigmaPx = 0.0;      ///< Gaussian blur of the whole image (0: sharp)

  /// Optical centre in the world, mm.
  [[nodiscard]] Eigen::Vector3d centre() const { return -R.transpose() * t; }
  /// Applies the radial distortion to normalised image coordinates.
  [[nodiscard]] Eigen::Vector2d distort(const Eigen::Vector2d& u) const;
  /// Inverse of distort (fixed-point iteration; exact to 1e-12 for mild distortion).
  [[nodiscard]] Eigen::Vector2d undistort(const Eigen::Vector2d& d) const;
  /// Pixel position of a world point, or nullopt behind the camera.
  [[nodiscard]] std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& X) const;
  /// Whether a pixel position lies inside the image.
  [[nodiscard]] bool inside(const Eigen::Vector2d& pixel) const {
    return pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < width && pixel.y() < height;
  }
  /// Unit world direction of the ray through a pixel position.
  [[nodiscard]] Eigen::Vector3d rayDirection(const Eigen::Vector2d& pixel) const;
  /// ∂pixel / ∂X_world at X (2×3, pixels per mm), including the distortion.
  [[nodiscard]] Eigen::Matrix<double, 2, 3> projectionJacobian(const Eigen::Vector3d& X) const;
};

}  // namespace recto::synth
