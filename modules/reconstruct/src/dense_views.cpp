#include "recto/reconstruct/dense_views.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "recto/core/statistics.h"

namespace recto::reconstruct {
namespace {

bool sees(const Camera& camera, const Eigen::Vector3d& world, double* depth = nullptr) {
  const Eigen::Vector3d p = camera.rotation * world + camera.translation;
  if (p.z() <= 0) return false;
  const Eigen::Vector2d px = camera.intrinsics.project(p);
  if (depth != nullptr) *depth = p.z();
  return px.x() >= 0 && px.y() >= 0 && px.x() < camera.intrinsics.width && px.y() < camera.intrinsics.height;
}

// Median distance along `camera`'s axis to where it passes closest to the other cameras' axes.
double fallbackDepth(const std::vector<Camera>& cameras, std::size_t index) {
  const Eigen::Vector3d c = cameras[index].centre(), d = cameras[index].viewDirection();
  std::vector<double> along;
  for (std::size_t s = 0; s < cameras.size(); ++s) {
    if (s == index) continue;
    const Eigen::Vector3d c2 = cameras[s].centre(), d2 = cameras[s].viewDirection();
    const double b = d.dot(d2), denom = 1 - b * b;
    if (denom < 1e-6) continue;  // parallel axes meet nowhere
    const Eigen::Vector3d w = c - c2;
    const double t = (b * d2.dot(w) - d.dot(w)) / denom;
    if (t > 0) along.push_back(t);
  }
  if (!along.empty()) return quantile(along, 0.5);
  // No converging axes: the typical distance between cameras is the only scale there is.
  std::vector<double> distances;
  for (std::size_t s = 0; s < cameras.size(); ++s) {
    if (s != index) distances.push_back((cameras[s].centre() - c).norm());
  }
  return std::max(quantile(distances, 0.5), 1e-9);
}

// Weight of a source whose pixel covers `ratio` times the reference's at a sample (Goesele et
// al. 2007): a coarser source adds less detail to the match, by 1/ratio; a finer one is as good
// up to twice as fine, then its window shrinks to a few of the reference's pixels.
double resolutionWeight(double ratio) {
  if (!(ratio > 0) || !std::isfinite(ratio)) return 0;  // a camera without a focal length
  if (ratio > 1) return 1 / ratio;
  return ratio < 0.5 ? 2 * ratio : 1.0;
}

}  // namespace

std::vector<DenseViewPlan> planDenseViews(const SparseModel& model, int count, double minTriangulationAngleDeg,
                                          int maxImageSize) {
  RECTO_CHECK(count >= 1, "planDenseViews needs count >= 1");
  RECTO_CHECK(model.cameras.size() >= 2, "planDenseViews needs two cameras");
  const std::vector<Camera>& cameras = model.cameras;
  const double minAngle = minTriangulationAngleDeg * std::numbers::pi / 180;
  const double maxAngle = 60 * std::numbers::pi / 180, fullAngle = 10 * std::numbers::pi / 180;
  std::vector<DenseViewPlan> plans(cameras.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t r = 0; r < cameras.size(); ++r) {
    const Camera& ref = cameras[r];
    std::vector<Eigen::Vector3d> samples;
    std::vector<double> depths;  // along the reference's axis, one per sample
    for (const SparsePoint& point : model.points) {
      double depth = 0;
      if (sees(ref, point.position, &depth)) {
        samples.push_back(point.position);
        depths.push_back(depth);
      }
    }
    DenseViewPlan& plan = plans[r];
    if (samples.size() >= 8) {
      plan.minDepth = quantile(depths, 0.02) / 1.25;
      plan.maxDepth = quantile(depths, 0.98) * 1.25;
    } else {
      samples.clear();
      depths.clear();
      const double depth = fallbackDepth(cameras, r);
      plan.minDepth = 0.5 * depth;
      plan.maxDepth = 1.5 * depth;
      // Pinhole back-projection: lens distortion does not matter for choosing views.
      const Intrinsics& k = ref.intrinsics;
      const double f = k.focalLength();
      const Eigen::Matrix3d Rt = ref.R().transpose();
      const Eigen::Vector3d centre = ref.centre();
      for (int j = 0; j < 12; ++j) {
        for (int i = 0; i < 16; ++i) {
          const double x = (i + 0.5) * k.width / 16.0, y = (j + 0.5) * k.height / 12.0;
          const Eigen::Vector3d ray((x - k.width / 2.0) / f, (y - k.height / 2.0) / f, 1.0);
          samples.push_back(centre + Rt * (depth * ray));
          depths.push_back(depth);
        }
      }
    }
    const Eigen::Vector3d refCentre = ref.centre();
    // Focal lengths of the stereo images, each photograph downscaled on its own.
    const auto stereoFocal = [maxImageSize](const Intrinsics& k) {
      const int longest = std::max(k.width, k.height);
      const double scale = maxImageSize > 0 && longest > maxImageSize ? double(maxImageSize) / longest : 1.0;
      return k.focalLength() * scale;
    };
    const double refFocal = stereoFocal(ref.intrinsics);
    std::vector<std::pair<double, int>> scores;
    for (std::size_t s = 0; s < cameras.size(); ++s) {
      if (s == r) continue;
      const Eigen::Vector3d srcCentre = cameras[s].centre();
      const double srcFocal = stereoFocal(cameras[s].intrinsics);
      double score = 0;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const Eigen::Vector3d& x = samples[i];
        double srcDepth = 0;
        if (!sees(cameras[s], x, &srcDepth)) continue;
        const double cosAngle = (refCentre - x).normalized().dot((srcCentre - x).normalized());
        const double angle = std::acos(std::clamp(cosAngle, -1.0, 1.0));
        if (angle < minAngle || angle > maxAngle) continue;
        score += std::min(1.0, angle / fullAngle) * resolutionWeight((srcDepth / srcFocal) / (depths[i] / refFocal));
      }
      if (score > 0) scores.emplace_back(score, int(s));
    }
    std::sort(scores.begin(), scores.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    for (std::size_t k = 0; k < scores.size() && int(k) < count; ++k) plan.sources.push_back(scores[k].second);
  }
  return plans;
}

}  // namespace recto::reconstruct
