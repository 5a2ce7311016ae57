#include "recto/quality/heat_map.h"

#include <Eigen/Eigenvalues>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "recto/core/durable_file.h"

namespace recto::quality {
namespace {

double srgbFromLinear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

// CIE L*a*b* (D65) to sRGB in [0, 1].
Eigen::Vector3d srgbFromLab(double L, double a, double b) {
  const double fy = (L + 16) / 116, fx = fy + a / 500, fz = fy - b / 200;
  auto inverse = [](double t) { return t > 6.0 / 29 ? t * t * t : 3 * (6.0 / 29) * (6.0 / 29) * (t - 4.0 / 29); };
  const double X = 0.95047 * inverse(fx), Y = inverse(fy), Z = 1.08883 * inverse(fz);
  const double r = 3.2406 * X - 1.5372 * Y - 0.4986 * Z;
  const double g = -0.9689 * X + 1.8758 * Y + 0.0415 * Z;
  const double bl = 0.0557 * X - 0.2040 * Y + 1.0570 * Z;
  return {srgbFromLinear(r), srgbFromLinear(g), srgbFromLinear(bl)};
}

void fillRect(HeatMapImage& img, int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      std::copy(c.begin(), c.end(), img.rgb.begin() + (std::ptrdiff_t(y) * img.width + x) * 3);
    }
  }
}

}  // namespace

std::array<std::uint8_t, 3> colourMap(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  // Lightness rises linearly (perceptual order); hue turns from blue to yellow at moderate
  // chroma that stays inside the sRGB gamut.
  const double L = 18 + 76 * t;
  const double hue = (285.0 - 190.0 * t) * M_PI / 180.0;
  const double chroma = 38 + 22 * std::sin(M_PI * t);
  const Eigen::Vector3d rgb = srgbFromLab(L, chroma * std::cos(hue), chroma * std::sin(hue));
  return {std::uint8_t(std::lround(255 * rgb.x())), std::uint8_t(std::lround(255 * rgb.y())),
          std::uint8_t(std::lround(255 * rgb.z()))};
}

Status HeatMapOptions::Check() const {
  if (!(maximum > minimum)) return Error{ErrorCode::BadInput, "heat map scale needs maximum > minimum"};
  if (longSide < 64 || longSide > 20000) return Error{ErrorCode::BadInput, "heat map size must be 64–20000 px"};
  return {};
}

