#include "recto/restore/slant.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "image_ops.h"

namespace recto::restore {

Status SlantOptions::Check() const {
  if (!(window > 0) || !(step > 0)) return Error{ErrorCode::BadInput, "slant windows must have a positive length and step"};
  if (!(bandLow >= 0 && bandHigh > bandLow)) return Error{ErrorCode::BadInput, "the slant band must run upwards from the baseline"};
  if (!(maxLean > 0 && maxLean < 2)) return Error{ErrorCode::BadInput, "the slant search must lie within ±2 (tan of the lean)"};
  if (!(minInk >= 0 && minInk < 1) || !(minSharpness >= 0)) {
    return Error{ErrorCode::BadInput, "the slant ink fraction and sharpness must not be negative"};
  }
  return {};
}

namespace {

// One window of a line: the band's sample positions at lean 0 (base point and up vector per
// column) and how sharp the column profile of its ink is at a given lean.
class SlantWindow {
 public:
  SlantWindow(const GreyImage& image, std::vector<Eigen::Vector2d> base, Eigen::Vector2d along, double low, double high)
      : image_(image), base_(std::move(base)), along_(along), up_(along.y(), -along.x()) {
    for (double h = low; h <= high; h += 1.0) heights_.push_back(h);
  }

  [[nodiscard]] double inkFraction() const {
    double ink = 0;
    for (const auto& b : base_) {
      for (double h : heights_) ink += inkAt(b + h * up_);
    }
    return ink / double(base_.size() * heights_.size());
  }

  // Σ over columns of (profile − its mean)²: stems that line up make tall, narrow peaks.
  [[nodiscard]] double energy(double lean) const {
    const Eigen::Vector2d stem = up_ + lean * along_;
    std::vector<double> profile(base_.size(), 0.0);
    for (std::size_t i = 0; i < base_.size(); ++i) {
      for (double h : heights_) profile[i] += inkAt(base_[i] + h * stem);
    }
    double mean = 0;
    for (double p : profile) mean += p;
    mean /= double(profile.size());
    double e = 0;
    for (double p : profile) e += (p - mean) * (p - mean);
    return e;
  }

 private:
  [[nodiscard]] double inkAt(const Eigen::Vector2d& p) const { return std::max(0.0, 1.0 - image_.sample(p.x(), p.y())); }

  const GreyImage& image_;
  std::vector<Eigen::Vector2d> base_;
  Eigen::Vector2d along_, up_;
  std::vector<double> heights_;
};

// The lean of one window, or a negative sharpness when the window says nothing.
SlantDetection measure(const SlantWindow& window, const SlantOptions& options) {
  SlantDetection out;
  out.sharpness = -1;
  if (window.inkFraction() < options.minInk) return out;
  constexpr double kCoarse = 0.03, kFine = 0.005;
  std::vector<double> coarse;
  for (double lean = -options.maxLean; lean <= options.maxLean + 1e-9; lean += kCoarse) coarse.push_back(window.energy(lean));
  const auto best = std::max_element(coarse.begin(), coarse.end());
  const auto k = std::size_t(best - coarse.begin());
  if (k == 0 || k + 1 == coarse.size()) return out;  // the optimum lies beyond the search
  const double median = detail::median(coarse);
  if (!(median > 0)) return out;
  const double centre = -options.maxLean + double(k) * kCoarse;
  double bestLean = centre, bestEnergy = -1;
  for (double lean = centre - kCoarse; lean <= centre + kCoarse + 1e-9; lean += kFine) {
    const double e = window.energy(lean);
    if (e > bestEnergy) bestEnergy = e, bestLean = lean;
  }
  // Parabola through the best fine step and its neighbours.
  const double before = window.energy(bestLean - kFine), after = window.energy(bestLean + kFine);
  const double curvature = before - 2 * bestEnergy + after;
  if (curvature < 0) bestLean += 0.5 * kFine * (before - after) / curvature;
  out.lean = bestLean;
  out.sharpness = bestEnergy / median - 1;
  return out;
}

}  // namespace

std::vector<SlantDetection> detectSlants(const GreyImage& image, const std::vector<TracedBaseline>& lines,
                                         const WritingScale& scale, const SlantOptions& options) {
  RECTO_CHECK(options.Check().isOk(), "bad slant options");
  std::vector<SlantDetection> out;
  const double xh = scale.xHeightPx;
  if (!(xh > 0)) return out;
  const double length = options.window * xh, step = options.step * xh;
  for (const TracedBaseline& line : lines) {
    if (line.points.size() < 2) continue;
    const double x0 = line.points.front().x(), x1 = line.points.back().x();
    for (double start = x0; start + length <= x1; start += step) {
      std::vector<Eigen::Vector2d> base;
      detail::LineFit fit;
      for (double x = start; x <= start + length; x += 1.0) {
        const double y = baselineRowAt(line, x);
        if (!std::isfinite(y)) continue;
        base.emplace_back(x, y);
        fit.add(x, y);
      }
      if (fit.count() < 2) continue;
      const Eigen::Vector2d along = Eigen::Vector2d(1.0, fit.slope()).normalized();
      const double mid = start + 0.5 * length;
      const SlantWindow window(image, std::move(base), along, options.bandLow * xh, options.bandHigh * xh);
      SlantDetection d = measure(window, options);
      if (d.sharpness < options.minSharpness) continue;
      d.centrePx = Eigen::Vector2d(mid, fit.at(mid));
      d.alongPx = along;
      out.push_back(d);
    }
  }
  return out;
}

double surfaceLean(const SlantDetection& slant, const Eigen::Matrix2d& toSurface) {
  const Eigen::Vector2d up(slant.alongPx.y(), -slant.alongPx.x());
  const Eigen::Vector2d d = (toSurface * slant.alongPx).normalized();
  const Eigen::Vector2d stem = toSurface * (up + slant.lean * slant.alongPx);
  const double along = stem.dot(d);
  const double across = (stem - along * d).norm();
  return across > 0 ? along / across : 0.0;
}

}  // namespace recto::restore
