#pragma once
// Small separable filters shared by the writing detectors (private to recto_restore).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "recto/core/statistics.h"


namespace recto::restore::detail {

// Sampled Gaussian (order 0) or its first derivative (order 1), radius 3σ.
inline std::vector<float> gaussianKernel(double sigma, int order) {
  const int radius = std::max(1, int(std::ceil(3.0 * sigma)));
  std::vector<float> k(std::size_t(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += std::exp(-0.5 * i * i / (sigma * sigma));
  for (int i = -radius; i <= radius; ++i) {
    const double g = std::exp(-0.5 * i * i / (sigma * sigma)) / sum;
    k[std::size_t(i + radius)] = float(order == 0 ? g : -i / (sigma * sigma) * g);
  }
  return k;
}

// Convolves rows (horizontal = true) or columns with a kernel, clamping at the borders.
inline std::vector<float> convolve1d(const std::vector<float>& in, int w, int h, const std::vector<float>& k,
                                     bool horizontal) {
  std::vector<float> out(in.size());
  const int r = int(k.size() / 2);
  if (horizontal) {
    for (int y = 0; y < h; ++y) {
      const float* row = &in[std::size_t(y) * w];
      float* o = &out[std::size_t(y) * w];
      for (int x = 0; x < w; ++x) {
        double s = 0;
        for (int i = -r; i <= r; ++i) s += k[std::size_t(i + r)] * row[std::clamp(x + i, 0, w - 1)];
        o[x] = float(s);
      }
    }
  } else {
    std::vector<double> acc(static_cast<std::size_t>(w));
    for (int y = 0; y < h; ++y) {
      std::fill(acc.begin(), acc.end(), 0.0);
      for (int i = -r; i <= r; ++i) {
        const float* row = &in[std::size_t(std::clamp(y + i, 0, h - 1)) * w];
        const double kv = k[std::size_t(i + r)];
        for (int x = 0; x < w; ++x) acc[std::size_t(x)] += kv * row[x];
      }
      for (int x = 0; x < w; ++x) out[std::size_t(y) * w + x] = float(acc[std::size_t(x)]);
    }
  }
  return out;
}

// Separable filter: along x with kernel kx, along y with ky.
inline std::vector<float> separable(const std::vector<float>& in, int w, int h, const std::vector<float>& kx,
                                    const std::vector<float>& ky) {
  return convolve1d(convolve1d(in, w, h, kx, true), w, h, ky, false);
}

// Otsu threshold of values in [0, 1] (256 bins), over the entries where mask != 0.
inline double otsuThreshold(const std::vector<float>& v, const std::vector<std::uint8_t>& mask) {
  std::vector<double> hist(256, 0.0);
  double n = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!mask.empty() && !mask[i]) continue;
    hist[std::size_t(std::clamp(int(v[i] * 255.0f + 0.5f), 0, 255))] += 1;
    n += 1;
  }
  if (n == 0) return 0.5;
  double total = 0;
  for (int i = 0; i < 256; ++i) total += i * hist[std::size_t(i)];
  double wB = 0, sumB = 0, best = -1, threshold = 128;
  for (int t = 0; t < 256; ++t) {
    wB += hist[std::size_t(t)];
    if (wB == 0) continue;
    const double wF = n - wB;
    if (wF == 0) break;
    sumB += t * hist[std::size_t(t)];
    const double mB = sumB / wB, mF = (total - sumB) / wF;
    const double between = wB * wF * (mB - mF) * (mB - mF);
    if (between > best) {
      best = between;
      threshold = t;
    }
  }
  return (threshold + 0.5) / 255.0;
}

// Median and quantile of a copy (0 for empty), shared with the other modules.
using ::recto::median;
using ::recto::quantile;

// Least-squares straight line y = at(x) through points added one by one (centred sums).
class LineFit {
 public:
  void add(double x, double y) {
    n_ += 1;
    const double dx = x - mx_;
    mx_ += dx / n_;
    my_ += (y - my_) / n_;
    sxx_ += dx * (x - mx_);
    sxy_ += dx * (y - my_);
  }
  [[nodiscard]] int count() const { return int(n_); }
  [[nodiscard]] double slope() const { return sxx_ > 0 ? sxy_ / sxx_ : 0.0; }
  [[nodiscard]] double at(double x) const { return my_ + slope() * (x - mx_); }

 private:
  double n_ = 0, mx_ = 0, my_ = 0, sxx_ = 0, sxy_ = 0;
};

// A 4-connected component of a binary image.
struct Component {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive pixel box
  int pixels = 0;
  bool touchesInvalid = false;  // next to a masked-out pixel (hole, border)
  [[nodiscard]] int width() const { return x1 - x0 + 1; }
  [[nodiscard]] int height() const { return y1 - y0 + 1; }
};

// Labels 4-connected components of `on` (w×h); labels has −1 for off pixels.
inline std::vector<Component> connectedComponents(const std::vector<std::uint8_t>& on, const std::vector<std::uint8_t>& mask,
                                                  int w, int h, std::vector<int>* labels) {
  std::vector<int> label(on.size(), -1);
  std::vector<Component> out;
  std::vector<int> stack;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t p = std::size_t(y) * w + x;
      if (!on[p] || label[p] >= 0) continue;
      const int id = int(out.size());
      Component c{x, y, x, y, 0, false};
      stack.assign(1, int(p));
      label[p] = id;
      while (!stack.empty()) {
        const int q = stack.back();
        stack.pop_back();
        const int qx = q % w, qy = q / w;
        c.x0 = std::min(c.x0, qx), c.x1 = std::max(c.x1, qx), c.y0 = std::min(c.y0, qy), c.y1 = std::max(c.y1, qy);
        ++c.pixels;
        const int nx[4] = {qx - 1, qx + 1, qx, qx}, ny[4] = {qy, qy, qy - 1, qy + 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) {
            c.touchesInvalid = true;
            continue;
          }
          const std::size_t n = std::size_t(ny[k]) * w + nx[k];
          if (!mask.empty() && !mask[n]) c.touchesInvalid = true;
          if (on[n] && label[n] < 0) {
            label[n] = id;
            stack.push_back(int(n));
          }
        }
      }
      out.push_back(c);
    }
  }
  if (labels) *labels = std::move(label);
  return out;
}

}  // namespace recto::restore::detail
