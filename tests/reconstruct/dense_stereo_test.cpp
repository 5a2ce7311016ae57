// Dense stereo on analytic scenes: a randomly textured plane seen by four pinhole cameras must
// come back at the plane's depth with the plane's normal, up to a sheet's edge over velvet and
// under a plate that hides the floor from two of the cameras; neighbour views follow the documented
// baseline rule; bad input gives a clear Status.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>
#include <string>

#include "plane_scene.h"
#include "recto/capture/image_thumbnail.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/dense_stereo.h"
#include "recto/reconstruct/dense_views.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {
namespace fs = std::filesystem;

// Value noise on a 3 mm lattice, smoothly interpolated: texture at every scale a 1.5 mm
// pixel can resolve, with no repetition.
double planeTexture(double x, double y) {
  auto lattice = [](long i, long j) {
    std::uint64_t h = std::uint64_t(i) * 0x9E3779B97F4A7C15ull ^ (std::uint64_t(j) + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull;
    h ^= h >> 29;
    h *= 0x94D049BB133111EBull;
    h ^= h >> 32;
    return double(h % 1000) / 1000.0;
  };
  const double u = x / 3.0, v = y / 3.0;
  const long i = long(std::floor(u)), j = long(std::floor(v));
  auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  const double a = smooth(u - double(i)), b = smooth(v - double(j));
  const double top = lattice(i, j) + a * (lattice(i + 1, j) - lattice(i, j));
  const double bottom = lattice(i, j + 1) + a * (lattice(i + 1, j + 1) - lattice(i, j + 1));
  return 30 + 195 * (top + b * (bottom - top));
}

// Renders into `camera`'s image the grey level `shade(centre, ray)` of what each ray meets,
// 3×3 samples per pixel.
template <class Shade>
void renderScene(const Camera& camera, const fs::path& path, Shade shade) {
  const Intrinsics& k = camera.intrinsics;
  capture::RgbImage image;
  image.width = k.width;
  image.height = k.height;
  image.pixels.resize(std::size_t(k.width) * k.height * 3);
  const Eigen::Matrix3d Rt = camera.R().transpose();
  const Eigen::Vector3d c = camera.centre();
  for (int j = 0; j < k.height; ++j) {
    for (int i = 0; i < k.width; ++i) {
      double sum = 0;
      for (int sy = 0; sy < 3; ++sy) {
        for (int sx = 0; sx < 3; ++sx) {
          const double x = i + (sx + 0.5) / 3, y = j + (sy + 0.5) / 3;
          sum += shade(c, Rt * Eigen::Vector3d((x - k.params[1]) / k.params[0], (y - k.params[2]) / k.params[0], 1));
        }
      }
      const auto v = std::uint8_t(std::lround(sum / 9));
      for (int ch = 0; ch < 3; ++ch) image.pixels[(std::size_t(j) * k.width + i) * 3 + ch] = v;
    }
  }
  ASSERT_TRUE(capture::writeRgbImage(path, image).isOk());
}

// Renders the plane z = 0 (infinite, textured).
void renderPlane(const Camera& camera, const fs::path& path) {
  renderScene(camera, path, [](const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
    const Eigen::Vector3d p = c + (-c.z() / d.z()) * d;
    return planeTexture(p.x(), p.y());
  });
}

// Every camera's photograph of the plane z = 0, into `dir`.
void renderPlaneViews(const SparseModel& model, const fs::path& dir) {
  for (const Camera& c : model.cameras) {
    renderPlane(c, dir / c.imageName);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// Four cameras 600 mm above the plane, 8–12° apart, looking at the origin.
SparseModel planeModel() {
  SparseModel model;
  const std::vector<Eigen::Vector3d> centres = {{-60, -40, 600}, {70, -50, 590}, {-50, 70, 610}, {60, 60, 600}};
  for (std::size_t i = 0; i < centres.size(); ++i) {
    model.cameras.push_back(test::lookAt(centres[i], Eigen::Vector3d(0, 0, 0), 400, 320, 240, int(i) + 1));
  }
  return model;
}

TEST(DenseStereo, TexturedPlaneComesBackAtItsDepthAndNormal) {
  recto::test::TempDir dir;
  const SparseModel model = planeModel();
  renderPlaneViews(model, dir.path());
  if (HasFatalFailure()) return;
  DenseOptions options;
  options.neighbourViews = 3;
  auto cloud = denseStereo(model, dir.path(), options);
  ASSERT_TRUE(cloud.isOk()) << cloud.error().message;
  const Eigen::Index n = cloud->points.rows();
  // Each camera sees about 480 × 360 mm of the plane at 1.5 mm per pixel; the fused points,
  // one per voxel of that size, must cover most of what two cameras share.
  EXPECT_GT(n, 20000);
  ASSERT_GT(n, 0);
  std::vector<double> heights, angles, oneAgreeing;
  for (Eigen::Index i = 0; i < n; ++i) {
    heights.push_back(std::abs(cloud->points(i, 2)));
    angles.push_back(std::acos(std::clamp(cloud->normals(i, 2), -1.0, 1.0)) * 180 / std::numbers::pi);
    EXPECT_GE(cloud->views(i), 1 + options.minConsistentViewsWhereHidden);
    if (cloud->views(i) < 1 + options.minConsistentViews) oneAgreeing.push_back(heights.back());
  }
  // Nothing hides the plane: the points kept with one agreeing view (a source's wrong, nearer
  // depth "hid" them) are few, and on the plane as well: half within 1 mm, all within two
  // pixel footprints. Measured: 56 of 92k points, median 0.30 mm, the farthest 2.18 mm.
  std::sort(oneAgreeing.begin(), oneAgreeing.end());
  std::cout << oneAgreeing.size() << " points with one agreeing view";
  if (!oneAgreeing.empty()) {
    std::cout << ", |z| median " << oneAgreeing[oneAgreeing.size() / 2] << " mm, max " << oneAgreeing.back() << " mm";
  }
  std::cout << "\n";
  EXPECT_LT(double(oneAgreeing.size()), 0.05 * double(n));
  if (!oneAgreeing.empty()) {
    EXPECT_LT(oneAgreeing[oneAgreeing.size() / 2], 1.0);
    EXPECT_LT(oneAgreeing.back(), 3.0);
  }
  std::sort(heights.begin(), heights.end());
  std::sort(angles.begin(), angles.end());
  const double median = heights[heights.size() / 2], p95 = heights[heights.size() * 95 / 100];
  const double medianAngle = angles[angles.size() / 2];
  std::cout << n << " points; |z| median " << median << " mm, 95% " << p95 << " mm; normal median " << medianAngle
            << "°, voxel " << cloud->stats.voxelSize << " mm\n";
  // Pixel footprint 1.5 mm; a 1/10-pixel depth error at this baseline (about 10°) is about 1 mm
  // of depth, and fusion averages several views.
  EXPECT_LT(median, 0.3);
  EXPECT_LT(p95, 1.5);
  EXPECT_LT(medianAngle, 5.0);
}

// The plane faces the four cameras, so seeds facing their mean direction start near its
// normal. After one iteration, with little time to spread good planes, they leave the
// fused plane with more points and truer normals than uniformly random seeds do.
TEST(DenseStereo, SeedsFacingTheViewsStartThePlaneNearItsNormal) {
  recto::test::TempDir dir;
  const SparseModel model = planeModel();
  renderPlaneViews(model, dir.path());
  if (HasFatalFailure()) return;
  DenseOptions options;
  options.neighbourViews = 3;
  options.iterations = 1;
  auto summary = [&](double share) {
    options.viewFacingSeedShare = share;
    auto cloud = denseStereo(model, dir.path(), options);
    EXPECT_TRUE(cloud.isOk()) << cloud.error().message;
    std::vector<double> angles;
    if (!cloud) return std::pair<Eigen::Index, double>{0, 90.0};
    for (Eigen::Index i = 0; i < cloud->points.rows(); ++i) {
      if (std::abs(cloud->points(i, 2)) < 1.5) {
        angles.push_back(std::acos(std::clamp(std::abs(cloud->normals(i, 2)), 0.0, 1.0)) * 180 / std::numbers::pi);
      }
    }
    if (angles.empty()) return std::pair<Eigen::Index, double>{0, 90.0};
    std::nth_element(angles.begin(), angles.begin() + std::ptrdiff_t(angles.size() / 2), angles.end());
    return std::pair<Eigen::Index, double>{Eigen::Index(angles.size()), angles[angles.size() / 2]};
  };
  const auto [seededPoints, seededAngle] = summary(1.0);
  const auto [randomPoints, randomAngle] = summary(0.0);
  std::cout << "after one iteration: " << seededPoints << " points on the plane, normal median " << seededAngle
            << "° with seeds facing the views; " << randomPoints << ", " << randomAngle << "° with random seeds\n";
  // Measured: 5584 points, 6.6°, against 366 points, 19.7°.
  EXPECT_GT(double(seededPoints), 3.0 * double(randomPoints));
  EXPECT_LT(seededAngle, 10.0);  // with the facing direction reversed: 17.5°
  EXPECT_LT(seededAngle, randomAngle);
}

// A sheet's intact edge standing over black velvet: the textured half-plane x < 0 at
// z = kStep above a dark plane with faint noise (velvet, 5–25 grey levels). A window that
// straddles the edge holds velvet that the sheet's plane maps to the wrong place in the other
// views, and velvet pixels whose window holds the edge match at the sheet's plane. Weighted by
// grey level (bilateral), the velvet samples hardly count for a sheet pixel, nor the sheet's
// for a velvet pixel.
TEST(DenseStereo, SheetEdgeOverDarkVelvetKeepsItsDepthUpToTheEdge) {
  constexpr double kStep = 30;
  recto::test::TempDir dir;
  const SparseModel model = planeModel();
  for (const Camera& c : model.cameras) {
    renderScene(c, dir / c.imageName, [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
      const Eigen::Vector3d top = o + ((kStep - o.z()) / d.z()) * d;
      if (top.x() < 0) return planeTexture(top.x(), top.y());
      const Eigen::Vector3d floor = o + (-o.z() / d.z()) * d;
      if (floor.x() < 0) return 5.0;  // the floor under the sheet, in its shadow
      return 5 + (planeTexture(floor.x() + 1000, floor.y()) - 30) / 195 * 20;
    });
    if (HasFatalFailure()) return;
  }
  DenseOptions options;
  options.neighbourViews = 3;
  auto cloud = denseStereo(model, dir.path(), options);
  ASSERT_TRUE(cloud.isOk()) << cloud.error().message;
  // Points on the sheet (within 1 mm of its height) per 1.5 mm column along x, over the middle
  // 120 mm of y that every camera sees.
  constexpr double kColumn = 1.5;
  std::vector<int> onSheet(40, 0);
  int floating = 0;
  for (Eigen::Index i = 0; i < cloud->points.rows(); ++i) {
    const Eigen::Vector3d p = cloud->points.row(i).transpose();
    if (std::abs(p.y()) > 60 || std::abs(p.z() - kStep) > 1) continue;
    if (p.x() >= 0 && p.x() < 30) ++floating;
    if (p.x() < 0 && p.x() > -40 * kColumn) ++onSheet[std::size_t(-p.x() / kColumn)];
  }
  const double inside = std::accumulate(onSheet.begin() + 20, onSheet.end(), 0.0) / 20;
  std::cout << "points per column from the edge inwards:";
  for (int n : onSheet) std::cout << ' ' << n;
  std::cout << "; inside " << inside << "; over the velvet at the sheet's height " << floating << "\n";
  ASSERT_GT(inside, 30);
  // The sheet does not grow over the velvet: plain NCC put 59 points there per 88 of a column
  // inside (the sheet's edge, at its plane, matches well in a window that is mostly velvet).
  EXPECT_LT(floating, 0.25 * inside);
  // And it keeps its depth up to the edge: the four columns (6 mm, 4 pixels) along it hold at
  // least 60 % of the inside's density, the outermost at least half. Measured: the outermost
  // 0.53 with each source's cost capped (DenseOptions::sourceCostCap 0.6), 0.66 without; on the
  // crumpled folio the cap gave the sheet's true left edge more points (76 % of its first
  // millimetre against 72 %).
  EXPECT_GT(onSheet[0], 0.5 * inside) << "column 0";
  for (int c = 1; c < 4; ++c) EXPECT_GT(onSheet[std::size_t(c)], 0.6 * inside) << "column " << c;
}

// Under a fold's flap: an opaque textured plate over y ≥ 0 at half the cameras' height hides
// the floor's strip −65 < y < 45 from the two cameras at y ≈ 65 (their rays to it cross the
// plate), while the two at y ≈ −45 see it under the plate's edge. A pixel there has one source
// that agrees, and the others see the nearer plate: it is hidden from them, not wrong.
TEST(DenseStereo, FloorThatOnlyTwoViewsSeeUnderAPlateComesBack) {
  constexpr double kPlate = 300;
  recto::test::TempDir dir;
  SparseModel model = planeModel();
  for (const Camera& c : model.cameras) {
    renderScene(c, dir / c.imageName, [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
      const Eigen::Vector3d plate = o + ((kPlate - o.z()) / d.z()) * d;
      if (plate.y() >= 0) return planeTexture(plate.x() + 1000, plate.y());
      const Eigen::Vector3d floor = o + (-o.z() / d.z()) * d;
      return planeTexture(floor.x(), floor.y());
    });
    if (HasFatalFailure()) return;
  }
  // Sparse points on both surfaces set each view's depth range (the plate is at half the depth).
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) {
      SparsePoint p;
      p.id = std::int64_t(model.points.size()) + 1;
      p.position = j > 0 ? Eigen::Vector3d(30.0 * i, 30.0 * j, kPlate) : Eigen::Vector3d(30.0 * i, 30.0 * j, 0);
      model.points.push_back(p);
    }
  }
  // Floor points per mm² in the strip and where all four cameras see the floor (y < −65).
  auto floorDensity = [](const DenseCloud& cloud, double y0, double y1) {
    int n = 0;
    for (Eigen::Index i = 0; i < cloud.points.rows(); ++i) {
      const Eigen::Vector3d p = cloud.points.row(i).transpose();
      if (std::abs(p.x()) < 60 && p.y() > y0 && p.y() < y1 && std::abs(p.z()) < 1) ++n;
    }
    return n / (120 * (y1 - y0));
  };
  DenseOptions options;
  options.neighbourViews = 3;
  auto cloud = denseStereo(model, dir.path(), options);
  ASSERT_TRUE(cloud.isOk()) << cloud.error().message;
  const double open = floorDensity(*cloud, -120, -75), hidden = floorDensity(*cloud, -50, 30);
  // Nothing off the surfaces: points under the plate are on the floor, not between it and
  // the plate nor behind the floor (a depth too far, which the plate "hides" from the others).
  int between = 0, behind = 0;
  for (Eigen::Index i = 0; i < cloud->points.rows(); ++i) {
    const Eigen::Vector3d p = cloud->points.row(i).transpose();
    if (std::abs(p.x()) >= 60 || p.y() <= -50 || p.y() >= 30) continue;
    if (p.z() > 2 && p.z() < kPlate - 2) ++between;
    if (p.z() < -2) ++behind;
  }
  options.minConsistentViewsWhereHidden = options.minConsistentViews;
  auto strict = denseStereo(model, dir.path(), options);
  ASSERT_TRUE(strict.isOk()) << strict.error().message;
  const double strictHidden = floorDensity(*strict, -50, 30);
  std::cout << "floor points per mm²: open " << open << ", under the plate " << hidden << " (" << strictHidden
            << " with two agreeing views required); " << between << " between the floor and the plate, " << behind
            << " behind the floor\n";
  ASSERT_GT(open, 0.2);  // a 1.5 mm footprint; the voxels of two layers hold the floor at z = 0
  // Measured: 0.46 of the open floor's density; 0.13 when every source's cost counted in
  // full (sourceCostCap 2), and none with two agreeing views required.
  EXPECT_GT(hidden, 0.3 * open);
  EXPECT_LT(strictHidden, 0.1 * open);
  EXPECT_LT(between, 0.05 * hidden * 120 * 80);
  EXPECT_LT(behind, 0.05 * hidden * 120 * 80);
}

// Into a fold: two views 20° above the floor, 35° apart in azimuth, see the strip
// 320 < x < 480 at 70° from its normal; six views from 600 mm above see the floor around the
// origin, not the strip. Each grazing view's sources are the other one and two views from
// above, which cannot judge the strip (it is outside their photographs). With
// capSourcesThatCannotJudge they count as poor matches, so the one good match keeps the pixel;
// as no match at all (the default), the mean of the best two sources fails every pixel there.
TEST(DenseStereo, FloorThatOnlyTwoGrazingViewsSeeComesBackThoughTheOtherSourcesMissIt) {
  recto::test::TempDir dir;
  SparseModel model;
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * std::numbers::pi * i / 6;
    const Eigen::Vector3d centre(80 * std::cos(a), 80 * std::sin(a), 600);
    model.cameras.push_back(test::lookAt(centre, Eigen::Vector3d(0, 0, 0), 400, 320, 240, i + 1));
  }
  const Eigen::Vector3d strip(400, 0, 0);
  for (int i = 0; i < 2; ++i) {
    const double az = (i == 0 ? 17.5 : -17.5) * std::numbers::pi / 180, el = 20 * std::numbers::pi / 180;
    const Eigen::Vector3d centre =
        strip + 380 * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    model.cameras.push_back(test::lookAt(centre, strip, 400, 320, 240, 7 + i));
  }
  // The texture at three times its scale (9 mm lattice): the grazing views resolve the floor
  // at about 1 × 2.8 mm per pixel.
  for (const Camera& c : model.cameras) {
    renderScene(c, dir / c.imageName, [](const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
      const Eigen::Vector3d p = o + (-o.z() / d.z()) * d;
      return planeTexture(p.x() / 3, p.y() / 3);
    });
    if (HasFatalFailure()) return;
  }
  // Sparse points on the floor set each view's depth range and neighbours.
  for (int i = -8; i <= 16; ++i) {
    for (int j = -8; j <= 8; ++j) {
      SparsePoint p;
      p.id = std::int64_t(model.points.size()) + 1;
      p.position = Eigen::Vector3d(30.0 * i, 30.0 * j, 0);
      model.points.push_back(p);
    }
  }
  DenseOptions options;
  options.neighbourViews = 3;
  options.minConsistentViews = 1;  // nothing hides the strip from the views above: they miss it
  options.capSourcesThatCannotJudge = true;
  const auto plans = planDenseViews(model, options.neighbourViews, options.minTriangulationAngleDeg);
  ASSERT_EQ(plans.size(), 8u);
  ASSERT_FALSE(plans[6].sources.empty());
  EXPECT_EQ(plans[6].sources[0], 7);  // the grazing views are each other's best source
  auto cloud = denseStereo(model, dir.path(), options);
  ASSERT_TRUE(cloud.isOk()) << cloud.error().message;
  // The strip's 2 mm cells (|y| < 40) that hold a point within 1 mm of the floor, and the
  // points there off the floor.
  std::set<std::pair<int, int>> cells;
  int off = 0;
  for (Eigen::Index i = 0; i < cloud->points.rows(); ++i) {
    const Eigen::Vector3d p = cloud->points.row(i).transpose();
    if (!(p.x() > 320 && p.x() < 480 && std::abs(p.y()) < 40)) continue;
    if (std::abs(p.z()) < 1) cells.insert({int(std::floor(p.x() / 2)), int(std::floor(p.y() / 2))});
    else ++off;
  }
  const double cover = double(cells.size()) / (80.0 * 40.0);
  std::cout << "strip cells with a floor point: " << cover << "; " << off << " points off the floor there\n";
  EXPECT_GT(cover, 0.5);  // measured 0.71
  EXPECT_LT(off, int(0.05 * double(cells.size())));
  // Without the option (the default), the sources that miss the strip fail it.
  options.capSourcesThatCannotJudge = false;
  auto uncapped = denseStereo(model, dir.path(), options);
  ASSERT_TRUE(uncapped.isOk()) << uncapped.error().message;
  int inStrip = 0;
  for (Eigen::Index i = 0; i < uncapped->points.rows(); ++i) {
    const Eigen::Vector3d p = uncapped->points.row(i).transpose();
    inStrip += p.x() > 320 && p.x() < 480 && std::abs(p.y()) < 40 ? 1 : 0;
  }
  EXPECT_LT(inStrip, int(0.1 * double(cells.size())));  // measured 0
}

