#include "recto/synth/texture_atlas.h"

#include <algorithm>
#include <cmath>

#include "parallel.h"
#include "recto/synth/sheet_mesh.h"

namespace recto::synth {

using Eigen::Vector2d;

Status AtlasOptions::Check() const {
  if (texelsPerMm < 0) return Error{ErrorCode::BadInput, "atlas texels per mm must be >= 0"};
  if (maxSide < 64 || maxSide > 32768) return Error{ErrorCode::BadInput, "atlas side must be 64–32768 pixels"};
  if (!(gutterPx >= 0.5 && gutterPx <= 8)) return Error{ErrorCode::BadInput, "atlas gutter must be 0.5–8 pixels"};
  return {};
}

TextureAtlas makeTriangleAtlas(const mesh::TriangleMesh& sheet, const Page& page, const AtlasOptions& options) {
  RECTO_CHECK(options.Check().isOk(), "invalid AtlasOptions");
  const Eigen::VectorXd& fx = sheet.vertexScalars.at(kFlatX);
  const Eigen::VectorXd& fy = sheet.vertexScalars.at(kFlatY);
  const Eigen::Index nf = sheet.F.rows();
  RECTO_CHECK(nf > 0, "empty sheet");
  auto flatCorner = [&](Eigen::Index f, int k) { return Vector2d(fx(sheet.F(f, k)), fy(sheet.F(f, k))); };
  double meanArea = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Vector2d a = flatCorner(f, 0), b = flatCorner(f, 1), c = flatCorner(f, 2);
    meanArea += 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  meanArea /= double(nf);
  const double texels = options.texelsPerMm > 0 ? options.texelsPerMm : page.pixelsPerMm();
  const double m = options.gutterPx;
  // A right triangle with legs (c − 3m) holds as many texels as the mean face.
  int cell = std::max(8, int(std::ceil(std::sqrt(2 * meanArea * texels * texels) + 3 * m)));
  const Eigen::Index cells = (nf + 1) / 2;
  int perRow = int(std::ceil(std::sqrt(double(cells))));
  while (perRow * cell > options.maxSide && cell > 8) --cell;
  const int rows = int((cells + perRow - 1) / perRow);

  TextureAtlas atlas;
  atlas.width = perRow * cell;
  atlas.height = rows * cell;
  atlas.rgb.assign(std::size_t(atlas.width) * atlas.height * 3, 0);
  atlas.TC.resize(nf * 3, 2);
  atlas.FTC.resize(nf, 3);
  const double c = cell;
  const Vector2d lower[3] = {{m, m}, {c - 2 * m, m}, {m, c - 2 * m}};
  const Vector2d upper[3] = {{c - m, c - m}, {2 * m, c - m}, {c - m, 2 * m}};
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Index k = f / 2;
    const Vector2d origin(double((k % perRow) * cell), double((k / perRow) * cell));
    const Vector2d* tri = (f % 2 == 0) ? lower : upper;
    for (int j = 0; j < 3; ++j) {
      const Vector2d p = origin + tri[j];
      atlas.TC.row(f * 3 + j) << p.x() / atlas.width, 1.0 - p.y() / atlas.height;
      atlas.FTC(f, j) = int(f * 3 + j);
    }
  }
  // Resample: every texel of a cell takes the page colour at the flat position of its nearest
  // point in the cell's lower or upper triangle.
  detail::parallelFor(int(cells), options.threads, [&](int k) {
    const int ox = (k % perRow) * cell, oy = (k / perRow) * cell;
    for (int y = 0; y < cell; ++y) {
      for (int x = 0; x < cell; ++x) {
        const Vector2d q(x + 0.5, y + 0.5);
        const bool isLower = q.x() + q.y() < c;
        const Eigen::Index f = Eigen::Index(k) * 2 + (isLower ? 0 : 1);
        if (f >= nf) continue;
        const Vector2d* tri = isLower ? lower : upper;
        const Vector2d e1 = tri[1] - tri[0], e2 = tri[2] - tri[0], d = q - tri[0];
        const double det = e1.x() * e2.y() - e1.y() * e2.x();
        double b1 = (d.x() * e2.y() - d.y() * e2.x()) / det, b2 = (e1.x() * d.y() - e1.y() * d.x()) / det;
        b1 = std::clamp(b1, 0.0, 1.0);
        b2 = std::clamp(b2, 0.0, 1.0);
        if (b1 + b2 > 1) { const double s = b1 + b2; b1 /= s; b2 /= s; }
        const Vector2d flat = (1 - b1 - b2) * flatCorner(f, 0) + b1 * flatCorner(f, 1) + b2 * flatCorner(f, 2);
        const Eigen::Vector3d colour = page.sample(flat);
        std::uint8_t* o = &atlas.rgb[(std::size_t(oy + y) * atlas.width + std::size_t(ox + x)) * 3];
        for (int ch = 0; ch < 3; ++ch) o[ch] = std::uint8_t(std::lround(std::clamp(colour[ch], 0.0, 1.0) * 255));
      }
    }
  });
  return atlas;
}

}  // namespace recto::synth
