#include "dense_patchmatch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace recto::reconstruct::dense {
namespace {

constexpr float kInvalidCost = 2.0f;
/// Windows whose luminance varies less than this (standard deviation, grey levels) carry no
/// texture to match: black velvet, blown highlights. Their pixels get no depth.
constexpr float kMinWindowSigma = 1.0f;
/// Views whose hypothesis plane is seen at more than this from the reference ray are implausible.
constexpr float kMaxNormalToRayCos = 0.087f;  // cos 85°
constexpr float kMinNormalToBackCos = 0.17f;  // cos 80°: how far random planes may turn from the camera

/// A small, fast generator (SplitMix64); one per image row and half-sweep, so results do not
/// depend on how rows are spread over threads.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  float uniform() { return float(next() >> 40) * (1.0f / 16777216.0f); }
  /// Standard normal (Box–Muller).
  float gaussian() {
    const float u = std::max(uniform(), 1e-7f), v = uniform();
    return std::sqrt(-2.0f * std::log(u)) * std::cos(2.0f * std::numbers::pi_v<float> * v);
  }

 private:
  std::uint64_t state_;
};

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  Random r(a * 0x100000001B3ull ^ b);
  return r.next();
}

/// A reference pixel's window: each sample's weight, and weight × grey level.
struct ReferenceWindow {
  explicit ReferenceWindow(int samples) : weight(std::size_t(samples)), weighted(std::size_t(samples)) {}
  std::vector<float> weight, weighted;
  float weightSum = 0, mean = 0, centred = 0;  ///< Σw, weighted mean, Σw(v − mean)²
};

// The reference→source transfer for planes: H = A + B·mᵀ, with A = K_s R K_r⁻¹, B = K_s t,
// m = K_r⁻ᵀ n / (nᵀX) for the plane through X with normal n (reference camera coordinates).
struct SourceTransfer {
  const StereoImage* image = nullptr;
  Eigen::Matrix3f A;
  Eigen::Vector3f B;
};

class PatchMatcher {
 public:
  PatchMatcher(const StereoImage& ref, const std::vector<const StereoImage*>& sources, double minDepth,
               double maxDepth, const DenseOptions& options)
      : ref_(ref),
        minDepth_(float(minDepth)),
        maxDepth_(float(maxDepth)),
        radius_(options.windowRadius),
        step_(options.windowStep),
        bestViews_(std::max(1, std::min<int>(options.bestViews, int(sources.size())))),
        sourceCostCap_(float(options.sourceCostCap)),
        capUnjudged_(options.capSourcesThatCannotJudge) {
    for (int d = -radius_; d <= radius_; d += step_) offsets_.push_back(d);
    samples_ = int(offsets_.size() * offsets_.size());
    if (options.bilateralSigmaGrey > 0) {
      greyFalloff_ = float(0.5 / (options.bilateralSigmaGrey * options.bilateralSigmaGrey));
      const float spatialFalloff = 0.5f / float(radius_ * radius_);
      for (int dy : offsets_) {
        for (int dx : offsets_) spatialWeight_.push_back(std::exp(-float(dx * dx + dy * dy) * spatialFalloff));
      }
    }
    for (const StereoImage* s : sources) {
      const Eigen::Matrix3d R = s->R * ref.R.transpose();
      const Eigen::Vector3d t = s->t - R * ref.t;
      SourceTransfer transfer;
      transfer.image = s;
      transfer.A = (s->K * R * ref.Kinv).cast<float>();
      transfer.B = (s->K * t).cast<float>();
      sources_.push_back(transfer);
    }
    fx_ = float(ref.K(0, 0));
    fy_ = float(ref.K(1, 1));
    cx_ = float(ref.K(0, 2));
    cy_ = float(ref.K(1, 2));
  }

  [[nodiscard]] int samples() const { return samples_; }

  /// Viewing ray of a pixel, z = 1.
  [[nodiscard]] Eigen::Vector3f ray(int x, int y) const { return {(float(x) - cx_) / fx_, (float(y) - cy_) / fy_, 1.0f}; }