TEST(DenseStereo, PlyRoundTripKeepsPointsNormalsColoursAndViews) {
  recto::test::TempDir dir;
  DenseCloud cloud;
  cloud.points = Eigen::MatrixX3d::Random(5, 3);
  cloud.normals = Eigen::MatrixX3d::Zero(5, 3);
  cloud.normals.col(2).setOnes();
  cloud.colours = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 3>::Constant(5, 3, 200);
  cloud.views = Eigen::VectorXi::LinSpaced(5, 3, 7);
  ASSERT_TRUE(writeDenseCloudPly(dir / "dense.ply", cloud).isOk());
  auto back = mesh::readPly(dir / "dense.ply");
  ASSERT_TRUE(back.isOk()) << back.error().message;
  ASSERT_EQ(back->V.rows(), 5);
  EXPECT_TRUE(back->V.isApprox(cloud.points, 1e-6));
  EXPECT_TRUE(back->N.isApprox(cloud.normals, 1e-6));
  EXPECT_EQ(back->C, cloud.colours);
  EXPECT_TRUE(back->vertexScalars.at("views").isApprox(cloud.views.cast<double>()));
}

TEST(DenseViews, SourcesFollowTheBaselineRuleAndDepthComesFromTheGeometry) {
  SparseModel model;
  const Eigen::Vector3d target(0, 0, 0);
  model.cameras.push_back(test::lookAt({0, 0, 600}, target, 500, 400, 300, 1));
  model.cameras.push_back(test::lookAt({10, 0, 600}, target, 500, 400, 300, 2));   // 1°: too narrow
  model.cameras.push_back(test::lookAt({60, 0, 600}, target, 500, 400, 300, 3));   // 5.7°: half weight
  model.cameras.push_back(test::lookAt({300, 0, 600}, target, 500, 400, 300, 4));  // 26.6°: full weight
  model.cameras.push_back(test::lookAt({2000, 0, 600}, Eigen::Vector3d(4000, 0, 600), 500, 400, 300, 5));  // looks away
  auto plans = planDenseViews(model, 3, 3.0);
  ASSERT_EQ(plans.size(), 5u);
  EXPECT_EQ(plans[0].sources, (std::vector<int>{3, 2}));
  // Without sparse points the depth is where the axes meet (600 mm), searched at 0.5…1.5 times.
  EXPECT_NEAR(plans[0].minDepth, 300, 1e-6);
  EXPECT_NEAR(plans[0].maxDepth, 900, 1e-6);
  EXPECT_TRUE(plans[4].sources.empty());

  // With sparse points on the plane z = 0 the range brackets their depths.
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) {
      SparsePoint p;
      p.position = Eigen::Vector3d(20.0 * i, 20.0 * j, 0);
      model.points.push_back(p);
    }
  }
  plans = planDenseViews(model, 3, 3.0);
  EXPECT_NEAR(plans[0].minDepth, 600 / 1.25, 1e-6);
  EXPECT_NEAR(plans[0].maxDepth, 600 * 1.25, 1e-6);
  EXPECT_EQ(plans[0].sources, (std::vector<int>{3, 2}));
}

