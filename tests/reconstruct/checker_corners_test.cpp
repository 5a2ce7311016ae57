// The colour checker's corners against analytic photographs: a card of known grid, patch
// brightness from white to black, seen at an angle through a lens with radial distortion,
// started from corners a few pixels off as mcc gives them.
#include "recto/reconstruct/checker_corners.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>

#include "plane_scene.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {
namespace fs = std::filesystem;

constexpr int kColumns = 6, kRows = 4;

// A camera 420 mm from the card's centre, 25° off its normal, looking at it through a lens with
// radial distortion k1 and its principal point off the image centre.
Camera obliqueCamera(double k1) {
  const double a = 25.0 * 3.14159265358979 / 180.0;
  Camera c = test::lookAt(Eigen::Vector3d(40, -420 * std::sin(a), 420 * std::cos(a)), Eigen::Vector3d(10, 5, 0), 900,
                          800, 600);
  c.intrinsics.model = CameraModel::Radial;
  c.intrinsics.params = {900, 410, 290, k1, 0.0};
  return c;
}

// Card plane z = 0, grid centred at (10, 5), columns along x. Patch brightness falls from 230
// to 20 along the card (the grey row of a real card has white and black), gaps 8.
double cardBrightness(const CheckerGrid& grid, double x, double y) {
  const double u = x - 10 + kColumns * grid.pitchMm / 2, v = y - 5 + kRows * grid.pitchMm / 2;
  const double col = std::floor(u / grid.pitchMm), row = std::floor(v / grid.pitchMm);
  if (col < 0 || col >= kColumns || row < 0 || row >= kRows) return 8.0;
  if (std::abs(u - (col + 0.5) * grid.pitchMm) >= grid.patchMm / 2 ||
      std::abs(v - (row + 0.5) * grid.pitchMm) >= grid.patchMm / 2) {
    return 8.0;
  }
  return 230.0 - 210.0 * (row * kColumns + col) / (kColumns * kRows - 1);
}

// The photograph, 3 × 3 samples per pixel (rays through the lens model onto the card).
cv::Mat photograph(const Camera& cam, const CheckerGrid& grid) {
  cv::Mat image(cam.intrinsics.height, cam.intrinsics.width, CV_8U);
  const Eigen::Matrix3d Rt = cam.R().transpose();
  const Eigen::Vector3d o = cam.centre();
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      double sum = 0;
      for (int sy = 0; sy < 3; ++sy) {
        for (int sx = 0; sx < 3; ++sx) {
          const Eigen::Vector2d ray = cam.intrinsics.normalisedRay(Eigen::Vector2d(c + (sx + 0.5) / 3, r + (sy + 0.5) / 3));
          const Eigen::Vector3d d = Rt * Eigen::Vector3d(ray.x(), ray.y(), 1.0);
          const Eigen::Vector3d p = o - (o.z() / d.z()) * d;
          sum += cardBrightness(grid, p.x(), p.y());
        }
      }
      image.at<std::uint8_t>(r, c) = cv::saturate_cast<std::uint8_t>(sum / 9.0);
    }
  }
  return image;
}

std::array<Eigen::Vector2d, 4> trueBox(const Camera& cam, const CheckerGrid& grid) {
  const double w = kCheckerBoxWidthPitches * grid.pitchMm / 2, h = kCheckerBoxHeightPitches * grid.pitchMm / 2;
  std::array<Eigen::Vector2d, 4> box;
  const std::array<Eigen::Vector2d, 4> card = {{{-w, -h}, {w, -h}, {w, h}, {-w, h}}};
  for (std::size_t i = 0; i < 4; ++i) box[i] = cam.project(Eigen::Vector3d(10 + card[i].x(), 5 + card[i].y(), 0));
  return box;
}

// mcc's corners scatter by a few pixels.
std::array<Eigen::Vector2d, 4> offCorners(const std::array<Eigen::Vector2d, 4>& box) {
  const std::array<Eigen::Vector2d, 4> off = {{{3.1, -2.2}, {-2.5, 2.8}, {1.7, 3.3}, {-3.4, -1.2}}};
  std::array<Eigen::Vector2d, 4> start;
  for (std::size_t i = 0; i < 4; ++i) start[i] = box[i] + off[i];
  return start;
}

double worstError(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < 4; ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

TEST(CheckerCorners, AlignsTheGridThroughTheLensToATenthOfAPixel) {
  recto::test::TempDir dir;
  const CheckerGrid grid;
  const Camera cam = obliqueCamera(-0.08);
  ASSERT_TRUE(cv::imwrite((dir.path() / "card.png").string(), photograph(cam, grid)));
  const auto box = trueBox(cam, grid);
  const auto start = offCorners(box);
  auto refined = refineCheckerCorners(dir.path() / "card.png", start, grid, &cam.intrinsics);
  ASSERT_TRUE(refined.isOk()) << refined.error().message;
  EXPECT_LT(worstError(refined->corners, box), 0.1);
  EXPECT_GT(refined->correlation, 0.95);
  EXPECT_NEAR(refined->shiftPx, worstError(start, box), 0.1);
  // Without the lens model the straight rows are bent: a homography fits them worse.
  auto flat = refineCheckerCorners(dir.path() / "card.png", start, grid);
  ASSERT_TRUE(flat.isOk()) << flat.error().message;
  EXPECT_GT(worstError(flat->corners, box), 3 * worstError(refined->corners, box));
}

TEST(CheckerCorners, CornersOffTheCardAreRefused) {
  recto::test::TempDir dir;
  const CheckerGrid grid;
  const Camera cam = obliqueCamera(0.0);
  cv::Mat blank(cam.intrinsics.height, cam.intrinsics.width, CV_8U, cv::Scalar(90));
  ASSERT_TRUE(cv::imwrite((dir.path() / "blank.png").string(), blank));
  auto r = refineCheckerCorners(dir.path() / "blank.png", offCorners(trueBox(cam, grid)), grid, &cam.intrinsics);
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.error().code, ErrorCode::BadInput);
  EXPECT_EQ(refineCheckerCorners(dir.path() / "missing.png", trueBox(cam, grid), grid).error().code, ErrorCode::Io);
  CheckerGrid bad;
  bad.patchMm = 20.0;  // larger than its pitch
  EXPECT_EQ(refineCheckerCorners(dir.path() / "blank.png", trueBox(cam, grid), bad).error().code, ErrorCode::BadInput);
}

}  // namespace
}  // namespace recto::reconstruct
