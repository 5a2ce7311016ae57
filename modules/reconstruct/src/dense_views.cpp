#include "recto/reconstruct/dense_views.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace recto::reconstruct {
namespace {

bool sees(const Camera& camera, const Eigen::Vector3d& world, double* depth = nullptr) {
  const Eigen::Vector3d p = camera.rotation * world + camera.translation;
  if (p.z() <= 0) return false;
  const Eigen::Vector2d px = camera.intrinsics.project(p);
  if (depth != nullptr) *depth = p.z();
  return px.x() >= 0 && px.y() >= 0 && px.x() < camera.intrinsics.width && px.y() < camera.intrinsics.height;
}

double percentile(std::vector<double> values, double q) {
  const auto k = std::size_t(std::clamp(q * double(values.size() - 1), 0.0, double(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + long(k), values.end());
  return values[k];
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
  if (!along.empty()) return percentile(along, 0.5);
  // No converging axes: the typical distance between cameras is the only scale there is.
  std::vector<double> distances;
  for (std::size_t s = 0; s < cameras.size(); ++s) {
    if (s != index) distances.push_back((cameras[s].centre() - c).norm());
  }
  return std::max(percentile(distances, 0.5), 1e-9);
}

// Fewer sparse points than this in a reference image say too little about where it looks.
constexpr std::size_t kMinSamples = 8;

}  // namespace

std::vector<DenseViewPlan> planDenseViews(const SparseModel& model, int count, double minTriangulationAngleDeg,
                                          int coverViews) {
  RECTO_CHECK(count >= 1, "planDenseViews needs count >= 1");
  RECTO_CHECK(coverViews >= 1, "planDenseViews needs coverViews >= 1");
  RECTO_CHECK(model.cameras.size() >= 2, "planDenseViews needs two cameras");
  const std::vector<Camera>& cameras = model.cameras;
  const double minAngle = minTriangulationAngleDeg * std::numbers::pi / 180;
  const double maxAngle = 60 * std::numbers::pi / 180, fullAngle = 10 * std::numbers::pi / 180;
  // Which cameras observe each sparse point, where the model has tracks.
  std::unordered_map<int, int> cameraOfImage;
  for (std::size_t c = 0; c < cameras.size(); ++c) cameraOfImage[cameras[c].imageId] = int(c);
  std::vector<std::vector<int>> observedBy(cameras.size());  // per camera: its points
  std::vector<std::vector<int>> observers(model.points.size());  // per point: its cameras
  for (std::size_t i = 0; i < model.points.size(); ++i) {
    for (int imageId : model.points[i].trackImageIds) {
      auto it = cameraOfImage.find(imageId);
      if (it == cameraOfImage.end()) continue;
      observers[i].push_back(it->second);
    }
    // One observation per camera, should a track name an image twice.
    std::sort(observers[i].begin(), observers[i].end());
    observers[i].erase(std::unique(observers[i].begin(), observers[i].end()), observers[i].end());
    for (int c : observers[i]) observedBy[std::size_t(c)].push_back(int(i));
  }
  std::vector<DenseViewPlan> plans(cameras.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t r = 0; r < cameras.size(); ++r) {
    const Camera& ref = cameras[r];
    // Samples, and for each the cameras that see it: its track where there is one, else every
    // camera whose frustum holds it.
    std::vector<Eigen::Vector3d> samples;
    std::vector<const std::vector<int>*> sampleObservers;
    std::vector<double> depths;
    const bool tracked = observedBy[r].size() >= kMinSamples;
    if (tracked) {
      for (int i : observedBy[r]) {
        double depth = 0;
        if (!sees(ref, model.points[std::size_t(i)].position, &depth)) continue;
        samples.push_back(model.points[std::size_t(i)].position);
        sampleObservers.push_back(&observers[std::size_t(i)]);
        depths.push_back(depth);
      }
    } else {
      for (const SparsePoint& point : model.points) {
        double depth = 0;
        if (sees(ref, point.position, &depth)) {
          samples.push_back(point.position);
          depths.push_back(depth);
        }
      }
    }
    DenseViewPlan& plan = plans[r];
    if (samples.size() >= kMinSamples) {
      plan.minDepth = percentile(depths, 0.02) / 1.25;
      plan.maxDepth = percentile(depths, 0.98) * 1.25;
    } else {
      samples.clear();
      sampleObservers.clear();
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
        }
      }
    }
    // w(θ) of every candidate at every sample (0 where it does not see the sample).
    const Eigen::Vector3d refCentre = ref.centre();
    const std::size_t n = samples.size();
    std::vector<std::vector<float>> weight(cameras.size(), std::vector<float>(n, 0.0f));
    auto weigh = [&](std::size_t s, std::size_t x) {
      const double cosAngle = (refCentre - samples[x]).normalized().dot((cameras[s].centre() - samples[x]).normalized());
      const double angle = std::acos(std::clamp(cosAngle, -1.0, 1.0));
      if (angle >= minAngle && angle <= maxAngle) weight[s][x] = float(std::min(1.0, angle / fullAngle));
    };
    for (std::size_t x = 0; x < n; ++x) {
      if (!sampleObservers.empty()) {
        for (int s : *sampleObservers[x]) {
          if (std::size_t(s) != r) weigh(std::size_t(s), x);
        }
        continue;
      }
      for (std::size_t s = 0; s < cameras.size(); ++s) {
        if (s != r && sees(cameras[s], samples[x])) weigh(s, x);
      }
    }
    // Greedy: each pick scores the samples that have fewer than `coverViews` sources in full and
    // the others at kCoveredShare, so a part of the image that few views see (under a fold's
    // flap) gets its sources once the rest has enough.
    constexpr double kCoveredShare = 0.1;
    std::vector<int> covered(n, 0);
    std::vector<char> chosen(cameras.size(), 0);
    while (int(plan.sources.size()) < count) {
      double bestGain = 0;
      int best = -1;
      for (std::size_t s = 0; s < cameras.size(); ++s) {
        if (s == r || chosen[s]) continue;
        double gain = 0;
        for (std::size_t x = 0; x < n; ++x) gain += weight[s][x] * (covered[x] < coverViews ? 1.0 : kCoveredShare);
        if (gain > bestGain) {
          bestGain = gain;
          best = int(s);
        }
      }
      if (best < 0) break;
      chosen[std::size_t(best)] = 1;
      plan.sources.push_back(best);
      for (std::size_t x = 0; x < n; ++x) covered[x] += weight[std::size_t(best)][x] > 0;
    }
  }
  return plans;
}

}  // namespace recto::reconstruct
