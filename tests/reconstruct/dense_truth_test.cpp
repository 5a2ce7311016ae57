// Dense stereo against a synthetic folio's truth: run with the TRUE cameras on a small crumpled
// folio, the fused points must lie on the true sheet, with its normals, and cover what the
// cameras see of it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "dense_truth.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/dense_stereo.h"
#include "recto/synth/synthesize.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {

// Synthesises a crumpled folio (8 photographs 640 px wide, 20000 triangles), runs denseStereo
// with its true cameras at `maxImageSize` and evaluates the cloud against the true sheet.
void denseOnSyntheticFolio(const std::filesystem::path& dir, int maxImageSize, test::CloudAccuracy& a, double& voxel) {
  synth::SynthOptions synthOptions;
  synthOptions.preset = synth::Preset::Crumpled;
  synthOptions.seed = 3;
  synthOptions.images = 8;
  synthOptions.width = 640;
  synthOptions.triangles = 20000;
  synthOptions.dpi = 150;
  auto summary = synth::synthesizeFolio(synthOptions, dir / "folio");
  ASSERT_TRUE(summary.isOk()) << summary.error().message;
  auto model = readColmapModel(dir / "folio" / "truth");
  ASSERT_TRUE(model.isOk()) << model.error().message;
  auto truth = mesh::readPly(dir / "folio" / "truth" / "mesh.ply");
  ASSERT_TRUE(truth.isOk()) << truth.error().message;

  DenseOptions options;
  options.maxImageSize = maxImageSize;
  auto cloud = denseStereo(*model, dir / "folio" / "images", options);
  ASSERT_TRUE(cloud.isOk()) << cloud.error().message;
  a = test::evaluateCloud(*cloud, truth->V, truth->F, model->cameras, 1 + options.minConsistentViews);
  voxel = cloud->stats.voxelSize;
  std::cout << "at " << cloud->stats.stereoWidth << " px: " << cloud->points.rows() << " points (" << a.evaluated
            << " over the sheet), voxel " << voxel << " mm; distance median " << a.medianDistance << " mm, 95% "
            << a.p95Distance << " mm, within 1 mm " << a.within1mm << "; normals median " << a.medianNormalDeg
            << "°, within 15° " << a.normalsWithin15 << "; coverage " << a.coverage << " (of the sheet seen by two: "
            << a.coverageTwoViews << "); stereo " << cloud->stats.stereoSeconds << " s\n";
}

TEST(DenseTruth, CrumpledFolioLiesOnTheTrueSheet) {
  // Stereo at 400 px keeps the test quick; the close-ups then sample the sheet at about
  // 0.45 mm per pixel (the voxel, the median pixel footprint), the overviews at about 2 mm.
  recto::test::TempDir dir;
  test::CloudAccuracy a;
  double voxel = 0;
  denseOnSyntheticFolio(dir.path(), 400, a, voxel);
  if (HasFatalFailure()) return;
  EXPECT_GT(a.evaluated, 5000);
  // A PatchMatch plane fitted over a window and fused over three or more views lands within a
  // fraction of a pixel footprint of the surface: the median below 0.35 mm, under the 0.45 mm
  // median footprint.
  EXPECT_GT(voxel, 0.35);
  EXPECT_LT(a.medianDistance, 0.35);
  EXPECT_GE(a.within1mm, 0.9);
  EXPECT_GE(a.normalsWithin15, 0.85);
  EXPECT_GE(a.coverage, 0.8);
  EXPECT_GE(a.coverageTwoViews, 0.8);
}

TEST(DenseTruth, FullResolutionFolioLiesOnTheTrueSheet) {
  // The same folio at its full 640 px (a few minutes on two cores: "slow" label).
  if (!std::getenv("RECTO_SLOW_TESTS")) GTEST_SKIP() << "set RECTO_SLOW_TESTS=1 (ctest --preset slow) to run";
  recto::test::TempDir dir;
  test::CloudAccuracy a;
  double voxel = 0;
  denseOnSyntheticFolio(dir.path(), 800, a, voxel);
  if (HasFatalFailure()) return;
  EXPECT_GT(a.evaluated, 20000);
  EXPECT_LT(a.medianDistance, 0.3);
  EXPECT_GE(a.within1mm, 0.95);
  EXPECT_GE(a.normalsWithin15, 0.9);
  EXPECT_GE(a.coverage, 0.8);
  EXPECT_GE(a.coverageTwoViews, 0.75);
}

}  // namespace
}  // namespace recto::reconstruct