  /// Gathers the reference window of (x, y) with its sample weights; false when the window
  /// leaves the image or has no texture.
  bool gatherWindow(int x, int y, ReferenceWindow& window) const {
    if (x < radius_ || y < radius_ || x >= ref_.width - radius_ || y >= ref_.height - radius_) return false;
    const float centre = ref_.at(x, y);
    float weightSum = 0, sum = 0, sum2 = 0;
    int k = 0;
    for (int dy : offsets_) {
      for (int dx : offsets_) {
        const float v = ref_.at(x + dx, y + dy);
        const float d = v - centre;
        const float w = greyFalloff_ > 0 ? spatialWeight_[std::size_t(k)] * std::exp(-d * d * greyFalloff_) : 1.0f;
        window.weight[std::size_t(k)] = w;
        window.weighted[std::size_t(k)] = w * v;
        ++k;
        weightSum += w;
        sum += w * v;
        sum2 += w * v * v;
      }
    }
    if (!std::isfinite(sum)) return false;
    window.weightSum = weightSum;
    window.mean = sum / weightSum;
    window.centred = sum2 - weightSum * window.mean * window.mean;
    return window.centred >= weightSum * kMinWindowSigma * kMinWindowSigma;
  }

  /// 1 − NCC averaged over the best source views, for the plane of `normal` through the pixel's
  /// ray at `depth`; kInvalidCost when no view can judge it.
  float cost(int x, int y, float depth, const Eigen::Vector3f& normal, const ReferenceWindow& window) const {
    const Eigen::Vector3f r = ray(x, y);
    const float c = depth * normal.dot(r);
    if (!(c < 0) || -normal.dot(r) < kMaxNormalToRayCos * r.norm()) return kInvalidCost;
    const Eigen::Vector3f m(normal.x() / (fx_ * c), normal.y() / (fy_ * c),
                            (normal.z() - normal.x() * cx_ / fx_ - normal.y() * cy_ / fy_) / c);
    std::array<float, 16> costs;
    const int views = int(std::min<std::size_t>(sources_.size(), costs.size()));
    const float n = window.weightSum;
    bool judged = false;  // some source could compute an NCC
    for (int v = 0; v < views; ++v) {
      const SourceTransfer& s = sources_[std::size_t(v)];
      const Eigen::Matrix3f H = s.A + s.B * m.transpose();
      const Eigen::Vector3f h0 = H.col(0), h1 = H.col(1);
      const Eigen::Vector3f centre = H * Eigen::Vector3f(float(x), float(y), 1.0f);
      float sum = 0, sum2 = 0, cross = 0;
      int k = 0;
      bool inside = true;
      for (int dy : offsets_) {
        const Eigen::Vector3f row = centre + float(dy) * h1;
        for (int dx : offsets_) {
          const Eigen::Vector3f q = row + float(dx) * h0;
          if (q.z() <= 0) {
            inside = false;
            break;
          }
          const float invZ = 1.0f / q.z();
          const float value = s.image->sample(q.x() * invZ, q.y() * invZ);
          const float weighted = window.weight[std::size_t(k)] * value;
          sum += weighted;
          sum2 += weighted * value;
          cross += value * window.weighted[std::size_t(k)];
          ++k;
        }
        if (!inside) break;
      }
      costs[std::size_t(v)] = kInvalidCost;
      if (!inside || !std::isfinite(sum)) continue;
      const float mean = sum / n;
      const float centred = sum2 - n * mean * mean;
      if (centred < n * kMinWindowSigma * kMinWindowSigma) continue;
      const float ncc = (cross - n * mean * window.mean) / std::sqrt(centred * window.centred);
      costs[std::size_t(v)] = std::clamp(1.0f - ncc, 0.0f, sourceCostCap_);
      judged = true;
    }
    // A source that cannot judge the plane (it falls outside its photograph, or on a flat
    // patch there) counts as a source that sees another surface: at most the cap. Then one
    // good match can keep a pixel that the other sources do not see at all.
    if (capUnjudged_) {
      if (!judged) return kInvalidCost;
      for (int v = 0; v < views; ++v) costs[std::size_t(v)] = std::min(costs[std::size_t(v)], sourceCostCap_);
    }
    std::partial_sort(costs.begin(), costs.begin() + bestViews_, costs.begin() + views);
    float total = 0;
    for (int v = 0; v < bestViews_; ++v) total += costs[std::size_t(v)];
    return total / float(bestViews_);
  }

