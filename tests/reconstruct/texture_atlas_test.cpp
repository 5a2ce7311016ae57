// Texturing against an analytic truth: photographs of a flat sheet with a known colour pattern
// are rendered exactly (ray–plane intersection per pixel); the atlas must reproduce the
// pattern at every triangle point it covers.
#include "recto/reconstruct/texture_atlas.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plane_scene.h"
#include "recto/capture/image_thumbnail.h"
#include "recto/reconstruct/visibility.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {

Eigen::Vector3d pattern(double x, double y) {
  return {0.5 + 0.4 * std::sin(2 * M_PI * x / 20), 0.5 + 0.4 * std::sin(2 * M_PI * y / 15), 0.3 + 0.2 * std::sin(2 * M_PI * (x + y) / 40)};
}

// The photograph `camera` takes of the plane z = 0 painted with `pattern`.
capture::RgbImage photograph(const Camera& camera) {
  const auto& k = camera.intrinsics;
  capture::RgbImage image{k.width, k.height, std::vector<std::uint8_t>(std::size_t(k.width) * k.height * 3)};
  const Eigen::Matrix3d Rt = camera.R().transpose();
  const Eigen::Vector3d o = camera.centre();
  for (int j = 0; j < k.height; ++j) {
    for (int i = 0; i < k.width; ++i) {
      const Eigen::Vector3d d = Rt * Eigen::Vector3d((i + 0.5 - k.params[1]) / k.params[0], (j + 0.5 - k.params[2]) / k.params[0], 1);
      const double t = -o.z() / d.z();
      const Eigen::Vector3d p = o + t * d;
      const Eigen::Vector3d c = pattern(p.x(), p.y());
      for (int ch = 0; ch < 3; ++ch) image.pixels[(std::size_t(j) * k.width + i) * 3 + ch] = std::uint8_t(std::lround(255 * c(ch)));
    }
  }
  return image;
}

TEST(TextureAtlas, ReproducesTheSheetsPatternFromThreePhotographs) {
  recto::test::TempDir dir;
  const mesh::TriangleMesh sheet = test::planeGrid(16, 100.0);
  std::vector<Camera> cameras = {test::lookAt({50, 50, 300}, {50, 50, 0}, 1800, 900, 900, 1),
                                 test::lookAt({-20, 40, 280}, {50, 50, 0}, 1700, 900, 900, 2),
                                 test::lookAt({120, 70, 260}, {50, 50, 0}, 1600, 900, 900, 3)};
  for (const Camera& c : cameras) ASSERT_TRUE(capture::writeRgbImage(dir / c.imageName, photograph(c)).isOk());

  VisibilityOptions raw;
  raw.erode = false;  // the sheet's rim would otherwise have no camera
  auto vis = computeVisibility(sheet.V, sheet.F, sheet.N, cameras, raw, JobContext::none());
  ASSERT_TRUE(vis.isOk());
  auto views = selectViews(sheet.V, sheet.N, cameras, *vis, {});
  ASSERT_TRUE(views.isOk());
  TextureAtlasOptions options;
  options.maxTexelsPerMm = 4;
  auto atlas = buildTextureAtlas(sheet.V, sheet.F, cameras, dir.path(), *views, options, JobContext::none());
  ASSERT_TRUE(atlas.isOk()) << atlas.error().message;
  EXPECT_EQ(atlas->FTC.rows(), sheet.F.rows());
  EXPECT_NEAR(atlas->texelsPerMm, 4.0, 1e-9);
  EXPECT_GT(atlas->width * atlas->height, 100 * 100 * 16 / 2) << "about 4 texels per mm over 100 × 100 mm";

  // Sample each triangle at interior barycentric points and compare with the pattern.
  double sum = 0, worst = 0;
  int samples = 0;
  for (Eigen::Index f = 0; f < sheet.F.rows(); ++f) {
    for (const Eigen::Vector3d& b : {Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3), Eigen::Vector3d(0.6, 0.2, 0.2), Eigen::Vector3d(0.2, 0.2, 0.6)}) {
      Eigen::Vector2d uv = Eigen::Vector2d::Zero();
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        uv += b(k) * atlas->TC.row(atlas->FTC(f, k)).transpose();
        p += b(k) * sheet.V.row(sheet.F(f, k)).transpose();
      }
      const int x = int(uv.x() * atlas->width), y = int((1 - uv.y()) * atlas->height);
      const std::uint8_t* texel = &atlas->rgb[(std::size_t(y) * atlas->width + x) * 3];
      const Eigen::Vector3d truth = pattern(p.x(), p.y());
      for (int ch = 0; ch < 3; ++ch) {
        const double e = std::abs(texel[ch] / 255.0 - truth(ch));
        sum += e;
        worst = std::max(worst, e);
        ++samples;
      }
    }
  }
  // Texel centres sit up to half a texel (⅛ mm) from the sample point; the pattern's steepest
  // slope is 0.4·2π/15 per mm, so ≈ 0.02 is the expected worst case.
  EXPECT_LT(sum / samples, 0.01);
  EXPECT_LT(worst, 0.04);
}

TEST(TextureAtlas, MissingPhotographIsNamed) {
  recto::test::TempDir dir;
  const mesh::TriangleMesh sheet = test::planeGrid(2, 10.0);
  const std::vector<Camera> cameras = {test::lookAt({5, 5, 30}, {5, 5, 0}, 300, 100, 100, 1)};
  auto vis = computeVisibility(sheet.V, sheet.F, sheet.N, cameras, {}, JobContext::none());
  auto views = selectViews(sheet.V, sheet.N, cameras, *vis, {});
  auto atlas = buildTextureAtlas(sheet.V, sheet.F, cameras, dir.path(), *views, {}, JobContext::none());
  ASSERT_FALSE(atlas.isOk());
  EXPECT_NE(atlas.error().message.find("cam1.png"), std::string::npos) << atlas.error().message;
}

}  // namespace
}  // namespace recto::reconstruct
