#include "recto/restore/text_image.h"

#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Dense>

#include "image_ops.h"
#include "recto/param/arap.h"
#include "recto/param/lscm.h"
#include "recto/restore/fill_holes.h"

namespace recto::restore {
namespace fs = std::filesystem;
using detail::gaussianKernel;
using detail::separable;

double GreyImage::sample(double x, double y) const {
  const double fx = x - 0.5, fy = y - 0.5;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const double ax = fx - x0, ay = fy - y0;
  const auto v = [&](int px, int py) { return valid(px, py) ? double(at(px, py)) : 1.0; };
  return (v(x0, y0) * (1 - ax) + v(x0 + 1, y0) * ax) * (1 - ay) + (v(x0, y0 + 1) * (1 - ax) + v(x0 + 1, y0 + 1) * ax) * ay;
}

Result<GreyImage> loadGreyImage(const fs::path& path) {
  OIIO::ImageBuf source(path.string());
  if (!source.read(0, 0, /*force=*/true, OIIO::TypeDesc::FLOAT)) {
    return Error{ErrorCode::BadInput, path.string() + ": cannot read image (" + source.geterror() + ")"};
  }
  const OIIO::ImageSpec& spec = source.spec();
  const int channels = spec.nchannels;
  std::vector<float> all(std::size_t(spec.width) * spec.height * channels);
  source.get_pixels(OIIO::ROI(0, spec.width, 0, spec.height, 0, 1, 0, channels), OIIO::TypeDesc::FLOAT, all.data());
  GreyImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.value.resize(std::size_t(spec.width) * spec.height);
  image.mask.assign(image.value.size(), 1);
  for (std::size_t p = 0; p < image.value.size(); ++p) {
    const float* px = &all[p * channels];
    image.value[p] = channels >= 3 ? 0.299f * px[0] + 0.587f * px[1] + 0.114f * px[2] : px[0];
  }
  return image;
}

GreyImage flattenBackground(const GreyImage& image, double sigmaPx) {
  const int w = image.width, h = image.height;
  std::vector<float> weighted(image.value.size()), weight(image.value.size());
  for (std::size_t p = 0; p < image.value.size(); ++p) {
    weight[p] = image.mask[p] ? 1.0f : 0.0f;
    weighted[p] = image.mask[p] ? image.value[p] : 0.0f;
  }
  // Blurring at a quarter of the resolution is as good for a background and 16× cheaper.
  const int f = std::max(1, int(sigmaPx / 6.0));
  const int sw = (w + f - 1) / f, sh = (h + f - 1) / f;
  std::vector<float> sv(std::size_t(sw) * sh, 0.0f), sm(std::size_t(sw) * sh, 0.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t s = std::size_t(y / f) * sw + x / f, p = std::size_t(y) * w + x;
      sv[s] += weighted[p];
      sm[s] += weight[p];
    }
  }
  const auto k = gaussianKernel(sigmaPx / f, 0);
  const auto bv = separable(sv, sw, sh, k, k), bm = separable(sm, sw, sh, k, k);
  GreyImage out = image;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t p = std::size_t(y) * w + x;
      if (!image.mask[p]) {
        out.value[p] = 1.0f;
        continue;
      }
      // Bilinear upsampling of the coarse background.
      const double gx = std::clamp((x + 0.5) / f - 0.5, 0.0, double(sw - 1));
      const double gy = std::clamp((y + 0.5) / f - 0.5, 0.0, double(sh - 1));
      const int x0 = int(gx), y0 = int(gy), x1 = std::min(x0 + 1, sw - 1), y1 = std::min(y0 + 1, sh - 1);
      const double ax = gx - x0, ay = gy - y0;
      const auto bg = [&](int cx, int cy) {
        const std::size_t s = std::size_t(cy) * sw + cx;
        return bm[s] > 1e-6f ? double(bv[s]) / bm[s] : 1.0;
      };
      const double b = (bg(x0, y0) * (1 - ax) + bg(x1, y0) * ax) * (1 - ay) + (bg(x0, y1) * (1 - ax) + bg(x1, y1) * ax) * ay;
      // The blurred mean sits below the paper because of the ink in it; lift it a little.
      out.value[p] = float(std::clamp(image.value[p] / std::max(1e-3, 1.05 * b), 0.0, 1.0));
    }
  }
  return out;
}

