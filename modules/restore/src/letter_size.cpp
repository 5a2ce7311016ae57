#include "recto/restore/letter_size.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include <nlohmann/json.hpp>

#include "image_ops.h"

namespace recto::restore {
namespace fs = std::filesystem;
using nlohmann::json;

Status saveLetterTemplate(const fs::path& pngPath, const LetterTemplate& letter) {
  RECTO_CHECK(letter.width > 0 && letter.height > 0 && letter.ink.size() == std::size_t(letter.width) * letter.height,
              "letter template is empty or inconsistent");
  std::vector<std::uint8_t> pixels(letter.ink.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    pixels[i] = std::uint8_t(std::lround(255.0 * (1.0 - std::clamp(double(letter.ink[i]), 0.0, 1.0))));
  }
  auto out = OIIO::ImageOutput::create("png");
  if (!out) return Error{ErrorCode::Internal, "OpenImageIO has no PNG writer"};
  OIIO::ImageSpec spec(letter.width, letter.height, 1, OIIO::TypeDesc::UINT8);
  if (!out->open(pngPath.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !out->close()) {
    return Error{ErrorCode::Io, pngPath.string() + ": cannot write (" + out->geterror() + ")"};
  }
  json j = {{"format", "recto-letter-template/1"}, {"name", letter.name},       {"image", pngPath.filename().string()},
            {"width_mm", letter.widthMm},         {"x_height_mm", letter.xHeightMm}, {"margin", letter.margin},
            {"source", letter.source},           {"members", letter.members}};
  fs::path jsonPath = pngPath;
  jsonPath.replace_extension(".json");
  std::ofstream f(jsonPath);
  f << j.dump(2) << "\n";
  f.close();
  if (!f) return Error{ErrorCode::Io, jsonPath.string() + ": cannot write"};
  return {};
}

Result<LetterTemplate> loadLetterTemplate(const fs::path& pngPath) {
  fs::path jsonPath = pngPath;
  jsonPath.replace_extension(".json");
  std::ifstream f(jsonPath);
  if (!f) return Error{ErrorCode::BadInput, jsonPath.string() + ": cannot read the template description"};
  LetterTemplate letter;
  try {
    const json j = json::parse(f);
    if (j.value("format", "") != "recto-letter-template/1") {
      return Error{ErrorCode::BadInput, jsonPath.string() + ": not a recto-letter-template/1 file"};
    }
    letter.name = j.at("name").get<std::string>();
    letter.widthMm = j.at("width_mm").get<double>();
    letter.xHeightMm = j.at("x_height_mm").get<double>();
    letter.margin = j.at("margin").get<double>();
    letter.source = j.value("source", "");
    letter.members = j.value("members", 0);
  } catch (const json::exception& e) {
    return Error{ErrorCode::BadInput, jsonPath.string() + ": " + e.what()};
  }
  if (!(letter.widthMm > 0) || !(letter.xHeightMm > 0) || !(letter.margin >= 0 && letter.margin < 1)) {
    return Error{ErrorCode::BadInput, jsonPath.string() + ": template sizes must be positive"};
  }
  OIIO::ImageBuf image(pngPath.string());
  if (!image.read(0, 0, true, OIIO::TypeDesc::UINT8)) {
    return Error{ErrorCode::BadInput, pngPath.string() + ": cannot read template image (" + image.geterror() + ")"};
  }
  const auto& spec = image.spec();
  std::vector<std::uint8_t> px(std::size_t(spec.width) * spec.height);
  image.get_pixels(OIIO::ROI(0, spec.width, 0, spec.height, 0, 1, 0, 1), OIIO::TypeDesc::UINT8, px.data());
  letter.width = spec.width;
  letter.height = spec.height;
  letter.ink.resize(px.size());
  for (std::size_t i = 0; i < px.size(); ++i) letter.ink[i] = float(1.0 - px[i] / 255.0);
  return letter;
}

Status LetterSizeOptions::Check() const {
  if (templateHeight < 8 || templateHeight > 256) return Error{ErrorCode::BadInput, "template height must be 8–256 pixels"};
  if (clusters < 1) return Error{ErrorCode::BadInput, "at least one letter cluster is needed"};
  if (!(minNcc > -1 && minNcc < 1)) return Error{ErrorCode::BadInput, "minimum NCC must be in (−1, 1)"};
  if (!(scaleSearch > 0 && scaleSearch < 0.8)) return Error{ErrorCode::BadInput, "scale search must be in (0, 0.8)"};
  if (!(maxNeighbourDeviation > 0) || !(neighbourRadius > 0)) {
    return Error{ErrorCode::BadInput, "the neighbour deviation and radius must be positive"};
  }
  return {};
}

namespace {

// A glyph-sized ink component with its size on the surface.
struct Glyph {
  detail::Component box;
  Eigen::Vector2d centre;       // box centre, pixels
  Eigen::Vector2d perPixel;     // surface mm per pixel along x, y
  double widthMm = 0, heightMm = 0;
};

std::vector<Glyph> glyphs(const TextImage& image, const WritingScale& scale) {
  const GreyImage& g = image.grey;
  const double t = detail::otsuThreshold(g.value, g.mask);
  std::vector<std::uint8_t> on(g.value.size());
  for (std::size_t p = 0; p < on.size(); ++p) on[p] = g.mask[p] && g.value[p] < t;
  const auto comps = detail::connectedComponents(on, g.mask, g.width, g.height, nullptr);
  const double xh = scale.xHeightPx;
  std::vector<Glyph> out;
  for (const auto& c : comps) {
    if (c.touchesInvalid || c.height() < 0.5 * xh || c.height() > 1.8 * xh || c.width() < 0.3 * xh || c.width() > 2.5 * xh) continue;
    Glyph gl;
    gl.box = c;
    gl.centre = Eigen::Vector2d(0.5 * (c.x0 + c.x1 + 1), 0.5 * (c.y0 + c.y1 + 1));
    const auto spp = image.surfacePerPixel(gl.centre);
    if (!spp) continue;
    gl.perPixel = *spp;
    gl.widthMm = c.width() * spp->x();
    gl.heightMm = c.height() * spp->y();
    out.push_back(gl);
  }
  return out;
}

double inkAt(const GreyImage& g, double x, double y) { return 1.0 - g.sample(x, y); }

// Ink over a glyph box (plus margin), resampled to w × h.
std::vector<float> resampleBox(const GreyImage& g, const Glyph& gl, int w, int h, double margin) {
  std::vector<float> out(std::size_t(w) * h);
  const double bw = gl.box.width(), bh = gl.box.height();
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const double u = (i + 0.5) / w * (1 + 2 * margin) - margin, v = (j + 0.5) / h * (1 + 2 * margin) - margin;
      out[std::size_t(j) * w + i] = float(inkAt(g, gl.box.x0 + u * bw, gl.box.y0 + v * bh));
    }
  }
  return out;
}

void normalise(std::vector<float>& v) {
  double mean = 0;
  for (float x : v) mean += x;
  mean /= double(v.size());
  double norm = 0;
  for (float& x : v) x = float(x - mean), norm += double(x) * x;
  norm = std::sqrt(std::max(norm, 1e-12));
  for (float& x : v) x = float(x / norm);
}

}  // namespace

