#include "recto/restore/flat_raster.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace recto::restore {
namespace fs = std::filesystem;

Result<TextureImage> loadTexture(const mesh::TriangleMesh& mesh, const fs::path& meshFolder) {
  if (!mesh.hasTexture() || mesh.texture.empty()) {
    return Error{ErrorCode::BadInput, "the mesh has no texture (texture coordinates and an image are needed)"};
  }
  const fs::path path = meshFolder / mesh.texture;
  OIIO::ImageBuf source(path.string());
  if (!source.read(0, 0, /*force=*/true, OIIO::TypeDesc::UINT8)) {
    return Error{ErrorCode::BadInput, path.string() + ": cannot read texture (" + source.geterror() + ")"};
  }
  const OIIO::ImageSpec& spec = source.spec();
  TextureImage texture;
  texture.width = spec.width;
  texture.height = spec.height;
  texture.rgb.resize(std::size_t(spec.width) * spec.height * 3);
  // Grey textures repeat their one channel; alpha and extra channels are ignored.
  const int channels = spec.nchannels;
  std::vector<std::uint8_t> all(std::size_t(spec.width) * spec.height * channels);
  source.get_pixels(OIIO::ROI(0, spec.width, 0, spec.height, 0, 1, 0, channels), OIIO::TypeDesc::UINT8, all.data());
  for (std::size_t p = 0; p < std::size_t(spec.width) * spec.height; ++p) {
    for (int c = 0; c < 3; ++c) texture.rgb[p * 3 + c] = all[p * channels + std::min(c, channels - 1)];
  }
  return texture;
}

Status FlatRasterOptions::Check() const {
  if (!(pixelsPerMm > 0) || !std::isfinite(pixelsPerMm)) {
    return Error{ErrorCode::BadInput, "raster resolution must be a positive number of pixels per mm"};
  }
  if (marginPixels < 0) return Error{ErrorCode::BadInput, "raster margin must not be negative"};
  if (maxPixels <= 0) return Error{ErrorCode::BadInput, "raster pixel limit must be positive"};
  return {};
}

namespace {

// Adds the bilinear lookup of an OBJ texture coordinate (t grows upwards, clamped to the image)
// to `sum`.
void addTexture(const TextureImage& texture, double s, double t, double* sum) {
  const double x = std::clamp(s * texture.width - 0.5, 0.0, double(texture.width - 1));
  const double y = std::clamp((1.0 - t) * texture.height - 0.5, 0.0, double(texture.height - 1));
  const int x0 = int(x), y0 = int(y);
  const int x1 = std::min(x0 + 1, texture.width - 1), y1 = std::min(y0 + 1, texture.height - 1);
  const double fx = x - x0, fy = y - y0;
  const std::uint8_t* p00 = &texture.rgb[(std::size_t(y0) * texture.width + x0) * 3];
  const std::uint8_t* p10 = &texture.rgb[(std::size_t(y0) * texture.width + x1) * 3];
  const std::uint8_t* p01 = &texture.rgb[(std::size_t(y1) * texture.width + x0) * 3];
  const std::uint8_t* p11 = &texture.rgb[(std::size_t(y1) * texture.width + x1) * 3];
  const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  for (int c = 0; c < 3; ++c) sum[c] += w00 * p00[c] + w10 * p10[c] + w01 * p01[c] + w11 * p11[c];
}

// The bilinear lookup as 8-bit RGB.
void sampleTexture(const TextureImage& texture, double s, double t, std::uint8_t* out) {
  double sum[3] = {0, 0, 0};
  addTexture(texture, s, t, sum);
  for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(std::lround(std::clamp(sum[c], 0.0, 255.0)));
}

// Barycentric weights of p in the 2D triangle (a, b, c); nullopt for a degenerate triangle.
std::optional<Eigen::Vector3d> barycentric2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                             const Eigen::Vector2d& c, const Eigen::Vector2d& p) {
  const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  if (std::abs(det) < 1e-300) return std::nullopt;
  const double w1 = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / det;
  const double w2 = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / det;
  return Eigen::Vector3d(1.0 - w1 - w2, w1, w2);
}

// Samples per pixel side so that neighbouring samples lie at most about a texel apart: the
// texture's stretch over the pixel grid (at most 8). B maps a pixel offset from the face's
// first corner to the barycentric weights of its other two; T holds their texel offsets.
int samplesPerSide(const Eigen::Matrix2d& B, const Eigen::Matrix2d& T) {
  const Eigen::Matrix2d J = T * B;  // texels per pixel, column k along pixel axis k
  const double stretch = std::max(J.col(0).norm(), J.col(1).norm());
  if (!std::isfinite(stretch)) return 1;
  // Up to a quarter texel more per pixel aliases too little to pay four lookups a pixel (a
  // restored page is mostly rendered at about its texture's density).
  return std::clamp(int(std::ceil(stretch - 0.25)), 1, 8);
}

}  // namespace