Status OrientationOptions::Check() const {
  if (!(stepDeg > 0 && stepDeg <= 10)) return Error{ErrorCode::BadInput, "orientation step must be in (0, 10] degrees"};
  if (!(tileSizePx >= 0) || !(periodPx >= 0)) return Error{ErrorCode::BadInput, "orientation tile size and period must not be negative"};
  return {};
}

namespace {

struct InkPoint {
  float x, y;
  int tile;
};

// Ink pixels (darker than the Otsu threshold), every `stride`-th pixel in x and y.
std::vector<InkPoint> inkPoints(const GreyImage& image, int stride, double tileSize, int* tiles) {
  const double t = detail::otsuThreshold(image.value, image.mask);
  const int tilesX = std::max(1, int(std::ceil(image.width / tileSize)));
  const int tilesY = std::max(1, int(std::ceil(image.height / tileSize)));
  *tiles = tilesX * tilesY;
  std::vector<InkPoint> out;
  for (int y = 0; y < image.height; y += stride) {
    for (int x = 0; x < image.width; x += stride) {
      if (!image.valid(x, y) || image.at(x, y) >= t) continue;
      out.push_back({float(x), float(y), int(y / tileSize) * tilesX + int(x / tileSize)});
    }
  }
  return out;
}

// Row profiles (1 px bins of r = p · n) of each tile at angle θ.
std::vector<std::vector<double>> tileProfiles(const std::vector<InkPoint>& ink, int tiles, double angle, double diag) {
  const double nx = -std::sin(angle), ny = std::cos(angle);
  const int bins = int(2 * diag) + 2;
  std::vector<std::vector<double>> profiles(static_cast<std::size_t>(tiles));
  for (const InkPoint& p : ink) {
    auto& prof = profiles[std::size_t(p.tile)];
    if (prof.empty()) prof.assign(std::size_t(bins), 0.0);
    const int b = int(p.x * nx + p.y * ny + diag);
    prof[std::size_t(std::clamp(b, 0, bins - 1))] += 1.0;
  }
  return profiles;
}

// Variance of a profile after removing its trend (moving average over `window` bins).
double highPassVariance(const std::vector<double>& prof, int window) {
  if (prof.empty()) return 0.0;
  const int n = int(prof.size());
  std::vector<double> prefix(std::size_t(n) + 1, 0.0);
  for (int i = 0; i < n; ++i) prefix[std::size_t(i) + 1] = prefix[std::size_t(i)] + prof[std::size_t(i)];
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - window), b = std::min(n, i + window + 1);
    const double d = prof[std::size_t(i)] - (prefix[std::size_t(b)] - prefix[std::size_t(a)]) / (b - a);
    sum += d * d;
  }
  return sum;
}

std::vector<double> smooth(const std::vector<double>& v, double sigma) {
  std::vector<float> f(v.begin(), v.end());
  const auto k = gaussianKernel(std::max(0.5, sigma), 0);
  const auto s = detail::convolve1d(f, int(f.size()), 1, k, true);
  return {s.begin(), s.end()};
}

