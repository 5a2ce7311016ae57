#pragma once
/// Photographs of the scene by Embree ray casting: stratified supersampling (≥ 4 samples per
/// pixel), trilinear mip-mapped sampling of the page texture, soft shadows from three area
/// lights, a black velvet table, the colour checker and ball bearings, vignetting, exposure
/// and sensor noise, optional blur; and the ray queries the truth (visibility) needs.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/synth/camera.h"
#include "recto/synth/page.h"
#include "recto/synth/scene.h"

namespace recto::synth {

/// Options of the renderer.
struct RenderOptions {
  /// Samples per pixel (default 4, at least 4), stratified on a grid when a square.
  int samplesPerPixel = 4;
  /// Threads (0: all cores).
  int threads = 0;
  /// Sensor noise: shot-noise gain and read noise, in linear units of full scale.
  double shotNoise = 0.0004;
  double readNoise = 0.004;
  /// Light from the room besides the three lamps, as a fraction of the lamps' irradiance.
  double ambient = 0.03;
  /// Darkening in the image corners (fraction of the centre's brightness lost).
  double vignetting = 0.2;
  [[nodiscard]] Status Check() const;
};

/// An 8-bit sRGB image, row-major, top row first.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width × height × 3
};

/// Renders photographs of one scene. Construction builds the Embree scene once; render() and
/// the queries may be called from several threads.
class Renderer {
 public:
  /// `sheet` needs flat_x / flat_y (the texture look-up) and must outlive the renderer, as
  /// must `page`.
  Renderer(const Scene& scene, const mesh::TriangleMesh& sheet, const Page& page, const RenderOptions& options,
           std::uint64_t seed);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The photograph seen by `camera`. Cancelled when the context asks to stop.
  [[nodiscard]] Result<RgbImage> render(const Camera& camera, const JobContext& context = JobContext::none()) const;

  /// Whether the segment from `from` to `to` (world mm) is blocked by the sheet, checker or
  /// bearings (the table is ignored), leaving out `epsilonMm` at the end near `to`.
  [[nodiscard]] bool occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double epsilonMm = 0.05) const;

  /// Per sheet vertex: 1 when it projects inside the image, faces the camera (vertex normal)
  /// and nothing blocks the ray from the camera centre; 0 otherwise. Not yet eroded.
  [[nodiscard]] std::vector<char> vertexVisibility(const Camera& camera) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// EXIF settings of a synthetic photograph.
struct PhotoMetadata {
  std::string make = "Canon";
  std::string model = "Canon EOS 5D Mark III";
  std::string lens = "EF24-105mm f/4L IS USM";
  std::string timestamp = "2024:01:01 10:00:00";  ///< "YYYY:MM:DD HH:MM:SS"
  double exposureTimeS = 1.0 / 125.0;
  double fNumber = 8.0;
  int iso = 200;
  int jpegQuality = 92;
};

/// Encodes `image` as a JPEG with EXIF: make, model, lens, focal length (mm) and its 35 mm
/// equivalent, focal plane resolution (pixels per inch of sensor), exposure, date.
Result<std::string> encodeJpeg(const RgbImage& image, const Camera& camera, const PhotoMetadata& metadata);

/// Encodes 8-bit pixels (1, 3 or 4 channels) as PNG.
Result<std::string> encodePng(int width, int height, int channels, const std::uint8_t* pixels);

}  // namespace recto::synth