Result<FlatRaster> renderFlatRaster(const mesh::TriangleMesh& mesh, const TextureImage& texture,
                                    const Eigen::MatrixX2d& uv, const FlatRasterOptions& options,
                                    const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  if (!mesh.hasTexture()) return Error{ErrorCode::BadInput, "the mesh has no texture coordinates"};
  if (uv.rows() != mesh.V.rows()) {
    return Error{ErrorCode::BadInput, "flat map has " + std::to_string(uv.rows()) + " positions for " +
                                          std::to_string(mesh.V.rows()) + " vertices"};
  }
  if (!uv.allFinite()) return Error{ErrorCode::BadInput, "flat map has non-finite positions"};
  if (texture.width <= 0 || texture.height <= 0 ||
      texture.rgb.size() != std::size_t(texture.width) * texture.height * 3) {
    return Error{ErrorCode::BadInput, "texture image is empty or inconsistent"};
  }
  if (uv.rows() == 0 || mesh.F.rows() == 0) return Error{ErrorCode::BadInput, "the mesh has no faces"};

  FlatRaster raster;
  raster.pixelsPerMm = options.pixelsPerMm;
  const Eigen::Vector2d lo = uv.colwise().minCoeff().transpose();
  const Eigen::Vector2d hi = uv.colwise().maxCoeff().transpose();
  raster.originMm = lo - Eigen::Vector2d::Constant(options.marginPixels / options.pixelsPerMm);
  const double w = std::ceil((hi.x() - lo.x()) * options.pixelsPerMm) + 2.0 * options.marginPixels;
  const double h = std::ceil((hi.y() - lo.y()) * options.pixelsPerMm) + 2.0 * options.marginPixels;
  if (w * h > double(options.maxPixels) || w > 2e9 || h > 2e9) {
    return Error{ErrorCode::BadInput, "flat raster of " + std::to_string(std::int64_t(w)) + " × " +
                                          std::to_string(std::int64_t(h)) +
                                          " pixels is above the limit; choose a lower resolution"};
  }
  raster.width = std::max(1, int(w));
  raster.height = std::max(1, int(h));
  const std::size_t pixels = std::size_t(raster.width) * raster.height;
  raster.rgba.assign(pixels * 4, 0);
  std::vector<std::int32_t> face(pixels, -1);

  const Eigen::Index faces = mesh.F.rows();
  const Eigen::Index step = std::max<Eigen::Index>(1, faces / 100);
  for (Eigen::Index f = 0; f < faces; ++f) {
    if (f % step == 0) {
      if (context.stopRequested()) return Error{ErrorCode::Cancelled, "rendering the flat raster was stopped"};
      context.progress(double(f) / double(faces), "rendering");
    }
    const Eigen::Vector2d a = raster.toPixel(uv.row(mesh.F(f, 0)).transpose());
    const Eigen::Vector2d b = raster.toPixel(uv.row(mesh.F(f, 1)).transpose());
    const Eigen::Vector2d c = raster.toPixel(uv.row(mesh.F(f, 2)).transpose());
    const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()}) - 0.5)));
    const int x1 = std::min(raster.width - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()}) - 0.5)));
    const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()}) - 0.5)));
    const int y1 = std::min(raster.height - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}) - 0.5)));
    const Eigen::Vector2d ta = mesh.TC.row(mesh.FTC(f, 0)).transpose(), tb = mesh.TC.row(mesh.FTC(f, 1)).transpose(),
                          tc = mesh.TC.row(mesh.FTC(f, 2)).transpose();
    // Barycentric weights (of b and c) are affine in the pixel position q: B (q − a).
    Eigen::Matrix2d P, T;
    P << b - a, c - a;
    T << tb - ta, tc - ta;
    T.row(0) *= texture.width;
    T.row(1) *= texture.height;
    const Eigen::Matrix2d B = std::abs(P.determinant()) > 1e-12 ? Eigen::Matrix2d(P.inverse()) : Eigen::Matrix2d::Zero();
    // Where the texture is finer than the raster, a pixel averages n×n samples over its own
    // area (a box filter): one bilinear lookup per pixel would alias fine strokes away.
    const int n = samplesPerSide(B, T);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const auto weights = barycentric2d(a, b, c, Eigen::Vector2d(x + 0.5, y + 0.5));
        // A small tolerance closes hairline cracks between neighbours; the first face wins.
        if (!weights || weights->minCoeff() < -1e-9) continue;
        const std::size_t p = std::size_t(y) * raster.width + x;
        if (face[p] >= 0) continue;
        face[p] = std::int32_t(f);
        std::uint8_t* out = &raster.rgba[p * 4];
        int count = 0;
        if (n > 1) {
          // Only samples inside the face: beyond it an atlas holds other charts.
          double sum[3] = {0, 0, 0};
          for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
              const Eigen::Vector2d bw = B * (Eigen::Vector2d(x + (i + 0.5) / n, y + (j + 0.5) / n) - a);
              if (bw.x() < -1e-9 || bw.y() < -1e-9 || 1.0 - bw.x() - bw.y() < -1e-9) continue;
              const Eigen::Vector2d st = ta + bw.x() * (tb - ta) + bw.y() * (tc - ta);
              addTexture(texture, st.x(), st.y(), sum);
              ++count;
            }
          }
          if (count > 0) {
            for (int k = 0; k < 3; ++k) out[k] = std::uint8_t(std::lround(sum[k] / count));
          }
        }
        if (count == 0) {
          const Eigen::Vector2d centre = (*weights)(0) * ta + (*weights)(1) * tb + (*weights)(2) * tc;
          sampleTexture(texture, centre.x(), centre.y(), out);
        }
        out[3] = 255;
      }
    }
  }
  context.progress(1.0, "rendering");
  if (options.keepFaceMap) raster.face = std::move(face);
  return raster;
}

