// Colour normalisation: uneven parchment becomes uniform, ink and fine texture stay.
#include "recto/restore/colour_normalise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace recto::restore {
namespace {

/// A 120 × 90 mm raster at 4 px/mm: parchment (230, 210, 170) with ±6 grey levels of fine
/// texture, lit by a smooth gradient from 55 % to 100 %, ink dots every 10 mm, a hole of
/// alpha 0 in the middle. `lit` false gives the same without the gradient.
FlatRaster parchment(bool lit, std::vector<char>* inkMask = nullptr) {
  FlatRaster r;
  r.pixelsPerMm = 4;
  r.width = 480;
  r.height = 360;
  r.rgba.assign(std::size_t(r.width) * r.height * 4, 0);
  if (inkMask) inkMask->assign(std::size_t(r.width) * r.height, 0);
  std::mt19937 random(5);
  std::uniform_int_distribution<int> grain(-6, 6);
  const double base[3] = {230, 210, 170};
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      std::uint8_t* p = &r.rgba[(std::size_t(y) * r.width + x) * 4];
      const double dx = x - 240.0, dy = y - 180.0;
      if (dx * dx + dy * dy < 30.0 * 30.0) continue;  // hole
      const double light = lit ? 0.55 + 0.45 * (double(x) / r.width) * (0.6 + 0.4 * double(y) / r.height) : 1.0;
      const bool ink = (x % 40) < 6 && (y % 40) < 6;
      if (inkMask && ink) (*inkMask)[std::size_t(y) * r.width + x] = 1;
      const int g = grain(random);
      for (int c = 0; c < 3; ++c) {
        const double v = ink ? 40.0 : base[c] + g;
        p[c] = std::uint8_t(std::clamp(v * light, 0.0, 255.0));
      }
      p[3] = 255;
    }
  }
  return r;
}

/// Spread (max − min) of the mean green value over 20 × 20 px blocks of parchment.
double blockSpread(const FlatRaster& r, const std::vector<char>& ink) {
  double lo = 1e9, hi = -1e9;
  for (int by = 0; by + 20 <= r.height; by += 20) {
    for (int bx = 0; bx + 20 <= r.width; bx += 20) {
      double sum = 0;
      int n = 0;
      for (int y = by; y < by + 20; ++y) {
        for (int x = bx; x < bx + 20; ++x) {
          const std::size_t i = std::size_t(y) * r.width + x;
          if (r.rgba[i * 4 + 3] == 0 || ink[i]) continue;
          sum += r.rgba[i * 4 + 1];
          ++n;
        }
      }
      if (n < 300) continue;
      lo = std::min(lo, sum / n);
      hi = std::max(hi, sum / n);
    }
  }
  return hi - lo;
}

TEST(ColourNormalise, UnevenParchmentBecomesUniformAndInkStays) {
  std::vector<char> ink;
  const FlatRaster lit = parchment(true, &ink);
  auto out = normaliseColour(lit);
  ASSERT_TRUE(out.isOk()) << out.error().message;
  const double before = blockSpread(lit, ink), after = blockSpread(*out, ink);
  EXPECT_GT(before, 60.0);
  EXPECT_LT(after, 8.0) << "before " << before;
  // Alpha and the hole untouched; ink still dark against the parchment.
  for (std::size_t i = 0; i < ink.size(); ++i) {
    ASSERT_EQ(out->rgba[i * 4 + 3], lit.rgba[i * 4 + 3]);
    if (lit.rgba[i * 4 + 3] == 0) {
      EXPECT_EQ(out->rgba[i * 4 + 1], 0);
    }
  }
  double inkSum = 0, paperSum = 0;
  int inkN = 0, paperN = 0;
  for (std::size_t i = 0; i < ink.size(); ++i) {
    if (out->rgba[i * 4 + 3] == 0) continue;
    (ink[i] ? inkSum : paperSum) += out->rgba[i * 4 + 1];
    (ink[i] ? inkN : paperN)++;
  }
  EXPECT_LT(inkSum / inkN, 0.4 * paperSum / paperN);
  // Fine texture stays: neighbouring-pixel differences keep most of their spread.
  const auto roughness = [&](const FlatRaster& r) {
    double s = 0;
    int n = 0;
    for (int y = 0; y < r.height; ++y) {
      for (int x = 0; x + 1 < r.width; ++x) {
        const std::size_t i = std::size_t(y) * r.width + x;
        if (r.rgba[i * 4 + 3] == 0 || r.rgba[(i + 1) * 4 + 3] == 0 || ink[i] || ink[i + 1]) continue;
        s += std::abs(double(r.rgba[i * 4 + 1]) - r.rgba[(i + 1) * 4 + 1]);
        ++n;
      }
    }
    return s / n;
  };
  const FlatRaster even = parchment(false);
  EXPECT_GT(roughness(*out), 0.7 * roughness(even));
}

TEST(ColourNormalise, UniformParchmentIsLeftAlmostAsItIs) {
  std::vector<char> ink;
  const FlatRaster even = parchment(false, &ink);
  auto out = normaliseColour(even);
  ASSERT_TRUE(out.isOk());
  double maxDiff = 0;
  for (std::size_t i = 0; i < ink.size(); ++i) {
    if (even.rgba[i * 4 + 3] == 0 || ink[i]) continue;
    for (int c = 0; c < 3; ++c) maxDiff = std::max(maxDiff, std::abs(double(out->rgba[i * 4 + c]) - even.rgba[i * 4 + c]));
  }
  EXPECT_LE(maxDiff, 6.0);
}

TEST(ColourNormalise, RejectsBadOptionsAndEmptyRasters) {
  ColourNormaliseOptions bad;
  bad.percentile = 1.5;
  EXPECT_FALSE(normaliseColour(parchment(false), bad).isOk());
  FlatRaster empty;
  empty.width = 10;
  empty.height = 10;
  empty.rgba.assign(400, 0);
  auto r = normaliseColour(empty);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.error().code, ErrorCode::BadInput);
}

}  // namespace
}  // namespace recto::restore