TEST(DenseViews, ASourceAtTheReferencesResolutionBeatsACoarserOne) {
  // A close-up 300 mm over a patch of sparse points; an overview 960 mm away (20° off, pixels
  // 3.2 times as large) and a second close-up (15° off, the same resolution). Both angles are
  // past 10°, so without the resolution weight they would tie and the overview, listed first,
  // would win.
  SparseModel model;
  const Eigen::Vector3d target(0, 0, 0);
  model.cameras.push_back(test::lookAt({0, 0, 300}, target, 500, 400, 300, 1));
  model.cameras.push_back(test::lookAt({0, 330, 900}, target, 500, 400, 300, 2));
  model.cameras.push_back(test::lookAt({80, 0, 290}, target, 500, 400, 300, 3));
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) {
      SparsePoint p;
      p.position = Eigen::Vector3d(10.0 * i, 10.0 * j, 0);
      model.points.push_back(p);
    }
  }
  const auto plans = planDenseViews(model, 2, 3.0);
  EXPECT_EQ(plans[0].sources, (std::vector<int>{2, 1}));
}

class DenseStereoBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = planeModel();
    for (const Camera& c : model_.cameras) recto::test::writePhoto(dir_ / c.imageName, 320, 240, std::uint32_t(c.imageId));
  }
  recto::test::TempDir dir_;
  SparseModel model_;
};