// Lag (bins) of the strongest autocorrelation of a profile in [minLag, maxLag], 0 if none.
std::vector<double> autocorrelation(const std::vector<double>& prof, int maxLag) {
  std::vector<double> ac(std::size_t(maxLag) + 1, 0.0);
  if (prof.empty()) return ac;
  double mean = 0;
  int first = -1, last = -1;
  for (int i = 0; i < int(prof.size()); ++i) {
    if (prof[std::size_t(i)] > 0) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0) return ac;
  for (int i = first; i <= last; ++i) mean += prof[std::size_t(i)];
  mean /= (last - first + 1);
  for (int lag = 0; lag <= maxLag; ++lag) {
    double s = 0;
    for (int i = first; i + lag <= last; ++i) s += (prof[std::size_t(i)] - mean) * (prof[std::size_t(i + lag)] - mean);
    ac[std::size_t(lag)] = s;
  }
  return ac;
}

// The first clear autocorrelation maximum after its first minimum.
double pitchFromAutocorrelation(const std::vector<double>& ac, int minLag) {
  const int n = int(ac.size());
  int i = std::max(1, minLag);
  while (i + 1 < n && ac[std::size_t(i + 1)] <= ac[std::size_t(i)]) ++i;  // down to the first minimum
  int best = -1;
  for (int j = i; j < n; ++j) {
    if (best < 0 || ac[std::size_t(j)] > ac[std::size_t(best)]) best = j;
  }
  if (best <= 0 || ac[std::size_t(best)] <= 0) return 0.0;
  // A higher multiple can win on short profiles; prefer the smallest lag close to the best.
  for (int j = i; j < best; ++j) {
    if (j > 0 && j + 1 < n && ac[std::size_t(j)] >= ac[std::size_t(j - 1)] && ac[std::size_t(j)] >= ac[std::size_t(j + 1)] &&
        ac[std::size_t(j)] > 0.7 * ac[std::size_t(best)]) {
      best = j;
      break;
    }
  }
  // Parabolic refinement.
  if (best > 0 && best + 1 < n) {
    const double a = ac[std::size_t(best - 1)], b = ac[std::size_t(best)], c = ac[std::size_t(best + 1)];
    const double den = a - 2 * b + c;
    if (den < 0) return best + 0.5 * (a - c) / den;
  }
  return best;
}

}  // namespace

double textAxisAngle(const GreyImage& image, const OrientationOptions& options) {
  RECTO_CHECK(options.Check().isOk(), "bad orientation options");
  const double tileSize = options.tileSizePx > 0 ? options.tileSizePx : 600.0;
  const double period = options.periodPx > 0 ? options.periodPx : 40.0;
  const int stride = std::max(1, int(period / 40.0));
  int tiles = 0;
  const auto ink = inkPoints(image, stride, tileSize, &tiles);
  if (ink.empty()) return 0.0;
  const double diag = std::hypot(image.width, image.height);
  const auto score = [&](double angle) {
    double s = 0;
    for (const auto& prof : tileProfiles(ink, tiles, angle, diag)) s += highPassVariance(prof, int(period));
    return s;
  };
  double best = 0, bestScore = -1;
  for (double deg = -90.0; deg < 90.0; deg += options.stepDeg) {
    const double s = score(deg * std::numbers::pi / 180.0);
    if (s > bestScore) bestScore = s, best = deg;
  }
  for (double deg = best - options.stepDeg; deg <= best + options.stepDeg + 1e-9; deg += options.stepDeg / 5.0) {
    const double s = score(deg * std::numbers::pi / 180.0);
    if (s > bestScore) bestScore = s, best = deg;
  }
  return best * std::numbers::pi / 180.0;
}

