// Affine-simulated SIFT against an analytic warp: a textured plane seen head-on and seen at a
// 4:1 foreshortening (about 75° off its normal), where plain SIFT fails.
#include "recto/reconstruct/affine_features.h"

#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <random>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "test_support.h"

namespace recto::reconstruct {
namespace {
namespace fs = std::filesystem;

// Grey blobs at several scales: texture SIFT finds at every level, nothing periodic.
cv::Mat blobTexture(int size, std::uint32_t seed) {
  std::mt19937 rng(seed);
  cv::Mat sum = cv::Mat::zeros(size, size, CV_32F);
  for (const double sigma : {2.0, 5.0, 12.0}) {
    cv::Mat noise(size, size, CV_32F);
    cv::theRNG().state = rng();
    cv::randn(noise, 0.0, 1.0);
    cv::GaussianBlur(noise, noise, cv::Size(), sigma);
    cv::normalize(noise, noise, 0.0, 1.0, cv::NORM_MINMAX);
    sum += noise;
  }
  cv::Mat grey;
  cv::normalize(sum, sum, 0.0, 255.0, cv::NORM_MINMAX);
  sum.convertTo(grey, CV_8U);
  return grey;
}

class AffineFeatures : public ::testing::Test {
 protected:
  void SetUp() override {
    frontal = blobTexture(800, 7);
    // Foreshortening 4:1 along a direction 30° from x, then shifted into an 800×800 frame.
    const double a = 30.0 * CV_PI / 180.0, c = std::cos(a), s = std::sin(a);
    cv::Matx22d R(c, -s, s, c), T(0.25, 0.0, 0.0, 1.0);
    const cv::Matx22d A = R * T * R.t();
    const cv::Vec2d shift = cv::Vec2d(400, 400) - A * cv::Vec2d(400, 400);
    warp = cv::Matx23d(A(0, 0), A(0, 1), shift[0], A(1, 0), A(1, 1), shift[1]);
    cv::warpAffine(frontal, tilted, warp, frontal.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(128));
    cv::imwrite((dir / "tilted.png").string(), tilted);
    // The head-on view's SIFT, as COLMAP's extractor would give it.
    cv::SIFT::create(4000)->detectAndCompute(frontal, cv::noArray(), frontalKeypoints, frontalDescriptors);
  }

  // Matches of `features` (COLMAP layout) to the frontal SIFT by the ratio test, and how many
  // of them land within `tolerance` px of where the warp puts the frontal keypoint.
  std::pair<int, int> matchesToFrontal(const ColmapFeatures& features, double scale, double tolerance) const {
    cv::Mat descriptors(int(features.descriptors.rows()), 128, CV_32F);
    for (int i = 0; i < descriptors.rows; ++i) {
      for (int j = 0; j < 128; ++j) descriptors.at<float>(i, j) = features.descriptors(i, j);
    }
    cv::Mat frontalRoot(frontalDescriptors.rows, 128, CV_32F);  // the same L1-root form
    for (int i = 0; i < frontalDescriptors.rows; ++i) {
      const double l1 = cv::sum(frontalDescriptors.row(i))[0];
      for (int j = 0; j < 128; ++j) frontalRoot.at<float>(i, j) = float(512.0 * std::sqrt(frontalDescriptors.at<float>(i, j) / l1));
    }
    std::vector<std::vector<cv::DMatch>> knn;
    cv::BFMatcher(cv::NORM_L2).knnMatch(frontalRoot, descriptors, knn, 2);
    int matches = 0, correct = 0;
    for (const auto& m : knn) {
      if (m.size() < 2 || !(m[0].distance < 0.8f * m[1].distance)) continue;
      ++matches;
      // OpenCV 4.6's SIFT places keypoints 0.25 px right of and below the feature.
      const cv::Point2f p = frontalKeypoints[std::size_t(m[0].queryIdx)].pt;
      const cv::Vec3d h(p.x - 0.25, p.y - 0.25, 1.0);
      const cv::Vec2d expected = warp * h;
      // COLMAP's pixel centres are at +0.5; `scale` undoes a resized copy of the tilted view.
      const double x = features.frames(m[0].trainIdx, 0) / scale - 0.5, y = features.frames(m[0].trainIdx, 1) / scale - 0.5;
      correct += std::hypot(x - expected[0], y - expected[1]) < tolerance;
    }
    return {matches, correct};
  }