Result<LetterTemplate> buildLetterTemplate(const TextImage& image, const WritingScale& scale, const LetterSizeOptions& options,
                                           const std::string& source) {
  if (auto s = options.Check(); !s) return s.error();
  const auto all = glyphs(image, scale);
  std::vector<double> heights;
  for (const auto& g : all) heights.push_back(g.heightMm);
  const double med = detail::median(heights);
  std::vector<double> near;
  for (double h : heights) {
    if (h > 0.75 * med && h < 1.25 * med) near.push_back(h);
  }
  const double h0 = detail::median(near);
  std::vector<const Glyph*> xband;
  for (const auto& g : all) {
    if (g.heightMm > 0.85 * h0 && g.heightMm < 1.15 * h0) xband.push_back(&g);
  }
  if (int(xband.size()) < 3 * options.clusters) {
    return Error{ErrorCode::BadInput, "too few isolated letters (" + std::to_string(xband.size()) + ") to cut a template"};
  }
  // Shape features: ink over the box at 16×16, zero-mean unit-norm, plus the surface aspect.
  constexpr int kFeature = 16;
  const int dims = kFeature * kFeature + 1;
  std::vector<std::vector<float>> feat;
  for (const Glyph* g : xband) {
    auto f = resampleBox(image.grey, *g, kFeature, kFeature, 0.0);
    normalise(f);
    f.push_back(float(0.5 * std::log(g->widthMm / g->heightMm)));
    feat.push_back(std::move(f));
  }
  const auto dist = [&](const std::vector<float>& a, const std::vector<float>& b) {
    double s = 0;
    for (int i = 0; i < dims; ++i) s += double(a[std::size_t(i)] - b[std::size_t(i)]) * (a[std::size_t(i)] - b[std::size_t(i)]);
    return s;
  };
  // k-means++ with a fixed seed (reproducible templates).
  std::mt19937 rng(12345);
  const int k = options.clusters;
  std::vector<std::vector<float>> centres{feat[rng() % feat.size()]};
  std::vector<double> d2(feat.size());
  while (int(centres.size()) < k) {
    double total = 0;
    for (std::size_t i = 0; i < feat.size(); ++i) {
      d2[i] = std::numeric_limits<double>::infinity();
      for (const auto& c : centres) d2[i] = std::min(d2[i], dist(feat[i], c));
      total += d2[i];
    }
    double r = std::uniform_real_distribution<double>(0, total)(rng);
    std::size_t pick = 0;
    while (pick + 1 < feat.size() && (r -= d2[pick]) > 0) ++pick;
    centres.push_back(feat[pick]);
  }
  std::vector<int> assign(feat.size(), 0);
  for (int iter = 0; iter < 20; ++iter) {
    for (std::size_t i = 0; i < feat.size(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c) {
        const double d = dist(feat[i], centres[std::size_t(c)]);
        if (d < best) best = d, assign[i] = c;
      }
    }
    for (int c = 0; c < k; ++c) {
      std::vector<float> sum(std::size_t(dims), 0.0f);
      int n = 0;
      for (std::size_t i = 0; i < feat.size(); ++i) {
        if (assign[i] != c) continue;
        ++n;
        for (int d = 0; d < dims; ++d) sum[std::size_t(d)] += feat[i][std::size_t(d)];
      }
      if (n > 0) {
        for (float& v : sum) v /= float(n);
        centres[std::size_t(c)] = sum;
      }
    }
  }
  std::vector<int> count(std::size_t(k), 0);
  for (int a : assign) ++count[std::size_t(a)];
  const int biggest = int(std::max_element(count.begin(), count.end()) - count.begin());

  LetterTemplate letter;
  letter.name = "auto-1";
  letter.source = source;
  std::vector<double> widths, hs;
  for (std::size_t i = 0; i < xband.size(); ++i) {
    if (assign[i] != biggest) continue;
    widths.push_back(xband[i]->widthMm);
    hs.push_back(xband[i]->heightMm);
  }
  letter.widthMm = detail::median(widths);
  letter.xHeightMm = detail::median(hs);
  letter.height = options.templateHeight;
  letter.width = std::max(8, int(std::lround(options.templateHeight * letter.widthMm / letter.xHeightMm)));
  letter.ink.assign(std::size_t(letter.width) * letter.height, 0.0f);
  for (std::size_t i = 0; i < xband.size(); ++i) {
    if (assign[i] != biggest) continue;
    const auto patch = resampleBox(image.grey, *xband[i], letter.width, letter.height, letter.margin);
    for (std::size_t p = 0; p < patch.size(); ++p) letter.ink[p] += patch[p];
    ++letter.members;
  }
  for (float& v : letter.ink) v /= float(letter.members);
  return letter;
}