  /// A random unit normal facing the camera along `r`, at most 80° from the reverse ray.
  static Eigen::Vector3f randomNormal(const Eigen::Vector3f& r, Random& random) {
    const Eigen::Vector3f back = -r.normalized();
    for (int attempt = 0; attempt < 16; ++attempt) {
      Eigen::Vector3f n(random.gaussian(), random.gaussian(), random.gaussian());
      if (n.squaredNorm() < 1e-8f) continue;
      n.normalize();
      if (n.dot(back) < 0) n = -n;
      if (n.dot(back) > kMinNormalToBackCos) return n;
    }
    return back;
  }

  /// `n` turned by a random amount of about `sigma` radians, still facing the camera.
  static Eigen::Vector3f perturbNormal(const Eigen::Vector3f& n, const Eigen::Vector3f& r, float sigma, Random& random) {
    const Eigen::Vector3f back = -r.normalized();
    Eigen::Vector3f p = n + sigma * Eigen::Vector3f(random.gaussian(), random.gaussian(), random.gaussian());
    p.normalize();
    return p.dot(back) > kMinNormalToBackCos ? p : n;
  }

  [[nodiscard]] float minDepth() const { return minDepth_; }
  [[nodiscard]] float maxDepth() const { return maxDepth_; }

 private:
  const StereoImage& ref_;
  float minDepth_, maxDepth_;
  int radius_, step_, bestViews_;
  float sourceCostCap_;
  bool capUnjudged_;
  std::vector<int> offsets_;
  int samples_ = 0;
  float greyFalloff_ = 0;              ///< 1/2σ² of the bilateral grey weight; 0: off
  std::vector<float> spatialWeight_;  ///< the bilateral distance weight per sample
  std::vector<SourceTransfer> sources_;
  float fx_ = 1, fy_ = 1, cx_ = 0, cy_ = 0;
};

}  // namespace

