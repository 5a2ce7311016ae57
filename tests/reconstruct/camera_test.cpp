#include "recto/reconstruct/camera.h"

#include <gtest/gtest.h>

#include "recto/reconstruct/colmap_model.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {

TEST(Camera, ProjectsWithEachModelAsWrittenByHand) {
  const Eigen::Vector3d p(0.2, -0.1, 2.0);  // u = 0.1, v = -0.05, r² = 0.0125
  Intrinsics c;
  c.width = 1000;
  c.height = 800;
  c.model = CameraModel::SimplePinhole;
  c.params = {1000, 500, 400};
  EXPECT_TRUE(c.project(p).isApprox(Eigen::Vector2d(600, 350)));
  c.model = CameraModel::Pinhole;
  c.params = {1000, 900, 500, 400};
  EXPECT_TRUE(c.project(p).isApprox(Eigen::Vector2d(600, 355)));
  c.model = CameraModel::SimpleRadial;
  c.params = {1000, 500, 400, 0.1};
  const double s = 1 + 0.1 * 0.0125;
  EXPECT_TRUE(c.project(p).isApprox(Eigen::Vector2d(500 + 100 * s, 400 - 50 * s)));
  c.model = CameraModel::Radial;
  c.params = {1000, 500, 400, 0.1, -0.2};
  const double r = 1 + 0.1 * 0.0125 - 0.2 * 0.0125 * 0.0125;
  EXPECT_TRUE(c.project(p).isApprox(Eigen::Vector2d(500 + 100 * r, 400 - 50 * r)));
  c.model = CameraModel::OpenCV;
  c.params = {1000, 900, 500, 400, 0, 0, 0.01, 0};
  // du = 2 p1 u v = -1e-4, dv = p1 (r² + 2 v²) = 1.75e-4
  EXPECT_TRUE(c.project(p).isApprox(Eigen::Vector2d(500 + 1000 * (0.1 - 1e-4), 400 + 900 * (-0.05 + 1.75e-4))));
}

TEST(Camera, CentreAndViewDirection) {
  Camera cam;
  cam.intrinsics.model = CameraModel::SimplePinhole;
  cam.intrinsics.params = {100, 50, 50};
  // Camera at (0, 0, 10) looking down −z at the origin: R flips y and z.
  cam.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  cam.translation = -(cam.R() * Eigen::Vector3d(0, 0, 10));
  EXPECT_TRUE(cam.centre().isApprox(Eigen::Vector3d(0, 0, 10)));
  EXPECT_TRUE(cam.viewDirection().isApprox(Eigen::Vector3d(0, 0, -1)));
  bool front = false;
  EXPECT_TRUE(cam.project(Eigen::Vector3d::Zero(), &front).isApprox(Eigen::Vector2d(50, 50)));
  EXPECT_TRUE(front);
  (void)cam.project(Eigen::Vector3d(0, 0, 20), &front);
  EXPECT_FALSE(front);
}

TEST(ColmapModel, TextRoundTrip) {
  test::TempDir dir;
  SparseModel model;
  for (int i = 0; i < 3; ++i) {
    Camera c;
    c.imageId = i + 1;
    c.imageName = "IMG_" + std::to_string(i) + ".JPG";
    c.intrinsics = {i + 1, CameraModel::SimpleRadial, 1600, 1067, {1800.0 + i, 800, 533.5, -0.02}};
    c.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    c.translation = Eigen::Vector3d(i, -2.0 * i, 300);
    model.cameras.push_back(c);
  }
  model.cameras[0].observations = {{Eigen::Vector2d(10.5, 20.25), 7}, {Eigen::Vector2d(30, 40), -1}};
  model.cameras[2].observations = {{Eigen::Vector2d(1, 2), 7}};
  model.points.push_back({7, Eigen::Vector3d(1, 2, 3), {10, 20, 30}, 0.5, {}});
  ASSERT_TRUE(writeColmapModelText(dir.path(), model).isOk());
  auto back = readColmapModel(dir.path());
  ASSERT_TRUE(back.isOk()) << back.error().message;
  ASSERT_EQ(back->cameras.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back->cameras[i].imageName, model.cameras[i].imageName);
    EXPECT_EQ(back->cameras[i].intrinsics.params, model.cameras[i].intrinsics.params);
    EXPECT_TRUE(back->cameras[i].centre().isApprox(model.cameras[i].centre(), 1e-12));
  }
  ASSERT_EQ(back->points.size(), 1u);
  EXPECT_EQ(back->points[0].colour(1), 20);
  // The track comes from the images' observations.
  EXPECT_EQ(back->points[0].trackImageIds, (std::vector<int>{1, 3}));
  ASSERT_EQ(back->cameras[0].observations.size(), 2u);
  EXPECT_EQ(back->cameras[0].observations[1].pointId, -1);
  EXPECT_EQ(back->cameras[0].observations[0].pixel, Eigen::Vector2d(10.5, 20.25));
  EXPECT_TRUE(back->cameras[1].observations.empty());
  EXPECT_EQ(back->cameras[2].observations.size(), 1u);
  // COLMAP's own text model: the track as (IMAGE_ID, POINT2D_IDX) pairs.
  test::writeFile(dir / "points3D.txt", "# comment\n7 1 2 3 10 20 30 0.5 1 0 2 5 3 9\n");
  back = readColmapModel(dir.path());
  ASSERT_TRUE(back.isOk()) << back.error().message;
  ASSERT_EQ(back->points.size(), 1u);
  EXPECT_EQ(back->points[0].trackImageIds, (std::vector<int>{1, 2, 3}));
}

TEST(ColmapModel, MissingAndMalformedModels) {
  test::TempDir dir;
  EXPECT_EQ(readColmapModel(dir.path()).error().code, ErrorCode::NotFound);
  test::writeFile(dir / "cameras.txt", "1 FISHEYE_WHATEVER 10 10 1 2 3\n");
  test::writeFile(dir / "images.txt", "");
  auto r = readColmapModel(dir.path());
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.error().message.find("cameras.txt"), std::string::npos) << r.error().message;
  test::writeFile(dir / "cameras.bin", std::string("\x05\x00", 2));
  test::writeFile(dir / "images.bin", "");
  EXPECT_FALSE(readColmapModel(dir.path()).isOk());
}

}  // namespace
}  // namespace recto::reconstruct