namespace {

// Drops the detections whose scales stand out from their neighbours' (LetterSizeOptions).
std::vector<LetterDetection> withoutNeighbourOutliers(const std::vector<LetterDetection>& all, const WritingScale& scale,
                                                      const LetterSizeOptions& options) {
  const double radius = options.neighbourRadius * scale.linePitchPx;
  std::vector<LetterDetection> kept;
  std::vector<double> along, across;
  for (std::size_t i = 0; i < all.size(); ++i) {
    along.clear();
    across.clear();
    for (std::size_t j = 0; j < all.size(); ++j) {
      if (j == i || (all[j].centrePx - all[i].centrePx).norm() > radius) continue;
      along.push_back(std::log(all[j].along));
      across.push_back(std::log(all[j].across));
    }
    const bool judged = along.size() >= 5;
    if (judged && (std::abs(std::log(all[i].along) - detail::median(along)) > options.maxNeighbourDeviation ||
                   std::abs(std::log(all[i].across) - detail::median(across)) > options.maxNeighbourDeviation)) {
      continue;
    }
    kept.push_back(all[i]);
  }
  return kept;
}

}  // namespace

std::vector<LetterDetection> detectLetters(const TextImage& image, const WritingScale& scale, const LetterTemplate& letter,
                                           const LetterSizeOptions& options) {
  RECTO_CHECK(options.Check().isOk(), "bad letter size options");
  RECTO_CHECK(letter.width > 0 && letter.height > 0 && letter.xHeightMm > 0 && letter.widthMm > 0, "empty letter template");
  std::vector<float> t = letter.ink;
  normalise(t);
  const GreyImage& g = image.grey;
  std::vector<float> sample(t.size());
  const double m = letter.margin;
  std::vector<LetterDetection> out;
  for (const Glyph& gl : glyphs(image, scale)) {
    double sx = gl.widthMm / letter.widthMm, sy = gl.heightMm / letter.xHeightMm;
    if (sy < 0.6 || sy > 1.6 || sx < 0.5 || sx > 2.0) continue;
    Eigen::Vector2d c = gl.centre;
    // NCC of the template scaled by (ax, ay) on the surface, centred at q.
    const auto ncc = [&](double ax, double ay, const Eigen::Vector2d& q) {
      const double wPx = letter.widthMm * ax / gl.perPixel.x(), hPx = letter.xHeightMm * ay / gl.perPixel.y();
      double mean = 0;
      for (int j = 0; j < letter.height; ++j) {
        const double y = q.y() + ((j + 0.5) / letter.height * (1 + 2 * m) - m - 0.5) * hPx;
        for (int i = 0; i < letter.width; ++i) {
          const double x = q.x() + ((i + 0.5) / letter.width * (1 + 2 * m) - m - 0.5) * wPx;
          const float v = float(inkAt(g, x, y));
          sample[std::size_t(j) * letter.width + i] = v;
          mean += v;
        }
      }
      mean /= double(sample.size());
      double dot = 0, norm = 0;
      for (std::size_t p = 0; p < sample.size(); ++p) {
        const double d = sample[p] - mean;
        dot += d * t[p];
        norm += d * d;
      }
      return norm > 1e-12 ? dot / std::sqrt(norm) : 0.0;
    };
    double best = ncc(sx, sy, c);
    const double sx0 = sx, sy0 = sy;
    // Coordinate search, coarse to fine: x scale, y scale, then position.
    for (double stepFrac : {0.04, 0.015, 0.005}) {
      for (int round = 0; round < 2; ++round) {
        for (int axis = 0; axis < 4; ++axis) {
          const double stepPos = stepFrac * 25.0 * std::max(0.5, 0.1 * gl.box.height());
          for (int dir : {-1, 1}) {
            for (int s = 0; s < 12; ++s) {
              double ax = sx, ay = sy;
              Eigen::Vector2d q = c;
              if (axis == 0) ax = sx * (1 + dir * stepFrac);
              if (axis == 1) ay = sy * (1 + dir * stepFrac);
              if (axis == 2) q.x() += dir * stepPos;
              if (axis == 3) q.y() += dir * stepPos;
              if (std::abs(ax / sx0 - 1) > options.scaleSearch || std::abs(ay / sy0 - 1) > options.scaleSearch) break;
              const double v = ncc(ax, ay, q);
              if (v <= best) break;
              best = v, sx = ax, sy = ay, c = q;
            }
          }
        }
      }
    }
    if (best < options.minNcc) continue;
    out.push_back({c, sx, sy, sy * letter.xHeightMm, best});
  }
  return withoutNeighbourOutliers(out, scale, options);
}

}  // namespace recto::restore
