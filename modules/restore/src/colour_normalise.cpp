#include "recto/restore/colour_normalise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace recto::restore {

Status ColourNormaliseOptions::Check() const {
  if (!(radiusMm > 0) || !std::isfinite(radiusMm)) return Error{ErrorCode::BadInput, "the disk radius must be positive"};
  if (!(gridStepMm > 0) || !std::isfinite(gridStepMm)) return Error{ErrorCode::BadInput, "the grid step must be positive"};
  if (!(percentile > 0 && percentile < 1)) return Error{ErrorCode::BadInput, "the percentile must be in (0, 1)"};
  if (maxSamplesPerDisk < 1 || minSamplesPerDisk < 1) return Error{ErrorCode::BadInput, "sample counts must be positive"};
  return {};
}

Result<FlatRaster> normaliseColour(const FlatRaster& raster, const ColourNormaliseOptions& options, const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  const int W = raster.width, H = raster.height;
  if (W <= 0 || H <= 0 || raster.rgba.size() != std::size_t(W) * std::size_t(H) * 4) {
    return Error{ErrorCode::BadInput, "the raster is empty or its pixel buffer has the wrong size"};
  }
  const double ppm = raster.pixelsPerMm;
  const double stepPx = std::max(1.0, options.gridStepMm * ppm);
  const double radiusPx = std::max(1.0, options.radiusMm * ppm);
  const int gw = int(std::ceil(W / stepPx)) + 1, gh = int(std::ceil(H / stepPx)) + 1;
  // Subsample the disk on a regular lattice so each node reads at most ~maxSamplesPerDisk pixels.
  const double diskPixels = M_PI * radiusPx * radiusPx;
  const int stride = std::max(1, int(std::ceil(std::sqrt(diskPixels / options.maxSamplesPerDisk))));
  std::vector<std::array<float, 3>> node(std::size_t(gw) * std::size_t(gh));
  std::vector<char> filled(node.size(), 0);
  std::array<std::vector<std::uint8_t>, 3> samples;
  for (int gy = 0; gy < gh; ++gy) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "stopped"};
    context.progress(0.8 * gy / std::max(1, gh), "parchment colour field");
    for (int gx = 0; gx < gw; ++gx) {
      const double cx = gx * stepPx, cy = gy * stepPx;
      for (auto& s : samples) s.clear();
      const int y0 = std::max(0, int(std::floor(cy - radiusPx))), y1 = std::min(H - 1, int(std::ceil(cy + radiusPx)));
      const int x0 = std::max(0, int(std::floor(cx - radiusPx))), x1 = std::min(W - 1, int(std::ceil(cx + radiusPx)));
      for (int y = y0 - y0 % stride; y <= y1; y += stride) {
        if (y < y0) continue;
        for (int x = x0 - x0 % stride; x <= x1; x += stride) {
          if (x < x0) continue;
          const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
          if (dx * dx + dy * dy > radiusPx * radiusPx) continue;
          const std::uint8_t* p = &raster.rgba[(std::size_t(y) * std::size_t(W) + std::size_t(x)) * 4];
          if (p[3] == 0) continue;
          for (int c = 0; c < 3; ++c) samples[std::size_t(c)].push_back(p[c]);
        }
      }
      if (int(samples[0].size()) < options.minSamplesPerDisk) continue;
      auto& value = node[std::size_t(gy) * std::size_t(gw) + std::size_t(gx)];
      for (int c = 0; c < 3; ++c) {
        auto& s = samples[std::size_t(c)];
        const auto k = std::size_t(std::min<double>(double(s.size() - 1), std::floor(options.percentile * double(s.size()))));
        std::nth_element(s.begin(), s.begin() + std::ptrdiff_t(k), s.end());
        value[std::size_t(c)] = std::max(1.0f, float(s[k]));
      }
      filled[std::size_t(gy) * std::size_t(gw) + std::size_t(gx)] = 1;
    }
  }
  std::array<std::vector<float>, 3> filledValues;
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!filled[i]) continue;
    for (int c = 0; c < 3; ++c) filledValues[std::size_t(c)].push_back(node[i][std::size_t(c)]);
  }
  if (filledValues[0].empty()) return Error{ErrorCode::BadInput, "the raster has too few sheet pixels to normalise"};
  std::array<float, 3> target{};
  for (int c = 0; c < 3; ++c) {
    auto& v = filledValues[std::size_t(c)];
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    target[std::size_t(c)] = v[v.size() / 2];
  }
  // Empty nodes (outside the sheet, in holes) take the mean of their filled neighbours, ring by
  // ring, so the interpolation near the border only sees parchment values.
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<char> next = filled;
    for (int gy = 0; gy < gh; ++gy) {
      for (int gx = 0; gx < gw; ++gx) {
        const std::size_t i = std::size_t(gy) * std::size_t(gw) + std::size_t(gx);
        if (filled[i]) continue;
        std::array<float, 3> sum{};
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = gx + dx, y = gy + dy;
            if (x < 0 || y < 0 || x >= gw || y >= gh) continue;
            const std::size_t j = std::size_t(y) * std::size_t(gw) + std::size_t(x);
            if (!filled[j]) continue;
            for (int c = 0; c < 3; ++c) sum[std::size_t(c)] += node[j][std::size_t(c)];
            ++n;
          }
        }
        if (n == 0) continue;
        for (int c = 0; c < 3; ++c) node[i][std::size_t(c)] = sum[std::size_t(c)] / float(n);
        next[i] = 1;
        changed = true;
      }
    }
    filled.swap(next);
  }
  FlatRaster out = raster;
  out.face.clear();
  for (int y = 0; y < H; ++y) {
    if (y % 64 == 0) {
      if (context.stopRequested()) return Error{ErrorCode::Cancelled, "stopped"};
      context.progress(0.8 + 0.2 * y / H, "normalising colour");
    }
    const double fy = std::clamp((y + 0.5) / stepPx, 0.0, double(gh - 1));
    const int iy = std::min(gh - 2, int(fy));
    const double ty = gh > 1 ? fy - iy : 0.0;
    for (int x = 0; x < W; ++x) {
      std::uint8_t* p = &out.rgba[(std::size_t(y) * std::size_t(W) + std::size_t(x)) * 4];
      if (p[3] == 0) continue;
      const double fx = std::clamp((x + 0.5) / stepPx, 0.0, double(gw - 1));
      const int ix = std::min(gw - 2, int(fx));
      const double tx = gw > 1 ? fx - ix : 0.0;
      const auto at = [&](int xx, int yy, int c) {
        return double(node[std::size_t(std::clamp(yy, 0, gh - 1)) * std::size_t(gw) + std::size_t(std::clamp(xx, 0, gw - 1))][std::size_t(c)]);
      };
      for (int c = 0; c < 3; ++c) {
        const double f = (1 - ty) * ((1 - tx) * at(ix, iy, c) + tx * at(ix + 1, iy, c)) +
                         ty * ((1 - tx) * at(ix, iy + 1, c) + tx * at(ix + 1, iy + 1, c));
        const double v = p[c] * double(target[std::size_t(c)]) / std::max(1.0, f);
        p[c] = std::uint8_t(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
  return out;
}

}  // namespace recto::restore
