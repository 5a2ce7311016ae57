#include "recto/reconstruct/checker_corners.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "checker_corners_cv.h"

namespace recto::reconstruct {
namespace {

constexpr int kColumns = 6, kRows = 4;
// Template margin beyond the outer patch cells, in pitches: on the card's own border, clear
// of the table.
constexpr double kMarginPitches = 0.2;
// Template resolution, pixels per mm, at most (a close-up's card would make a huge template).
constexpr double kMaxTemplatePxPerMm = 8.0;
constexpr double kMinCorrelation = 0.5;
constexpr double kMaxShiftPitches = 0.5;
// Alignments: the first with equal patches, then with the patches' measured brightness.
constexpr int kAlignmentRounds = 3;

// mcc's box corners on the card plane, mm from the grid's centre (x along the six columns).
std::array<cv::Point2d, 4> boxOnCard(double pitchMm) {
  const double w = kCheckerBoxWidthPitches * pitchMm / 2, h = kCheckerBoxHeightPitches * pitchMm / 2;
  return {cv::Point2d(-w, -h), cv::Point2d(w, -h), cv::Point2d(w, h), cv::Point2d(-w, h)};
}

// The grid at `pxPerMm` as ECC's template: per pixel the patch it overlaps (gaps are wider than
// a pixel, so at most one) and how much of the pixel it covers (4 × 4 samples, so the edges are
// where the card's are to a fraction of a pixel), and whether it lies well inside the patch.
struct GridRaster {
  cv::Mat patch;     // CV_32S, patch index row-major on the card, −1 in the gaps
  cv::Mat coverage;  // CV_32F, 0..1
  cv::Mat inner;     // CV_8U, 1 in the middle 60 % of a patch (clear of blurred edges)

  GridRaster(const CheckerGrid& grid, double pxPerMm, double originX, double originY, cv::Size size)
      : patch(size, CV_32S), coverage(size, CV_32F), inner(size, CV_8U) {
    constexpr int kSamples = 4;
    // Cell index along one axis, or −1 outside the grid or in a gap; `middle`: well inside.
    const auto cellOf = [&](double along, int cells, bool* middle) {
      const double u = along + cells * grid.pitchMm / 2;  // from the grid's first cell edge
      const double cell = std::floor(u / grid.pitchMm);
      if (cell < 0 || cell >= cells) return -1;
      const double off = std::abs(u - (cell + 0.5) * grid.pitchMm);
      if (middle != nullptr) *middle = off < 0.3 * grid.patchMm;
      return off < grid.patchMm / 2 ? int(cell) : -1;
    };
    for (int r = 0; r < size.height; ++r) {
      for (int c = 0; c < size.width; ++c) {
        int inside = 0, index = -1;
        for (int sy = 0; sy < kSamples; ++sy) {
          for (int sx = 0; sx < kSamples; ++sx) {
            const int col = cellOf(originX + (c + (sx + 0.5) / kSamples) / pxPerMm, kColumns, nullptr);
            const int row = cellOf(originY + (r + (sy + 0.5) / kSamples) / pxPerMm, kRows, nullptr);
            if (col >= 0 && row >= 0) ++inside, index = row * kColumns + col;
          }
        }
        bool midX = false, midY = false;
        const bool centreIn = cellOf(originX + (c + 0.5) / pxPerMm, kColumns, &midX) >= 0 &&
                              cellOf(originY + (r + 0.5) / pxPerMm, kRows, &midY) >= 0;
        patch.at<int>(r, c) = index;
        coverage.at<float>(r, c) = float(inside) / float(kSamples * kSamples);
        inner.at<std::uint8_t>(r, c) = centreIn && midX && midY ? 1 : 0;
      }
    }
  }

  // The template with each patch at its own brightness (gaps at 0).
  [[nodiscard]] cv::Mat render(const std::array<float, kColumns * kRows>& brightness) const {
    cv::Mat t(patch.size(), CV_32F);
    for (int r = 0; r < t.rows; ++r) {
      for (int c = 0; c < t.cols; ++c) {
        const int i = patch.at<int>(r, c);
        t.at<float>(r, c) = i < 0 ? 0.0F : coverage.at<float>(r, c) * brightness[std::size_t(i)];
      }
    }
    return t;
  }