  test::TempDir dir;
  cv::Mat frontal, tilted;
  cv::Matx23d warp;
  std::vector<cv::KeyPoint> frontalKeypoints;
  cv::Mat frontalDescriptors;
};

TEST_F(AffineFeatures, FindTheForeshortenedPlaneWherePlainSiftDoesNot) {
  AffineFeatureOptions affine;
  auto asift = detectAffineFeatures(dir / "tilted.png", affine, JobContext::none());
  ASSERT_TRUE(asift.isOk()) << asift.error().message;
  AffineFeatureOptions plain = affine;
  plain.maxTilt = 1;  // only the unwarped view: SIFT itself
  plain.featuresPerView = int(asift->frames.rows());
  auto sift = detectAffineFeatures(dir / "tilted.png", plain, JobContext::none());
  ASSERT_TRUE(sift.isOk()) << sift.error().message;

  const auto [asiftMatches, asiftCorrect] = matchesToFrontal(*asift, 1.0, 1.5);
  const auto [siftMatches, siftCorrect] = matchesToFrontal(*sift, 1.0, 1.5);
  EXPECT_GE(asiftCorrect, 100) << asiftMatches << " ratio matches";
  EXPECT_GE(double(asiftCorrect), 0.5 * asiftMatches);
  EXPECT_LT(siftCorrect * 4, asiftCorrect) << "plain SIFT: " << siftCorrect << " of " << siftMatches;
}

TEST_F(AffineFeatures, KeypointsOfADownscaledImageAreInFullResolutionPixels) {
  AffineFeatureOptions options;
  options.maxImageSize = 400;  // half of 800
  auto features = detectAffineFeatures(dir / "tilted.png", options, JobContext::none());
  ASSERT_TRUE(features.isOk()) << features.error().message;
  const auto [matches, correct] = matchesToFrontal(*features, 1.0, 2.5);
  EXPECT_GE(correct, 30) << matches << " ratio matches";
  EXPECT_GE(double(correct), 0.5 * matches);
}

TEST_F(AffineFeatures, DescriptorsAreColmapsL1RootBytes) {
  auto features = detectAffineFeatures(dir / "tilted.png", {}, JobContext::none());
  ASSERT_TRUE(features.isOk());
  ASSERT_GT(features->descriptors.rows(), 0);
  for (Eigen::Index i = 0; i < features->descriptors.rows(); ++i) {
    // sqrt of an L1-normalised vector has unit L2 norm; ×512 and a clamp at 255 keep it near 512.
    const double norm = features->descriptors.row(i).cast<double>().norm();
    ASSERT_GT(norm, 400.0) << i;
    ASSERT_LT(norm, 520.0) << i;
    // An affine frame that keeps orientation (det > 0) and is no smaller than SIFT's finest scale.
    const auto f = features->frames.row(i);
    const Eigen::Matrix2d frame = (Eigen::Matrix2d() << f(2), f(3), f(4), f(5)).finished();
    ASSERT_GT(frame.determinant(), 0.0) << i;
    ASSERT_GT(frame.jacobiSvd().singularValues()(0), 0.5) << i;
  }
}

TEST_F(AffineFeatures, AnUnreadableImageIsAnIoError) {
  std::ofstream(dir / "broken.jpg") << "not a jpeg";
  auto features = detectAffineFeatures(dir / "broken.jpg", {}, JobContext::none());
  ASSERT_FALSE(features.isOk());
  EXPECT_EQ(features.error().code, ErrorCode::Io);
  EXPECT_NE(features.error().message.find("broken.jpg"), std::string::npos);
}

}  // namespace
}  // namespace recto::reconstruct