bool patchMatch(const StereoImage& ref, const std::vector<const StereoImage*>& sources, double minDepth,
                double maxDepth, const Eigen::Vector3f& facing, const DenseOptions& options, std::uint64_t seed,
                int threads, const JobContext& context, DepthMap& map) {
  RECTO_CHECK(!sources.empty() && minDepth > 0 && maxDepth > minDepth, "patchMatch needs sources and a depth range");
  const PatchMatcher matcher(ref, sources, minDepth, maxDepth, options);
  const int w = ref.width, h = ref.height;
  map.width = w;
  map.height = h;
  map.depth.assign(std::size_t(w) * h, 0.0f);
  map.normal.assign(std::size_t(w) * h, Eigen::Vector3f(0, 0, -1));
  map.cost.assign(std::size_t(w) * h, kInvalidCost);
  const float range = matcher.maxDepth() - matcher.minDepth();
  const int samples = matcher.samples();

  const float facingShare = facing.squaredNorm() > 0.5f ? float(options.viewFacingSeedShare) : 0.0f;
  // Random initialisation of every pixel with a matchable window.
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
  for (int y = 0; y < h; ++y) {
    Random random(mix(seed, std::uint64_t(y)));
    ReferenceWindow window(samples);
    for (int x = 0; x < w; ++x) {
      if (!matcher.gatherWindow(x, y, window)) continue;
      const std::size_t p = std::size_t(y) * w + x;
      const Eigen::Vector3f r = matcher.ray(x, y);
      map.depth[p] = matcher.minDepth() + range * random.uniform();
      map.normal[p] = PatchMatcher::randomNormal(r, random);
      if (facingShare > 0 && random.uniform() < facingShare) {
        const Eigen::Vector3f n = PatchMatcher::perturbNormal(facing, r, 0.15f, random);
        if (n.dot(-r.normalized()) > kMinNormalToBackCos) map.normal[p] = n;
      }
      map.cost[p] = matcher.cost(x, y, map.depth[p], map.normal[p], window);
    }
  }

  constexpr std::array<std::array<int, 2>, 4> directions = {{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    // Refinement scales shrink with every iteration: coarse jumps across the depth range,
    // then fine steps relative to the depth, and normal turns.
    const float scale = std::pow(0.5f, float(iteration));
    const float coarse = 0.25f * scale * range, fine = 0.01f * scale, turn = 0.3f * scale;
    for (int colour = 0; colour < 2; ++colour) {
      if (context.stopRequested()) return false;
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
      for (int y = 0; y < h; ++y) {
        Random random(mix(mix(seed, std::uint64_t(y)), std::uint64_t(2 * iteration + colour + 1)));
        ReferenceWindow window(samples);
        for (int x = (y + colour) % 2; x < w; x += 2) {
          const std::size_t p = std::size_t(y) * w + x;
          if (map.depth[p] <= 0) continue;
          if (!matcher.gatherWindow(x, y, window)) continue;
          const Eigen::Vector3f r = matcher.ray(x, y);
          float bestCost = map.cost[p], bestDepth = map.depth[p];
          Eigen::Vector3f bestNormal = map.normal[p];
          auto tryHypothesis = [&](float depth, const Eigen::Vector3f& normal) {
            if (!(depth >= matcher.minDepth() && depth <= matcher.maxDepth())) return;
            // Propagation spreads one plane over a region; a neighbour's copy of the plane this
            // pixel already holds costs what it costs now.
            if (normal == bestNormal && std::abs(depth - bestDepth) <= 1e-6f * bestDepth) return;
            const float c = matcher.cost(x, y, depth, normal, window);
            if (c < bestCost) {
              bestCost = c;
              bestDepth = depth;
              bestNormal = normal;
            }
          };
          // Propagation: the best opposite-colour neighbour in each direction, its plane
          // intersected with this pixel's ray.
          for (const auto& d : directions) {
            std::size_t best = 0;
            float neighbourCost = std::numeric_limits<float>::max();
            for (int distance : {1, 3, 5}) {
              const int nx = x + d[0] * distance, ny = y + d[1] * distance;
              if (nx < 0 || ny < 0 || nx >= w || ny >= h) break;
              const std::size_t q = std::size_t(ny) * w + nx;
              if (map.depth[q] > 0 && map.cost[q] < neighbourCost) {
                neighbourCost = map.cost[q];
                best = q + 1;
              }
            }
            if (best == 0) continue;
            const std::size_t q = best - 1;
            const int nx = int(q % std::size_t(w)), ny = int(q / std::size_t(w));
            const Eigen::Vector3f& n = map.normal[q];
            const float denominator = n.dot(r);
            if (denominator >= 0) continue;
            tryHypothesis(map.depth[q] * n.dot(matcher.ray(nx, ny)) / denominator, n);
          }
          // Random refinement around the current best.
          const float depth = bestDepth;
          const Eigen::Vector3f normal = bestNormal;
          tryHypothesis(depth + coarse * (2 * random.uniform() - 1), normal);
          tryHypothesis(depth * (1 + fine * (2 * random.uniform() - 1)), PatchMatcher::perturbNormal(normal, r, turn, random));
          tryHypothesis(depth, PatchMatcher::perturbNormal(normal, r, turn, random));
          map.cost[p] = bestCost;
          map.depth[p] = bestDepth;
          map.normal[p] = bestNormal;
        }
      }
    }
  }
  const float maxCost = float(options.maxMatchingCost);
  for (std::size_t p = 0; p < map.depth.size(); ++p) {
    if (map.cost[p] > maxCost) map.depth[p] = 0;
  }
  return true;
}

}  // namespace recto::reconstruct::dense