TEST_F(DenseStereoBadInput, UnreadableOrMissingImageIsBadInputNamingTheFile) {
  recto::test::writeFile(dir_ / "cam2.png", "not an image");
  auto result = denseStereo(model_, dir_.path(), DenseOptions{});
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.error().code, ErrorCode::BadInput);
  EXPECT_NE(result.error().message.find("cam2.png"), std::string::npos) << result.error().message;

  fs::remove(dir_ / "cam2.png");
  result = denseStereo(model_, dir_.path(), DenseOptions{});
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.error().code, ErrorCode::BadInput);
  EXPECT_NE(result.error().message.find("cam2.png"), std::string::npos) << result.error().message;
}

TEST_F(DenseStereoBadInput, ImageWithTheWrongAspectRatioIsBadInput) {
  recto::test::writePhoto(dir_ / "cam3.png", 320, 320, 3);
  auto result = denseStereo(model_, dir_.path(), DenseOptions{});
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.error().code, ErrorCode::BadInput);
  EXPECT_NE(result.error().message.find("aspect"), std::string::npos) << result.error().message;
}

TEST_F(DenseStereoBadInput, FewerThanTwoCamerasIsBadInput) {
  model_.cameras.resize(1);
  auto result = denseStereo(model_, dir_.path(), DenseOptions{});
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.error().code, ErrorCode::BadInput);
}

