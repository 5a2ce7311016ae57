// The flat raster against analytic textures: a linear ramp comes out as the ramp, a texture far
// finer than the raster comes out as its area average (not aliased), the face map and the
// alpha mask cover the sheet and nothing else.
#include "recto/restore/flat_raster.h"

#include <gtest/gtest.h>

#include <cmath>

namespace recto::restore {
namespace {

// A 10 mm square of two faces, texture coordinates over the whole image.
mesh::TriangleMesh square() {
  mesh::TriangleMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  m.TC.resize(4, 2);
  m.TC << 0, 0, 1, 0, 1, 1, 0, 1;
  m.FTC = m.F;
  m.texture = "t.png";
  return m;
}

TextureImage textureOf(int size, const auto& value) {
  TextureImage t;
  t.width = t.height = size;
  t.rgb.resize(std::size_t(size) * size * 3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      for (int c = 0; c < 3; ++c) t.rgb[(std::size_t(y) * size + x) * 3 + c] = std::uint8_t(value(x, y));
    }
  }
  return t;
}

// The flat map: the square itself (u = x, v = y).
Eigen::MatrixX2d flatOf(const mesh::TriangleMesh& m) { return m.V.leftCols(2); }

TEST(FlatRaster, ACoarseRampComesOutAsTheRamp) {
  // 20 texels across 10 mm, rendered at 10 px/mm: bilinear lookup of a linear ramp is exact.
  const auto m = square();
  const auto t = textureOf(20, [](int x, int) { return 10 * x + 5; });
  FlatRasterOptions o;
  o.pixelsPerMm = 10;
  o.marginPixels = 0;
  auto r = renderFlatRaster(m, t, flatOf(m), o);
  ASSERT_TRUE(r.isOk()) << r.error().message;
  ASSERT_EQ(r->width, 100);
  for (int y = 0; y < r->height; ++y) {
    for (int x = 0; x < r->width; ++x) {
      const std::uint8_t* p = &r->rgba[(std::size_t(y) * r->width + x) * 4];
      ASSERT_EQ(p[3], 255);
      // Texel i's centre is at (i + 0.5) / 2 mm; pixel x's at (x + 0.5) / 10 mm; clamped ends.
      const double texel = std::clamp((x + 0.5) / 10.0 * 2.0 - 0.5, 0.0, 19.0);
      EXPECT_NEAR(p[0], 10 * texel + 5, 0.51) << x << ", " << y;
    }
  }
}

TEST(FlatRaster, AFineTextureIsAveragedNotAliased) {
  // A one-texel checkerboard of 410 texels across 10 mm at 4 px/mm: 10.25 texels per pixel
  // (pixel centres fall anywhere between texel centres). Each pixel covers about 105 texels,
  // half black, half white: its value is their mean, about 127.5.
  const auto m = square();
  const auto t = textureOf(410, [](int x, int y) { return (x + y) % 2 == 0 ? 255 : 0; });
  FlatRasterOptions o;
  o.pixelsPerMm = 4;
  o.marginPixels = 2;
  auto r = renderFlatRaster(m, t, flatOf(m), o);
  ASSERT_TRUE(r.isOk()) << r.error().message;
  int inside = 0;
  for (int y = 0; y < r->height; ++y) {
    for (int x = 0; x < r->width; ++x) {
      const std::uint8_t* p = &r->rgba[(std::size_t(y) * r->width + x) * 4];
      const bool within = x >= 2 && x < 42 && y >= 2 && y < 42;
      EXPECT_EQ(p[3], within ? 255 : 0) << x << ", " << y;
      if (!within) continue;
      ++inside;
      // 8×8 bilinear samples of a checkerboard: within a few grey levels of the mean.
      EXPECT_NEAR(p[0], 127.5, 12) << x << ", " << y;
    }
  }
  EXPECT_EQ(inside, 40 * 40);
}

TEST(FlatRaster, RefusesWrongSizesAndHugeRasters) {
  const auto m = square();
  const auto t = textureOf(4, [](int, int) { return 0; });
  EXPECT_FALSE(renderFlatRaster(m, t, Eigen::MatrixX2d::Zero(3, 2)).isOk());
  FlatRasterOptions o;
  o.maxPixels = 100;
  EXPECT_FALSE(renderFlatRaster(m, t, flatOf(m), o).isOk());
  Eigen::MatrixX2d bad = flatOf(m);
  bad(1, 0) = std::nan("");
  EXPECT_FALSE(renderFlatRaster(m, t, bad).isOk());
}

}  // namespace
}  // namespace recto::restore