bool textIsUpsideDown(const GreyImage& image, double angleRad, const OrientationOptions& options) {
  RECTO_CHECK(options.Check().isOk(), "bad orientation options");
  const double tileSize = options.tileSizePx > 0 ? options.tileSizePx : 600.0;
  const double period = options.periodPx > 0 ? options.periodPx : 40.0;
  int tiles = 0;
  const auto ink = inkPoints(image, std::max(1, int(period / 40.0)), tileSize, &tiles);
  const double diag = std::hypot(image.width, image.height);
  // The baseline is the sharper edge of a line (every letter stands on it, few descend), the
  // x-line the softer (ascenders rise above it): going down the page (+r) the ink drops more
  // steeply at the baseline than it rises at the x-line. (The skewness of the ink about each
  // line, tried first, turned two of nine synthetic sheets upside down.)
  double drop = 0, rise = 0;
  for (const auto& prof : tileProfiles(ink, tiles, angleRad, diag)) {
    if (prof.size() < 3) continue;
    const auto sm = smooth(prof, period / 20.0);
    for (std::size_t i = 1; i + 1 < sm.size(); ++i) {
      const double d = 0.5 * (sm[i + 1] - sm[i - 1]);
      (d < 0 ? drop : rise) += d * d;
    }
  }
  return rise > drop;
}

GreyImage rotateImage(const GreyImage& image, double angleRad, Eigen::Matrix<double, 2, 3>* rotation) {
  const double c = std::cos(angleRad), s = std::sin(angleRad);
  const double w = std::abs(c) * image.width + std::abs(s) * image.height;
  const double h = std::abs(s) * image.width + std::abs(c) * image.height;
  GreyImage out;
  out.width = int(std::ceil(w));
  out.height = int(std::ceil(h));
  out.value.assign(std::size_t(out.width) * out.height, 1.0f);
  out.mask.assign(out.value.size(), 0);
  // Output pixel q maps to input p = centre_in + R(θ) (q − centre_out): text along (c, s)
  // in the input becomes +x in the output.
  Eigen::Matrix<double, 2, 3> A;
  A << c, -s, 0, s, c, 0;
  const Eigen::Vector2d ci(image.width / 2.0, image.height / 2.0), co(out.width / 2.0, out.height / 2.0);
  A.col(2) = ci - A.leftCols<2>() * co;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const Eigen::Vector2d p = A.leftCols<2>() * Eigen::Vector2d(x + 0.5, y + 0.5) + A.col(2);
      const int px = int(std::floor(p.x())), py = int(std::floor(p.y()));
      if (!image.valid(px, py)) continue;
      const std::size_t q = std::size_t(y) * out.width + x;
      out.value[q] = float(image.sample(p.x(), p.y()));
      out.mask[q] = 1;
    }
  }
  if (rotation) *rotation = A;
  return out;
}

Result<WritingScale> estimateWritingScale(const GreyImage& image) {
  // Pitch: autocorrelation of the row profiles of ink on vertical strips (lines may curve).
  const double t = detail::otsuThreshold(image.value, image.mask);
  const int strip = std::max(64, image.width / 6);
  const int maxLag = std::max(16, image.height / 4);
  std::vector<double> ac(std::size_t(maxLag) + 1, 0.0);
  for (int x0 = 0; x0 < image.width; x0 += strip) {
    std::vector<double> prof(std::size_t(image.height), 0.0);
    for (int y = 0; y < image.height; ++y) {
      for (int x = x0; x < std::min(image.width, x0 + strip); ++x) {
        if (image.valid(x, y) && image.at(x, y) < t) prof[std::size_t(y)] += 1.0;
      }
    }
    const auto a = autocorrelation(prof, maxLag);
    for (int i = 0; i <= maxLag; ++i) ac[std::size_t(i)] += a[std::size_t(i)];
  }
  const double pitch = pitchFromAutocorrelation(ac, 3);
  if (!(pitch > 3)) return Error{ErrorCode::BadInput, "no regular lines of writing found in the image"};

  std::vector<std::uint8_t> on(image.value.size(), 0);
  for (std::size_t p = 0; p < on.size(); ++p) on[p] = image.mask[p] && image.value[p] < t;
  const auto comps = detail::connectedComponents(on, image.mask, image.width, image.height, nullptr);
  std::vector<double> heights;
  for (const auto& c : comps) {
    if (c.touchesInvalid) continue;
    if (c.height() < 0.15 * pitch || c.height() > 0.6 * pitch || c.width() < 0.08 * pitch || c.width() > 1.0 * pitch) continue;
    heights.push_back(c.height());
  }
  if (heights.size() < 5) return Error{ErrorCode::BadInput, "too few letters found to measure the x-height"};
  // The x-band letters are the commonest; the mode of the height histogram finds them even
  // where ascenders are frequent.
  const double med = detail::median(heights);
  std::vector<double> near;
  for (double hgt : heights) {
    if (hgt > 0.75 * med && hgt < 1.25 * med) near.push_back(hgt);
  }
  return WritingScale{pitch, detail::median(near)};
}