HeatMapImage renderHeatMap(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& N,
                           const Eigen::VectorXd& values, const HeatMapOptions& options) {
  RECTO_CHECK(options.Check().isOk(), "invalid HeatMapOptions");
  RECTO_CHECK(values.rows() == V.rows() && N.rows() == V.rows(), "one value and normal per vertex");
  // Best-fit plane: the two largest principal directions span the image, the view comes from
  // the side the normals face on average.
  const Eigen::RowVector3d mean = V.colwise().mean();
  const Eigen::MatrixX3d centred = V.rowwise() - mean;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred.transpose() * centred);
  Eigen::Vector3d u = pca.eigenvectors().col(2), w = pca.eigenvectors().col(0);
  if (w.dot(N.colwise().sum().transpose()) < 0) w = -w;
  const Eigen::Vector3d v = w.cross(u);  // right-handed: u right, v up, w towards the viewer
  Eigen::MatrixX3d P(V.rows(), 3);
  P.col(0) = centred * u;
  P.col(1) = centred * v;
  P.col(2) = centred * w;
  const double minX = P.col(0).minCoeff(), maxX = P.col(0).maxCoeff(), minY = P.col(1).minCoeff(), maxY = P.col(1).maxCoeff();
  const double scale = (options.longSide - 20) / std::max(maxX - minX, maxY - minY);
  const int mapW = int(std::ceil((maxX - minX) * scale)) + 20, mapH = int(std::ceil((maxY - minY) * scale)) + 20;
  const int legendH = 70;
  HeatMapImage img;
  img.width = std::max(mapW, 420);
  img.height = mapH + legendH;
  img.rgb.assign(std::size_t(img.width) * img.height * 3, 255);
  std::vector<double> depth(std::size_t(img.width) * mapH, -std::numeric_limits<double>::infinity());

  auto toPixel = [&](Eigen::Index i) {
    return Eigen::Vector2d(10 + (P(i, 0) - minX) * scale, 10 + (maxY - P(i, 1)) * scale);
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = toPixel(F(f, 0)), b = toPixel(F(f, 1)), c = toPixel(F(f, 2));
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) < 1e-12) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(img.width - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(mapH - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d q(x + 0.5, y + 0.5);
        const double l1 = ((c - b).x() * (q - b).y() - (c - b).y() * (q - b).x()) / area;
        const double l2 = ((a - c).x() * (q - c).y() - (a - c).y() * (q - c).x()) / area;
        const double l0 = 1 - l1 - l2;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double z = l1 * P(F(f, 0), 2) + l2 * P(F(f, 1), 2) + l0 * P(F(f, 2), 2);
        double& d = depth[std::size_t(y) * img.width + x];
        if (z <= d) continue;
        d = z;
        const double value = l1 * values(F(f, 0)) + l2 * values(F(f, 1)) + l0 * values(F(f, 2));
        const auto colour = std::isfinite(value)
                                ? colourMap((value - options.minimum) / (options.maximum - options.minimum))
                                : std::array<std::uint8_t, 3>{150, 150, 150};
        std::copy(colour.begin(), colour.end(), img.rgb.begin() + (std::ptrdiff_t(y) * img.width + x) * 3);
      }
    }
  }
  // Legend: the colour ramp with tick marks at the thresholds.
  const int rampX0 = 20, rampX1 = img.width - 20, rampY0 = mapH + 12, rampY1 = mapH + 32;
  for (int x = rampX0; x < rampX1; ++x) {
    fillRect(img, x, rampY0, x + 1, rampY1, colourMap(double(x - rampX0) / (rampX1 - rampX0 - 1)));
  }
  auto xOf = [&](double value) {
    return rampX0 + int(std::lround((value - options.minimum) / (options.maximum - options.minimum) * (rampX1 - rampX0)));
  };
  auto text = [](double value) {
    std::ostringstream out;
    out << value;
    return out.str();
  };
  img.labels.push_back({rampX0, rampY1 + 24, text(options.minimum)});
  for (double mark : options.marks) {
    const int x = xOf(mark);
    fillRect(img, x - 1, rampY0 - 6, x + 2, rampY1 + 6, {0, 0, 0});
    img.labels.push_back({x - 12, rampY1 + 24, text(mark)});
  }
  img.labels.push_back({rampX1 - 60, rampY1 + 24, text(options.maximum) + " " + options.unit});
  return img;
}

Status writeHeatMap(const std::filesystem::path& path, const HeatMapImage& image) {
  OIIO::ImageBuf buffer(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::UINT8));
  buffer.set_pixels(OIIO::ROI(0, image.width, 0, image.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, image.rgb.data());
  for (const auto& l : image.labels) {
    // A missing font only loses the labels; the ramp and its marks are drawn already.
    (void)OIIO::ImageBufAlgo::render_text(buffer, l.x, l.y, l.text, 15, "DejaVuSans", {0.1f, 0.1f, 0.1f});
  }
  (void)buffer.geterror();  // clear a font error, if any
  const std::filesystem::path tmp = path.parent_path() / (std::string(kTemporaryPrefix) + path.filename().string());
  if (!buffer.write(tmp.string(), OIIO::TypeDesc::UINT8, "png")) {
    return Error{ErrorCode::Io, "cannot write " + path.string() + ": " + buffer.geterror()};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Error{ErrorCode::Io, "cannot write " + path.string() + ": " + ec.message()};
  return {};
}

}  // namespace recto::quality