  // Each patch's brightness above the gaps' in `warped` (the photograph in template pixels).
  [[nodiscard]] std::array<float, kColumns * kRows> brightnessIn(const cv::Mat& warped) const {
    std::array<double, kColumns * kRows> sum{}, count{};
    double gapSum = 0, gapCount = 0;
    for (int r = 0; r < warped.rows; ++r) {
      for (int c = 0; c < warped.cols; ++c) {
        const double v = warped.at<float>(r, c);
        const int i = patch.at<int>(r, c);
        if (inner.at<std::uint8_t>(r, c) != 0 && i >= 0) {
          sum[std::size_t(i)] += v, count[std::size_t(i)] += 1;
        } else if (i < 0) {  // wholly in a gap: a pixel touching a patch has its index
          gapSum += v, gapCount += 1;
        }
      }
    }
    const double gap = gapCount > 0 ? gapSum / gapCount : 0.0;
    std::array<float, kColumns * kRows> out{};
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = count[i] > 0 ? float(sum[i] / count[i] - gap) : 0.0F;
    return out;
  }
};

cv::Point2d apply(const cv::Matx33d& H, const cv::Point2d& p) {
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

// The grid aligned to `image` (one channel, float) from the box corners `start` (pixels of
// `image`, centres at +0.5): ECC on a homography, which is what the card is in a pinhole image.
Result<CheckerCornerRefinement> alignGrid(const cv::Mat& image, const std::array<Eigen::Vector2d, 4>& start,
                                          const CheckerGrid& grid) {
  const std::array<cv::Point2d, 4> card = boxOnCard(grid.pitchMm);
  std::array<cv::Point2f, 4> from, to;
  double area = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    from[i] = cv::Point2f(float(card[i].x), float(card[i].y));
    to[i] = cv::Point2f(float(start[i].x() - 0.5), float(start[i].y() - 0.5));  // OpenCV's pixel centres
    const auto& a = start[i];
    const auto& b = start[(i + 1) % 4];
    area += a.x() * b.y() - b.x() * a.y();
  }
  const double boxW = kCheckerBoxWidthPitches * grid.pitchMm, boxH = kCheckerBoxHeightPitches * grid.pitchMm;
  const double pxPerMm = std::sqrt(std::abs(area) / 2 / (boxW * boxH));
  if (!(pxPerMm > 0.5)) return Error{ErrorCode::BadInput, "the colour checker is too small in the photograph to refine"};
  const cv::Matx33d cardToImage(cv::getPerspectiveTransform(from.data(), to.data()));

  const double scale = std::min(pxPerMm, kMaxTemplatePxPerMm);
  const double halfW = (kColumns / 2.0 + kMarginPitches) * grid.pitchMm;
  const double halfH = (kRows / 2.0 + kMarginPitches) * grid.pitchMm;
  const cv::Size size(int(std::ceil(2 * halfW * scale)), int(std::ceil(2 * halfH * scale)));
  const GridRaster raster(grid, scale, -halfW, -halfH, size);
  // Template pixel (c, r), centre at integers as OpenCV has it → card mm.
  const cv::Matx33d templateToCard(1 / scale, 0, -halfW + 0.5 / scale, 0, 1 / scale, -halfH + 0.5 / scale, 0, 0, 1);
  cv::Mat warp(cardToImage * templateToCard);
  warp.convertTo(warp, CV_32F);
  // ECC fits one gain and offset for the whole card. With every patch equally light, a dark
  // patch pulls the grid off itself (less template over it, less residual): align first so,
  // then again with each patch at the brightness the photograph shows in it.
  std::array<float, kColumns * kRows> brightness;
  brightness.fill(1.0F);
  double correlation = 0;
  for (int round = 0; round < kAlignmentRounds; ++round) {
    try {
      correlation = cv::findTransformECC(raster.render(brightness), image, warp, cv::MOTION_HOMOGRAPHY,
                                         cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-7),
                                         cv::noArray(), 5);
    } catch (const cv::Exception&) {
      return Error{ErrorCode::BadInput, "the colour checker's patch grid did not align with the photograph"};
    }
    if (round + 1 < kAlignmentRounds) {
      cv::Mat warped;
      cv::warpPerspective(image, warped, warp, size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
      brightness = raster.brightnessIn(warped);
    }
  }
  if (!(correlation >= kMinCorrelation)) {
    return Error{ErrorCode::BadInput, "the colour checker's patch grid correlates only " + std::to_string(correlation) +
                                          " with the photograph"};
  }
  cv::Mat warp64;
  warp.convertTo(warp64, CV_64F);
  const cv::Matx33d templateToImage(warp64.ptr<double>());
  const cv::Matx33d refined = templateToImage * templateToCard.inv();
  CheckerCornerRefinement out;
  out.correlation = correlation;
  for (std::size_t i = 0; i < 4; ++i) {
    const cv::Point2d p = apply(refined, card[i]);
    out.corners[i] = Eigen::Vector2d(p.x + 0.5, p.y + 0.5);
    out.shiftPx = std::max(out.shiftPx, (out.corners[i] - start[i]).norm());
  }
  if (!std::isfinite(out.shiftPx) || out.shiftPx > kMaxShiftPitches * grid.pitchMm * pxPerMm) {
    return Error{ErrorCode::BadInput, "aligning the colour checker's patch grid moved a corner " +
                                          std::to_string(out.shiftPx) + " px from mcc's: not the same card"};
  }
  return out;
}

}  // namespace

Status CheckerGrid::Check() const {
  if (!(pitchMm > 0) || !(patchMm > 0) || !(patchMm < pitchMm)) {
    return Error{ErrorCode::BadInput, "a colour checker's patches must be smaller than their pitch (both positive)"};
  }
  return {};
}

namespace detail {

Result<CheckerCornerRefinement> refineCheckerCorners(const cv::Mat& grey, const std::array<Eigen::Vector2d, 4>& start,
                                                     const CheckerGrid& grid, const Intrinsics* camera) {
  if (auto s = grid.Check(); !s) return s.error();
  RECTO_CHECK(grey.channels() == 1, "refineCheckerCorners needs a one-channel image");
  cv::Mat image;
  grey.convertTo(image, CV_32F);
  if (camera == nullptr) return alignGrid(image, start, grid);
  // Lens distortion bends the card's straight rows by pixels across the card: align in the
  // pinhole image of the same focal length, resampled around the card only.
  const double f = camera->focalLength();
  const Eigen::Vector2d centre(camera->width / 2.0, camera->height / 2.0);
  const auto toIdeal = [&](const Eigen::Vector2d& pixel) { return Eigen::Vector2d(f * camera->normalisedRay(pixel) + centre); };
  const auto fromIdeal = [&](const Eigen::Vector2d& ideal) {
    const Eigen::Vector2d ray = (ideal - centre) / f;
    return camera->project(Eigen::Vector3d(ray.x(), ray.y(), 1.0));
  };
  std::array<Eigen::Vector2d, 4> idealStart;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (std::size_t i = 0; i < 4; ++i) {
    idealStart[i] = toIdeal(start[i]);
    lo = lo.cwiseMin(idealStart[i]);
    hi = hi.cwiseMax(idealStart[i]);
  }
  const Eigen::Vector2d pad = 0.15 * (hi - lo) + Eigen::Vector2d::Constant(8.0);
  const Eigen::Vector2d origin = (lo - pad).array().floor().matrix();
  const Eigen::Vector2d extent = (hi + pad - origin).array().ceil().matrix();
  if (!(extent.x() > 0 && extent.y() > 0 && extent.x() < 4.0 * image.cols && extent.y() < 4.0 * image.rows)) {
    return Error{ErrorCode::BadInput, "the colour checker's corners are not a card in this photograph"};
  }
  cv::Mat mapX(int(extent.y()), int(extent.x()), CV_32F), mapY(mapX.size(), CV_32F);
  for (int r = 0; r < mapX.rows; ++r) {
    for (int c = 0; c < mapX.cols; ++c) {
      const Eigen::Vector2d p = fromIdeal(origin + Eigen::Vector2d(c + 0.5, r + 0.5));
      mapX.at<float>(r, c) = float(p.x() - 0.5);  // OpenCV's pixel centres
      mapY.at<float>(r, c) = float(p.y() - 0.5);
    }
  }
  cv::Mat crop;
  cv::remap(image, crop, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  for (auto& p : idealStart) p -= origin;
  auto aligned = alignGrid(crop, idealStart, grid);
  if (!aligned) return aligned;
  CheckerCornerRefinement out = *aligned;
  out.shiftPx = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    out.corners[i] = fromIdeal(aligned->corners[i] + origin);
    out.shiftPx = std::max(out.shiftPx, (out.corners[i] - start[i]).norm());
  }
  return out;
}

}  // namespace detail

Result<CheckerCornerRefinement> refineCheckerCorners(const std::filesystem::path& image,
                                                     const std::array<Eigen::Vector2d, 4>& start,
                                                     const CheckerGrid& grid, const Intrinsics* camera) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(image, ec)) return Error{ErrorCode::Io, "no photograph " + image.string()};
  const cv::Mat grey = cv::imread(image.string(), cv::IMREAD_GRAYSCALE);
  if (grey.empty()) return Error{ErrorCode::Io, "cannot read photograph " + image.string()};
  return detail::refineCheckerCorners(grey, start, grid, camera);
}

}  // namespace recto::reconstruct
