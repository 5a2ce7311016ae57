// Texturing against the synthetic truth: `recto-cli texture` on a synthetic folio's true mesh
// and cameras, sampled at each surface point's true flat page position, must correlate with the
// page itself (issue 5: NCC ≥ 0.8 over the text block) — sharp, registered, not ghosted.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <iostream>
#include <numeric>

#include "recto/capture/image_thumbnail.h"
#include "recto/mesh/mesh_io.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {
namespace fs = std::filesystem;

double luminance(const capture::RgbImage& image, double x, double y) {
  const int i = std::clamp(int(x), 0, image.width - 1), j = std::clamp(int(y), 0, image.height - 1);
  const std::uint8_t* p = &image.pixels[(std::size_t(j) * image.width + i) * 3];
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// NCC between the texture and the page over the text block, sampling the page at each surface
// point's true flat position plus (shiftX, shiftY) mm.
struct TextureComparison {
  double photoDpi = 0;
  std::function<double(double, double)> ncc;
};

// Synthesises a crumpled folio with `images` photographs `width` px wide, textures its true mesh
// with recto-cli texture and prepares the comparison.
void textureSyntheticFolio(const fs::path& dir, int images, int width, int triangles, TextureComparison& out) {
  const fs::path set = dir / "folio";
  auto synth = recto::test::runProcess(recto::test::rectoCli(),
                                       {"synth", "--preset", "crumpled", "--seed", "5", "--out", set.string(), "--images",
                                        std::to_string(images), "--width", std::to_string(width), "--triangles",
                                        std::to_string(triangles)});
  ASSERT_EQ(synth.exitCode, 0) << synth.err;
  auto texture = recto::test::runProcess(recto::test::rectoCli(),
                                         {"texture", "--mesh", (set / "truth" / "mesh.ply").string(), "--cameras",
                                          (set / "truth").string(), "--images", (set / "images").string(), "--out",
                                          (dir / "tex").string(), "--json"});
  ASSERT_EQ(texture.exitCode, 0) << texture.err;
  auto truthMesh = std::make_shared<mesh::TriangleMesh>(mesh::readPly(set / "truth" / "mesh.ply").value());
  auto textured = std::make_shared<mesh::TriangleMesh>(mesh::readObj(dir / "tex" / "texture" / "folio.obj").value());
  ASSERT_EQ(textured->F, truthMesh->F);
  auto atlas = std::make_shared<capture::RgbImage>(capture::readThumbnail(dir / "tex" / "texture" / "folio.png", 100000).value());
  const auto page = nlohmann::json::parse(recto::test::readFile(set / "truth" / "page.json"));
  // Compare like with like: the page brought down to the resolution the photographs really
  // sample it at (the truth's median DPI), which is all a texture made from them can hold.
  auto dpiTruth = mesh::readPly(set / "truth" / "dpi.ply");
  ASSERT_TRUE(dpiTruth.isOk());
  std::vector<double> dpis;
  for (double d : dpiTruth->vertexScalars.at("dpi")) {
    if (d > 0) dpis.push_back(d);
  }
  std::nth_element(dpis.begin(), dpis.begin() + long(dpis.size() / 2), dpis.end());
  out.photoDpi = dpis[dpis.size() / 2];
  const double pagePxPerMm = page["dpi"].get<double>() / 25.4;
  const int pageW = page["pixels"][0].get<int>(), pageH = page["pixels"][1].get<int>();
  const double factor = std::min(1.0, out.photoDpi / page["dpi"].get<double>());
  auto pageImage = std::make_shared<capture::RgbImage>(
      capture::readThumbnail(set / "truth" / "page.png", int(std::max(pageW, pageH) * factor)).value());
  const double pageScale = pageImage->width / (double(pageW) / pagePxPerMm);  // page pixels per mm now
  const std::array<double, 4> block = {page["text_block_mm"][0].get<double>(), page["text_block_mm"][1].get<double>(),
                                       page["text_block_mm"][2].get<double>(), page["text_block_mm"][3].get<double>()};
  out.ncc = [=](double shiftX, double shiftY) {
    const Eigen::VectorXd& fx = truthMesh->vertexScalars.at("flat_x");
    const Eigen::VectorXd& fy = truthMesh->vertexScalars.at("flat_y");
    std::vector<double> a, b;
    for (Eigen::Index f = 0; f < textured->F.rows(); ++f) {
      for (const Eigen::Vector3d& w : {Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3), Eigen::Vector3d(0.6, 0.2, 0.2),
                                       Eigen::Vector3d(0.2, 0.6, 0.2), Eigen::Vector3d(0.2, 0.2, 0.6)}) {
        double x = 0, y = 0, u = 0, v = 0;
        for (int k = 0; k < 3; ++k) {
          x += w(k) * fx(textured->F(f, k));
          y += w(k) * fy(textured->F(f, k));
          u += w(k) * textured->TC(textured->FTC(f, k), 0);
          v += w(k) * textured->TC(textured->FTC(f, k), 1);
        }
        if (x < block[0] || y < block[1] || x > block[2] || y > block[3]) continue;
        a.push_back(luminance(*atlas, u * atlas->width, (1 - v) * atlas->height));
        b.push_back(luminance(*pageImage, (x + shiftX) * pageScale, (y + shiftY) * pageScale));
      }
    }
    const double ma = std::accumulate(a.begin(), a.end(), 0.0) / double(a.size());
    const double mb = std::accumulate(b.begin(), b.end(), 0.0) / double(b.size());
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      sab += (a[i] - ma) * (b[i] - mb);
      saa += (a[i] - ma) * (a[i] - ma);
      sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
  };
}

TEST(TextureTruth, TextureIsRegisteredWithThePageAndNotGhosted) {
  // A quick set (12 photographs, 1200 px, about 80 DPI): lighting and the photographs' own blur
  // cap the correlation, so the test asks for a clear peak at the true position — half a
  // millimetre off (a fifth of the x-height) must correlate far worse.
  recto::test::TempDir dir;
  TextureComparison c;
  textureSyntheticFolio(dir.path(), 12, 1200, 12000, c);
  if (HasFatalFailure()) return;
  const double atTruth = c.ncc(0, 0);
  double worstShift = 0;
  for (auto [sx, sy] : {std::pair{0.5, 0.0}, {-0.5, 0.0}, {0.0, 0.5}, {0.0, -0.5}}) worstShift = std::max(worstShift, c.ncc(sx, sy));
  std::cout << "photographs " << c.photoDpi << " DPI: NCC " << atTruth << " at the true positions, at most " << worstShift
            << " half a millimetre off\n";
  EXPECT_GE(atTruth, 0.6);
  EXPECT_GT(atTruth, 1.2 * worstShift);
}

TEST(TextureTruth, DefaultSyntheticSetReachesTheIssueCorrelation) {
  // The issue's set: 24 photographs at 1600 px (runs with the "slow" label).
  if (!std::getenv("RECTO_SLOW_TESTS")) GTEST_SKIP() << "set RECTO_SLOW_TESTS=1 (ctest --preset slow) to run";
  recto::test::TempDir dir;
  TextureComparison c;
  textureSyntheticFolio(dir.path(), 24, 1600, 50000, c);
  if (HasFatalFailure()) return;
  const double atTruth = c.ncc(0, 0);
  std::cout << "photographs " << c.photoDpi << " DPI: NCC " << atTruth << "\n";
  EXPECT_GE(atTruth, 0.8);
}

}  // namespace
}  // namespace recto::reconstruct
