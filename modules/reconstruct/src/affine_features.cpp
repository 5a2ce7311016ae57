#include "recto/reconstruct/affine_features.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace recto::reconstruct {
namespace {

constexpr double kSiftBias = 0.25;  // px, see detectAffineFeatures

// One simulated view: the image rotated by φ, blurred across and compressed by 1/t along x.
// OpenCV's own AffineFeature maps its keypoints back with an error of about t/3 px (measured:
// 1.2, −1.6 px at t = 4); here each warp is one warpAffine in OpenCV's integer-centred pixel
// coordinates, so the inverse of the composed map is exact.
struct SimulatedView {
  cv::Mat image, mask;
  cv::Matx23d toView;  // original pixel → view pixel
};

SimulatedView simulate(const cv::Mat& grey, const cv::Mat& valid, double tilt, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // The rotated image's bounding box, shifted to start at 0.
  const double w = grey.cols - 1, h = grey.rows - 1;
  const double xs[4] = {0, c * w, -s * h, c * w - s * h}, ys[4] = {0, s * w, c * h, s * w + c * h};
  const double x0 = *std::min_element(xs, xs + 4), y0 = *std::min_element(ys, ys + 4);
  const double x1 = *std::max_element(xs, xs + 4), y1 = *std::max_element(ys, ys + 4);
  const cv::Matx23d rotate(c, -s, -x0, s, c, -y0);
  const cv::Size rotatedSize(int(std::ceil(x1 - x0)) + 1, int(std::ceil(y1 - y0)) + 1);
  SimulatedView view;
  cv::Mat rotated, rotatedMask;
  cv::warpAffine(grey, rotated, rotate, rotatedSize, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::warpAffine(valid, rotatedMask, rotate, rotatedSize, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  if (tilt > 1.0) {
    // Anti-aliasing before the compression, as in Morel & Yu: σ = 0.8·√(t² − 1) along x.
    cv::GaussianBlur(rotated, rotated, cv::Size(0, 1), 0.8 * std::sqrt(tilt * tilt - 1.0), 1e-3);
  }
  const cv::Matx23d compress(1.0 / tilt, 0, 0, 0, 1, 0);
  const cv::Size viewSize(int(std::floor((rotatedSize.width - 1) / tilt)) + 1, rotatedSize.height);
  cv::warpAffine(rotated, view.image, compress, viewSize, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::warpAffine(rotatedMask, view.mask, compress, viewSize, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  // No keypoints whose window reaches the rotation's empty corners.
  cv::erode(view.mask, view.mask, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  view.toView = cv::Matx23d(c / tilt, -s / tilt, -x0 / tilt, s, c, -y0);
  return view;
}

}  // namespace

Status AffineFeatureOptions::Check() const {
  if (featuresPerView < 10) return Error{ErrorCode::BadInput, "AffineFeatureOptions.featuresPerView must be at least 10"};
  if (maxTilt < 1) return Error{ErrorCode::BadInput, "AffineFeatureOptions.maxTilt must be at least 1"};
  if (maxImageSize < 100) return Error{ErrorCode::BadInput, "AffineFeatureOptions.maxImageSize must be at least 100"};
  return {};
}

Result<ColmapFeatures> detectAffineFeatures(const std::filesystem::path& image, const AffineFeatureOptions& options,
                                            const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  // COLMAP reads the pixels as stored, so the EXIF orientation must not turn them here either.
  cv::Mat grey = cv::imread(image.string(), cv::IMREAD_GRAYSCALE | cv::IMREAD_IGNORE_ORIENTATION);
  if (grey.empty()) return Error{ErrorCode::Io, "cannot read photograph " + image.string()};
  const double factor = std::min(1.0, double(options.maxImageSize) / double(std::max(grey.cols, grey.rows)));
  if (factor < 1.0) cv::resize(grey, grey, cv::Size(), factor, factor, cv::INTER_AREA);
  const cv::Mat valid(grey.size(), CV_8U, cv::Scalar(255));

  // Tilts 1, √2, 2, … up to maxTilt; at tilt t the rotations step by 72°/t over 180°.
  std::vector<std::pair<double, double>> views;
  for (double tilt = 1.0; tilt <= options.maxTilt + 1e-9; tilt *= std::sqrt(2.0)) {
    if (tilt == 1.0) {
      views.emplace_back(1.0, 0.0);
      continue;
    }
    const double step = 72.0 / tilt;
    for (double phi = 0.0; phi < 180.0; phi += step) views.emplace_back(tilt, phi * M_PI / 180.0);
  }

  auto sift = cv::SIFT::create(options.featuresPerView);
  std::vector<Eigen::Matrix<float, 1, 6>> frames;
  std::vector<Eigen::Matrix<std::uint8_t, 1, 128>> descriptors;
  for (std::size_t v = 0; v < views.size(); ++v) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "affine feature detection cancelled"};
    context.progress(double(v) / double(views.size()), "affine features");
    const SimulatedView view = simulate(grey, valid, views[v].first, views[v].second);
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat viewDescriptors;
    sift->detectAndCompute(view.image, view.mask, keypoints, viewDescriptors);
    // View → original: the inverse of the composed affine map.
    cv::Matx23d back;
    cv::invertAffineTransform(view.toView, back);
    const Eigen::Matrix2d L = (Eigen::Matrix2d() << back(0, 0), back(0, 1), back(1, 0), back(1, 1)).finished();
    for (std::size_t i = 0; i < keypoints.size(); ++i) {
      const cv::KeyPoint& k = keypoints[i];
      // OpenCV 4.6's SIFT reports every keypoint 0.25 px right of and below where it is (its
      // first octave is upsampled off-centre; measured on Gaussian blobs at known positions).
      // Unremoved, the tilt would stretch that to t/4 px.
      const double vx = k.pt.x - kSiftBias, vy = k.pt.y - kSiftBias;
      const double x = back(0, 0) * vx + back(0, 1) * vy + back(0, 2);
      const double y = back(1, 0) * vx + back(1, 1) * vy + back(1, 2);
      // The keypoint's similarity frame in the view (OpenCV's size is 2σ, its angle is
      // COLMAP's orientation in degrees) becomes an affine frame in the photograph.
      const double scale = 0.5 * k.size, angle = k.angle * M_PI / 180.0;
      const Eigen::Matrix2d frame = L * (Eigen::Matrix2d() << std::cos(angle), -std::sin(angle), std::sin(angle),
                                         std::cos(angle)).finished() * scale / factor;
      Eigen::Matrix<float, 1, 6> f;
      f << float((x + 0.5) / factor), float((y + 0.5) / factor), float(frame(0, 0)), float(frame(0, 1)),
          float(frame(1, 0)), float(frame(1, 1));
      frames.push_back(f);
      // COLMAP's default descriptor normalisation is L1-root, stored as min(255, 512·x).
      const float* d = viewDescriptors.ptr<float>(int(i));
      double l1 = 0.0;
      for (int j = 0; j < 128; ++j) l1 += d[j];
      Eigen::Matrix<std::uint8_t, 1, 128> bytes;
      for (int j = 0; j < 128; ++j) {
        bytes(j) = std::uint8_t(std::min(255.0, std::round(512.0 * (l1 > 0.0 ? std::sqrt(d[j] / l1) : 0.0))));
      }
      descriptors.push_back(bytes);
    }
  }
  ColmapFeatures features;
  features.frames.resize(Eigen::Index(frames.size()), 6);
  features.descriptors.resize(Eigen::Index(frames.size()), 128);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    features.frames.row(Eigen::Index(i)) = frames[i];
    features.descriptors.row(Eigen::Index(i)) = descriptors[i];
  }
  return features;
}

}  // namespace recto::reconstruct
