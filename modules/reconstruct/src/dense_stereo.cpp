#include "recto/reconstruct/dense_stereo.h"

#include <omp.h>

#include <chrono>
#include <string>

#include "dense_fusion.h"
#include "dense_image.h"
#include "dense_patchmatch.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/dense_views.h"

namespace recto::reconstruct {
namespace {

Status bad(const std::string& message) { return Error{ErrorCode::BadInput, "dense options: " + message}; }

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Error cancelled() { return Error{ErrorCode::Cancelled, "dense stereo was stopped"}; }

}  // namespace

Status DenseOptions::Check() const {
  if (maxImageSize < 32) return bad("maxImageSize must be at least 32 pixels");
  if (windowRadius < 1 || windowRadius > 15) return bad("windowRadius must be 1 to 15 pixels");
  if (windowStep < 1 || windowStep > windowRadius) return bad("windowStep must be 1 to windowRadius");
  if (!(bilateralSigmaGrey == 0 || bilateralSigmaGrey >= 1)) {
    return bad("bilateralSigmaGrey must be 0 (off) or at least 1 grey level");
  }
  if (iterations < 1) return bad("iterations must be at least 1");
  if (!(viewFacingSeedShare >= 0 && viewFacingSeedShare <= 1)) return bad("viewFacingSeedShare must be 0 to 1");
  if (neighbourViews < 1 || neighbourViews > 16) return bad("neighbourViews must be 1 to 16");
  if (!(minTriangulationAngleDeg >= 0 && minTriangulationAngleDeg < 60)) return bad("minTriangulationAngleDeg must be 0 to 60");
  if (bestViews < 1) return bad("bestViews must be at least 1");
  if (!(maxMatchingCost > 0 && maxMatchingCost <= 2)) return bad("maxMatchingCost must be in (0, 2]");
  // At or under maxMatchingCost the cap would let pixels that no source matches through.
  if (!((sourceCostCap > maxMatchingCost || sourceCostCap == 2) && sourceCostCap <= 2)) {
    return bad("sourceCostCap must be in (maxMatchingCost, 2], or 2 (no cap)");
  }
  if (minConsistentViews < 0 || minConsistentViews > neighbourViews) {
    return bad("minConsistentViews must be 0 to neighbourViews");
  }
  // 0 would keep a pixel that no map agrees with wherever a source sees something nearer.
  if (minConsistentViewsWhereHidden < 1) return bad("minConsistentViewsWhereHidden must be at least 1");
  if (!(maxDepthRelError > 0) || !(maxNormalAngleDeg > 0 && maxNormalAngleDeg <= 180) || !(maxReprojPx > 0)) {
    return bad("maxDepthRelError and maxReprojPx must be positive, maxNormalAngleDeg in (0, 180]");
  }
  if (!(voxelFootprints > 0)) return bad("voxelFootprints must be positive");
  if (threads < 0) return bad("threads must be 0 (all cores) or more");
  return {};
}

Result<DenseCloud> denseStereo(const SparseModel& model, const std::filesystem::path& imageFolder,
                               const DenseOptions& options, const JobContext& context) {
  if (Status s = options.Check(); !s) return s.error();
  if (model.cameras.size() < 2) {
    return Error{ErrorCode::BadInput, "dense stereo needs at least two registered images, the model has " +
                                          std::to_string(model.cameras.size())};
  }
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const std::size_t count = model.cameras.size();
  DenseStats stats;

  auto start = std::chrono::steady_clock::now();
  const std::vector<DenseViewPlan> plans =
      planDenseViews(model, options.neighbourViews, options.minTriangulationAngleDeg, options.maxImageSize);
  bool anyPair = false;
  for (const DenseViewPlan& plan : plans) anyPair = anyPair || !plan.sources.empty();
  if (!anyPair) {
    return Error{ErrorCode::BadInput, "dense stereo found no pair of images that see the same scene with at least " +
                                          std::to_string(options.minTriangulationAngleDeg) + "° between their rays"};
  }
  std::vector<dense::StereoImage> images(count);
  for (std::size_t c = 0; c < count; ++c) {
    if (context.stopRequested()) return cancelled();
    context.progress(0.1 * double(c) / double(count), "dense images");
    auto image = dense::loadStereoImage(model.cameras[c], imageFolder, options.maxImageSize);
    if (!image) return image.error();
    images[c] = std::move(image).value();
  }
  stats.loadSeconds = secondsSince(start);
  stats.stereoWidth = images[0].width;
  stats.stereoHeight = images[0].height;

  // The direction the side was photographed from: the mean of the directions from the scene
  // to the cameras, each the reverse of its optical axis. Cameras all round the scene have
  // none in common (a short mean): then no seeds face it.
  Eigen::Vector3d towardCameras = Eigen::Vector3d::Zero();
  for (const auto& image : images) towardCameras -= image.R.row(2).transpose();
  if (towardCameras.norm() > 0.3 * double(images.size())) towardCameras.normalize();
  else towardCameras.setZero();
  start = std::chrono::steady_clock::now();
  std::vector<dense::DepthMap> maps(count);
  for (std::size_t r = 0; r < count; ++r) {
    if (context.stopRequested()) return cancelled();
    context.progress(0.1 + 0.8 * double(r) / double(count), "dense stereo");
    if (plans[r].sources.empty()) continue;
    std::vector<const dense::StereoImage*> sources;
    for (int s : plans[r].sources) sources.push_back(&images[std::size_t(s)]);
    const std::uint64_t seed = options.seed * 0x9E3779B97F4A7C15ull + std::uint64_t(model.cameras[r].imageId);
    const Eigen::Vector3f facing = (images[r].R * towardCameras).cast<float>();
    if (!dense::patchMatch(images[r], sources, plans[r].minDepth, plans[r].maxDepth, facing, options, seed, threads,
                           context, maps[r])) {
      return cancelled();
    }
    for (float d : maps[r].depth) stats.depthPixels += d > 0 ? 1 : 0;
  }
  stats.stereoSeconds = secondsSince(start);

  if (context.stopRequested()) return cancelled();
  context.progress(0.9, "dense fusion");
  start = std::chrono::steady_clock::now();
  DenseCloud cloud = dense::fuseDepthMaps(images, maps, plans, options, threads);
  stats.fusionSeconds = secondsSince(start);
  stats.consistentPixels = cloud.stats.consistentPixels;
  stats.voxelSize = cloud.stats.voxelSize;
  cloud.stats = stats;
  context.progress(1.0, "dense fusion");
  return cloud;
}

Status writeDenseCloudPly(const std::filesystem::path& path, const DenseCloud& cloud) {
  RECTO_CHECK(cloud.normals.rows() == cloud.points.rows() && cloud.colours.rows() == cloud.points.rows() &&
                  cloud.views.size() == cloud.points.rows(),
              "DenseCloud attributes must have one row per point");
  mesh::TriangleMesh points;
  points.V = cloud.points;
  points.N = cloud.normals;
  points.C = cloud.colours;
  points.F.resize(0, 3);
  points.vertexScalars["views"] = cloud.views.cast<double>();
  return mesh::writePly(path, points);
}

}  // namespace recto::reconstruct