Status TextImageOptions::Check() const {
  if (!(pixelsPerMm > 0.5 && pixelsPerMm <= 50)) return Error{ErrorCode::BadInput, "text image resolution must be in (0.5, 50] px/mm"};
  if (!(backgroundSigmaMm > 0)) return Error{ErrorCode::BadInput, "background sigma must be positive"};
  return orientation.Check();
}

Eigen::MatrixX2d flatToSurfaceScale(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv) {
  Eigen::MatrixX2d scale(F.rows(), 2);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Eigen::Matrix<double, 3, 2> E;
    E.col(0) = (V.row(F(f, 1)) - V.row(F(f, 0))).transpose();
    E.col(1) = (V.row(F(f, 2)) - V.row(F(f, 0))).transpose();
    Eigen::Matrix2d D;
    D.col(0) = (uv.row(F(f, 1)) - uv.row(F(f, 0))).transpose();
    D.col(1) = (uv.row(F(f, 2)) - uv.row(F(f, 0))).transpose();
    if (std::abs(D.determinant()) < 1e-14) {
      scale.row(f) << 1.0, 1.0;
      continue;
    }
    const Eigen::Matrix<double, 3, 2> M = E * D.inverse();  // surface per flat
    scale(f, 0) = M.col(0).norm();
    scale(f, 1) = M.col(1).norm();
  }
  return scale;
}

std::optional<Eigen::Vector2d> TextImage::surfacePerPixel(const Eigen::Vector2d& pixel) const {
  const int x = int(std::floor(pixel.x())), y = int(std::floor(pixel.y()));
  if (x < 0 || y < 0 || x >= raster.width || y >= raster.height) return std::nullopt;
  const int f = raster.face[std::size_t(y) * raster.width + x];
  if (f < 0) return std::nullopt;
  return Eigen::Vector2d(surfaceScale.row(f).transpose() / raster.pixelsPerMm);
}

namespace {

GreyImage greyOf(const FlatRaster& raster, double backgroundSigmaPx) {
  GreyImage g;
  g.width = raster.width;
  g.height = raster.height;
  g.value.resize(std::size_t(g.width) * g.height);
  g.mask.resize(g.value.size());
  for (std::size_t p = 0; p < g.value.size(); ++p) {
    const std::uint8_t* px = &raster.rgba[p * 4];
    g.value[p] = float((0.299 * px[0] + 0.587 * px[1] + 0.114 * px[2]) / 255.0);
    g.mask[p] = px[3] > 0 ? 1 : 0;
  }
  return flattenBackground(g, backgroundSigmaPx);
}

// Turns a text image half round in place: uv → −uv, and every pixel array reversed (row-major,
// so reversal is the half turn), with the origin moved so pixel p' = (W, H) − p shows the same
// point. Exact, and cheaper than rendering again.
void turnHalfRound(TextImage& image) {
  FlatRaster& r = image.raster;
  image.uv = -image.uv;
  image.rotationRad += std::numbers::pi;
  r.originMm = -r.originMm - Eigen::Vector2d(r.width, r.height) / r.pixelsPerMm;
  for (std::size_t i = 0, j = r.rgba.size() / 4; i + 1 < j; ++i, --j) {
    std::swap_ranges(r.rgba.begin() + std::ptrdiff_t(4 * i), r.rgba.begin() + std::ptrdiff_t(4 * i + 4),
                     r.rgba.begin() + std::ptrdiff_t(4 * (j - 1)));
  }
  std::reverse(r.face.begin(), r.face.end());
  std::reverse(image.grey.value.begin(), image.grey.value.end());
  std::reverse(image.grey.mask.begin(), image.grey.mask.end());
}

}  // namespace