std::optional<param::SurfacePoint> surfacePointAt(const FlatRaster& raster, const Eigen::MatrixX3i& F,
                                                  const Eigen::MatrixX2d& uv, const Eigen::Vector2d& pixel) {
  RECTO_CHECK(!raster.face.empty(), "surfacePointAt needs a raster rendered with keepFaceMap");
  const int x = int(std::floor(pixel.x())), y = int(std::floor(pixel.y()));
  if (x < 0 || y < 0 || x >= raster.width || y >= raster.height) return std::nullopt;
  const std::int32_t f = raster.face[std::size_t(y) * raster.width + x];
  if (f < 0) return std::nullopt;
  const Eigen::Vector2d p = raster.toFlat(pixel);
  const auto weights = barycentric2d(uv.row(F(f, 0)).transpose(), uv.row(F(f, 1)).transpose(),
                                     uv.row(F(f, 2)).transpose(), p);
  if (!weights) return std::nullopt;
  // The pixel centre lies in the face; a sub-pixel position may sit just outside: clamp.
  Eigen::Vector3d w = weights->cwiseMax(0.0);
  w /= w.sum();
  return param::SurfacePoint{f, w};
}

Eigen::Vector2d flatPosition(const param::SurfacePoint& point, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv) {
  RECTO_CHECK(point.face >= 0 && point.face < F.rows(), "surface point's face is out of range");
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) p += point.barycentric(k) * uv.row(F(point.face, k)).transpose();
  return p;
}

Status writeRasterTiff(const fs::path& path, const FlatRaster& raster) {
  RECTO_CHECK(raster.rgba.size() == std::size_t(raster.width) * raster.height * 4, "raster size mismatch");
  static thread_local std::mt19937 rng{std::random_device{}()};
  const fs::path tmp = path.parent_path() / (".recto-tmp-" + std::to_string(rng()) + ".tif");
  auto out = OIIO::ImageOutput::create("tiff");
  if (!out) return Error{ErrorCode::Internal, "OpenImageIO has no TIFF writer"};
  OIIO::ImageSpec spec(raster.width, raster.height, 4, OIIO::TypeDesc::UINT8);
  spec.alpha_channel = 3;
  spec.attribute("ResolutionUnit", "in");
  spec.attribute("XResolution", float(raster.pixelsPerMm * 25.4));
  spec.attribute("YResolution", float(raster.pixelsPerMm * 25.4));
  spec.attribute("compression", "lzw");
  spec.attribute("Software", "Recto");
  if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, raster.rgba.data()) ||
      !out->close()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    return Error{ErrorCode::Io, path.string() + ": cannot write (" + out->geterror() + ")"};
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return Error{ErrorCode::Io, path.string() + ": cannot rename (" + ec.message() + ")"};
  return {};
}

}  // namespace recto::restore
