#include "dense_fusion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace recto::reconstruct::dense {
namespace {

struct FusedSample {
  Eigen::Vector3d position, normal, colour;
  int views = 0;
};

// Median depth over the pixels that have one, divided by the focal length: the size of one
// pixel on the surface.
double pixelFootprint(const StereoImage& image, const DepthMap& map) {
  std::vector<float> depths;
  for (std::size_t p = 0; p < map.depth.size(); p += 7) {
    if (map.depth[p] > 0) depths.push_back(map.depth[p]);
  }
  if (depths.empty()) return 0;
  std::nth_element(depths.begin(), depths.begin() + long(depths.size() / 2), depths.end());
  return double(depths[depths.size() / 2]) / (0.5 * (image.K(0, 0) + image.K(1, 1)));
}

}  // namespace

DenseCloud fuseDepthMaps(const std::vector<StereoImage>& images, const std::vector<DepthMap>& maps,
                         const std::vector<DenseViewPlan>& plans, const DenseOptions& options, int threads) {
  const double cosMaxNormal = std::cos(options.maxNormalAngleDeg * std::numbers::pi / 180);
  const double maxReproj2 = options.maxReprojPx * options.maxReprojPx;
  std::vector<std::vector<FusedSample>> perImage(images.size());
  std::vector<double> footprints;
  for (std::size_t r = 0; r < images.size(); ++r) {
    if (maps[r].width == 0) continue;
    const double footprint = pixelFootprint(images[r], maps[r]);
    if (footprint > 0) footprints.push_back(footprint);
  }
  DenseCloud cloud;
  if (footprints.empty()) return cloud;
  std::nth_element(footprints.begin(), footprints.begin() + long(footprints.size() / 2), footprints.end());
  const double voxel = options.voxelFootprints * footprints[footprints.size() / 2];
  cloud.stats.voxelSize = voxel;

  for (std::size_t r = 0; r < images.size(); ++r) {
    const DepthMap& map = maps[r];
    if (map.width == 0) continue;
    const StereoImage& ref = images[r];
    const Eigen::Matrix3d refRt = ref.R.transpose();
    std::vector<std::vector<FusedSample>> rows(std::size_t(map.height));
#pragma omp parallel for schedule(dynamic, 8) num_threads(threads)
    for (int y = 0; y < map.height; ++y) {
      for (int x = 0; x < map.width; ++x) {
        const std::size_t p = std::size_t(y) * map.width + x;
        if (map.depth[p] <= 0) continue;
        const Eigen::Vector3d cameraPoint = double(map.depth[p]) * (ref.Kinv * Eigen::Vector3d(x, y, 1));
        const Eigen::Vector3d world = refRt * (cameraPoint - ref.t);
        const Eigen::Vector3d normal = refRt * map.normal[p].cast<double>();
        FusedSample sample{world, normal, Eigen::Vector3d::Zero(), 1};
        for (int ch = 0; ch < 3; ++ch) sample.colour(ch) = ref.rgb[3 * p + ch];
        // Sources whose depth there is another surface: nearer (it hides the point) or farther
        // (the source sees through the point, which is then not on a surface).
        int hiding = 0, seeingThrough = 0;
        for (int s : plans[r].sources) {
          const DepthMap& other = maps[std::size_t(s)];
          if (other.width == 0) continue;
          const StereoImage& src = images[std::size_t(s)];
          const Eigen::Vector3d inSource = src.R * world + src.t;
          if (inSource.z() <= 0) continue;
          const Eigen::Vector2d q = src.project(inSource);
          const int qx = int(std::lround(q.x())), qy = int(std::lround(q.y()));
          if (qx < 0 || qy < 0 || qx >= other.width || qy >= other.height) continue;
          const std::size_t sp = std::size_t(qy) * other.width + qx;
          const double sourceDepth = other.depth[sp];
          if (sourceDepth <= 0) continue;
          if (std::abs(inSource.z() - sourceDepth) > options.maxDepthRelError * sourceDepth) {
            ++(sourceDepth < inSource.z() ? hiding : seeingThrough);
            continue;
          }
          const Eigen::Vector3d sourceNormal = src.R.transpose() * other.normal[sp].cast<double>();
          if (sourceNormal.dot(normal) < cosMaxNormal) continue;
          const Eigen::Vector3d sourceWorld =
              src.R.transpose() * (sourceDepth * (src.Kinv * Eigen::Vector3d(qx, qy, 1)) - src.t);
          const Eigen::Vector3d back = ref.R * sourceWorld + ref.t;
          if (back.z() <= 0 || (ref.project(back) - Eigen::Vector2d(x, y)).squaredNorm() > maxReproj2) continue;
          sample.position += sourceWorld;
          sample.normal += sourceNormal;
          for (int ch = 0; ch < 3; ++ch) sample.colour(ch) += src.rgb[3 * sp + ch];
          ++sample.views;
        }
        const int agreeing = sample.views - 1;
        const bool hidden = hiding > 0 && seeingThrough == 0 && agreeing >= options.minConsistentViewsWhereHidden;
        if (agreeing < options.minConsistentViews && !hidden) continue;
        sample.position /= sample.views;
        sample.colour /= sample.views;
        sample.normal.normalize();
        rows[std::size_t(y)].push_back(sample);
      }
    }
    for (auto& row : rows) perImage[r].insert(perImage[r].end(), row.begin(), row.end());
  }

  // Voxel merge: every voxel's samples become one point (means of position, normal, colour).
  std::unordered_map<std::uint64_t, std::size_t> cells;
  std::vector<FusedSample> merged;
  std::vector<int> counts;
  for (const auto& samples : perImage) {
    cloud.stats.consistentPixels += std::int64_t(samples.size());
    for (const FusedSample& s : samples) {
      auto cell = [&](int k) { return std::uint64_t(std::int64_t(std::floor(s.position(k) / voxel)) + (1 << 20)) & 0x1FFFFF; };
      const std::uint64_t key = cell(0) | (cell(1) << 21) | (cell(2) << 42);
      auto [it, inserted] = cells.try_emplace(key, merged.size());
      if (inserted) {
        merged.push_back(s);
        counts.push_back(1);
      } else {
        FusedSample& m = merged[it->second];
        m.position += s.position;
        m.normal += s.normal;
        m.colour += s.colour;
        m.views = std::max(m.views, s.views);
        ++counts[it->second];
      }
    }
  }
  const auto n = Eigen::Index(merged.size());
  cloud.points.resize(n, 3);
  cloud.normals.resize(n, 3);
  cloud.colours.resize(n, 3);
  cloud.views.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const FusedSample& m = merged[std::size_t(i)];
    const double count = counts[std::size_t(i)];
    cloud.points.row(i) = (m.position / count).transpose();
    cloud.normals.row(i) = m.normal.normalized().transpose();
    for (int ch = 0; ch < 3; ++ch) cloud.colours(i, ch) = std::uint8_t(std::lround(std::clamp(m.colour(ch) / count, 0.0, 255.0)));
    cloud.views(i) = m.views;
  }
  return cloud;
}

}  // namespace recto::reconstruct::dense
