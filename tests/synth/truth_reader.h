#pragma once
// Reads back what recto-cli synth wrote (COLMAP text cameras, images), so the tests check the
// files themselves rather than the library's in-memory objects.
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "recto/synth/camera.h"

namespace recto::synth::test {

inline std::vector<Camera> readColmapCameras(const std::filesystem::path& truth) {
  std::map<int, Camera> intrinsics;
  std::ifstream cams(truth / "cameras.txt");
  std::string line;
  while (std::getline(cams, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    Camera c;
    std::string model;
    in >> c.id >> model >> c.width >> c.height >> c.f >> c.cx >> c.cy >> c.k1 >> c.k2;
    intrinsics[c.id] = c;
  }
  std::vector<Camera> out;
  std::ifstream imgs(truth / "images.txt");
  while (std::getline(imgs, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    int id = 0, camera = 0;
    double qw, qx, qy, qz;
    Eigen::Vector3d t;
    std::string name;
    in >> id >> qw >> qx >> qy >> qz >> t.x() >> t.y() >> t.z() >> camera >> name;
    Camera c = intrinsics.at(camera);
    c.id = id;
    c.name = name;
    c.R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    c.t = t;
    out.push_back(c);
    std::getline(imgs, line);  // the (empty) 2D point list
  }
  return out;
}

/// An 8-bit image read with OpenImageIO.
struct Image8 {
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> pixels;
  [[nodiscard]] double luminance(int x, int y) const {
    const unsigned char* p = &pixels[(std::size_t(y) * width + x) * channels];
    return channels >= 3 ? (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0 : p[0] / 255.0;
  }
  /// Mean luminance over a (2r+1)² box, clamped to the image.
  [[nodiscard]] double boxLuminance(double x, double y, int r) const {
    double sum = 0;
    int n = 0;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const int px = std::clamp(int(x) + dx, 0, width - 1), py = std::clamp(int(y) + dy, 0, height - 1);
        sum += luminance(px, py);
        ++n;
      }
    }
    return sum / n;
  }
};

inline Image8 readImage(const std::filesystem::path& path) {
  Image8 img;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return img;
  const OIIO::ImageSpec& spec = in->spec();
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  img.pixels.resize(std::size_t(img.width) * img.height * img.channels);
  in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT8, img.pixels.data());
  in->close();
  return img;
}

inline double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = double(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) { ma += a[i]; mb += b[i]; }
  ma /= n;
  mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

}  // namespace recto::synth::test
