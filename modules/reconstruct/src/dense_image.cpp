#include "dense_image.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "recto/capture/image_thumbnail.h"

namespace recto::reconstruct::dense {

Result<StereoImage> loadStereoImage(const Camera& camera, const std::filesystem::path& folder, int maxImageSize) {
  const std::filesystem::path path = folder / camera.imageName;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Error{ErrorCode::BadInput, path.string() + ": the photograph of image " + std::to_string(camera.imageId) +
                                          " does not exist"};
  }
  auto photo = capture::readThumbnail(path, maxImageSize);
  if (!photo) return photo.error();
  const Intrinsics& k = camera.intrinsics;
  const double sx = double(photo->width) / k.width, sy = double(photo->height) / k.height;
  if (std::abs(sx - sy) > 0.02 * std::max(sx, sy) + 2.0 / std::min(photo->width, photo->height)) {
    return Error{ErrorCode::BadInput, path.string() + ": its aspect ratio does not match camera " + std::to_string(k.id) +
                                          " (" + std::to_string(k.width) + "×" + std::to_string(k.height) + ")"};
  }
  StereoImage image;
  image.width = photo->width;
  image.height = photo->height;
  // Pinhole with the camera's focal length and principal point, scaled; −0.5 turns COLMAP's
  // pixel-corner coordinates into sample indices.
  double fx = k.params[0], fy = k.params[0], cx = k.params[1], cy = k.params[2];
  if (k.model == CameraModel::Pinhole || k.model == CameraModel::OpenCV) {
    fy = k.params[1];
    cx = k.params[2];
    cy = k.params[3];
  }
  image.K << fx * sx, 0, cx * sx - 0.5, 0, fy * sy, cy * sy - 0.5, 0, 0, 1;
  image.Kinv = image.K.inverse();
  image.R = camera.R();
  image.t = camera.translation;

  const int w = image.width, h = image.height;
  const std::vector<std::uint8_t>& src = photo->pixels;
  image.grey.assign(std::size_t(w) * h, NAN);
  image.rgb.assign(std::size_t(w) * h * 3, 0);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const Eigen::Vector3d ray = image.Kinv * Eigen::Vector3d(i, j, 1);
      const Eigen::Vector2d full = k.project(ray);
      const double x = full.x() * sx - 0.5, y = full.y() * sy - 0.5;
      if (!(x >= 0 && y >= 0 && x <= w - 1 && y <= h - 1)) continue;
      const int x0 = std::min(int(x), w - 2), y0 = std::min(int(y), h - 2);
      const double ax = x - x0, ay = y - y0;
      double c[3];
      for (int ch = 0; ch < 3; ++ch) {
        auto v = [&](int xx, int yy) { return double(src[(std::size_t(yy) * w + xx) * 3 + ch]); };
        c[ch] = (1 - ay) * ((1 - ax) * v(x0, y0) + ax * v(x0 + 1, y0)) + ay * ((1 - ax) * v(x0, y0 + 1) + ax * v(x0 + 1, y0 + 1));
      }
      const std::size_t p = std::size_t(j) * w + i;
      image.grey[p] = float(0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]);
      for (int ch = 0; ch < 3; ++ch) image.rgb[3 * p + ch] = std::uint8_t(std::lround(std::clamp(c[ch], 0.0, 255.0)));
    }
  }
  return image;
}

}  // namespace recto::reconstruct::dense