TEST_F(DenseStereoBadInput, BadOptionsAreRejected) {
  DenseOptions options;
  options.windowStep = 9;
  EXPECT_FALSE(options.Check().isOk());
  auto result = denseStereo(model_, dir_.path(), options);
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.error().code, ErrorCode::BadInput);
  options = DenseOptions{};
  options.minConsistentViews = 5;  // more than the 4 source views
  EXPECT_FALSE(options.Check().isOk());
  options = DenseOptions{};
  options.sourceCostCap = options.maxMatchingCost;  // every pixel would pass the cost test
  EXPECT_FALSE(options.Check().isOk());
  options = DenseOptions{};
  options.minConsistentViewsWhereHidden = -1;
  EXPECT_FALSE(options.Check().isOk());
  options = DenseOptions{};
  options.viewFacingSeedShare = 1.5;  // a share
  EXPECT_FALSE(options.Check().isOk());
  EXPECT_TRUE(DenseOptions{}.Check().isOk());
}

TEST_F(DenseStereoBadInput, StopRequestCancelsBeforeAndDuringStereo) {
  StopToken stop;
  stop.requestStop();
  auto result = denseStereo(model_, dir_.path(), DenseOptions{}, JobContext({}, &stop));
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.error().code, ErrorCode::Cancelled);

  // A stop asked for once stereo has begun ends it between iterations.
  StopToken late;
  int stereoReports = 0;
  JobContext context(
      [&](double, std::string_view stage) {
        if (stage == "dense stereo" && ++stereoReports == 2) late.requestStop();
      },
      &late);
  result = denseStereo(model_, dir_.path(), DenseOptions{}, context);
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.error().code, ErrorCode::Cancelled);
  EXPECT_EQ(stereoReports, 2);
}

}  // namespace
}  // namespace recto::reconstruct