Result<TextImage> makeTextImage(const mesh::TriangleMesh& mesh, const TextureImage& texture,
                                const TextImageOptions& options, const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  // Burnt sheets have holes: any connected sheet with a boundary will do.
  param::LscmOptions lscmOptions;
  lscmOptions.topology = param::LscmTopology::ConnectedWithBoundary;
  auto flat = param::lscm(mesh.V, mesh.F, lscmOptions, context);
  if (!flat) return flat.error();
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "making the text image was stopped"};
  Eigen::MatrixX2d uv = flat->uv;
  if (options.flattening == TextImageFlattening::Arap) {
    // A fold or a deep crumple makes a conformal map fan the lines out by tens of degrees,
    // which no single rotation aligns; ARAP keeps them nearly straight. ARAP wants a disc:
    // the holes are closed for the solve (their faces are not rendered).
    auto filled = fillHoles(mesh.V, mesh.F);
    if (filled) {
      auto rigid = param::arap(mesh.V, *filled, param::ArapOptions{}, context);
      if (rigid) uv = rigid->uv;
      else if (rigid.error().code == ErrorCode::Cancelled) return rigid.error();
    }
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "making the text image was stopped"};
  }
  // The flat (u, v) is counter-clockwise with v up; rasters have v down, so mirror v to see the
  // front side as written.
  uv.col(1) *= -1.0;

  // The text's axis on a coarse render (4 px/mm is plenty to see lines ~10 mm apart); which
  // way up on the working render, where the letters' edges are sharp enough to tell (on a
  // reconstruction's softer texture the coarse render's cue is within 1-3 % of a tie).
  const double coarsePpm = std::min(options.pixelsPerMm, 4.0);
  FlatRasterOptions coarse;
  coarse.pixelsPerMm = coarsePpm;
  auto preview = renderFlatRaster(mesh, texture, uv, coarse);
  if (!preview) return preview.error();
  const GreyImage previewGrey = greyOf(*preview, options.backgroundSigmaMm * coarsePpm);
  const auto orientationAt = [&](double ppm) {
    OrientationOptions o = options.orientation;
    if (o.tileSizePx <= 0) o.tileSizePx = 80.0 * ppm;
    if (o.periodPx <= 0) o.periodPx = 8.0 * ppm;
    return o;
  };
  const double axis = textAxisAngle(previewGrey, orientationAt(coarsePpm));
  context.progress(0.3, "text orientation");
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "making the text image was stopped"};

  // Text along (cos θ, sin θ) in the raster (same axes as uv) → rotate uv by −θ.
  TextImage out;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(-axis).toRotationMatrix();
  out.uv = (uv * R.transpose()).eval();
  out.rotationRad = axis;
  FlatRasterOptions fine;
  fine.pixelsPerMm = options.pixelsPerMm;
  fine.keepFaceMap = true;
  fine.marginPixels = 8;
  auto raster = renderFlatRaster(mesh, texture, out.uv, fine);
  if (!raster) return raster.error();
  out.raster = std::move(*raster);
  out.grey = greyOf(out.raster, options.backgroundSigmaMm * options.pixelsPerMm);
  if (textIsUpsideDown(out.grey, 0.0, orientationAt(options.pixelsPerMm))) turnHalfRound(out);
  out.surfaceScale = flatToSurfaceScale(mesh.V, mesh.F, out.uv);
  context.progress(1.0, "text image");
  return out;
}

}  // namespace recto::restore
