// Runs denseStereo with the TRUE cameras of a synthetic folio (default: the set, 24
// photographs at 1600 px) and reports per-stage times, point count, peak memory and accuracy
// against the true sheet (median and 95th percentile distance, normals, coverage). With
// --model, the cameras and sparse points are a run's sparse/ instead (in the run's frame, so
// there is no accuracy report; bench_remesh and bench_reconstruct_eval measure the result).
//   bench_dense FOLIO [--runs N] [--threads N] [--max-image-size PX] [--iterations N] [--min-consistent N] [--min-consistent-hidden N] [--window-radius PX] [--window-step PX] [--bilateral SIGMA]
//               [--model DIR] [--ply OUT.ply]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "dense_truth.h"
#include "recto/core/memory_tuning.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/dense_stereo.h"
#include "recto/reconstruct/dense_views.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();  // as the product's mains do: timings match the tools
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_dense FOLIO [--runs N] [--threads N] [--max-image-size PX] [--iterations N] [--min-consistent N] [--min-consistent-hidden N] [--window-radius PX] [--window-step PX] [--bilateral SIGMA] [--neighbours N] [--best-views N] [--source-cost-cap C] [--max-depth-rel-error R] [--max-normal-angle DEG] [--max-reproj PX] [--max-cost C] [--facing-share S] [--cap-unjudged 0|1] [--model DIR] [--ply OUT] [--print-plans 1]\n");
    return 2;
  }
  const fs::path folio = argv[1];
  int runs = 1;
  std::string ply;
  bool printPlans = false;
  fs::path modelFolder = folio / "truth";
  recto::reconstruct::DenseOptions options;
  options.threads = 2;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--runs") runs = std::atoi(argv[i + 1]);
    else if (a == "--threads") options.threads = std::atoi(argv[i + 1]);
    else if (a == "--max-image-size") options.maxImageSize = std::atoi(argv[i + 1]);
    else if (a == "--iterations") options.iterations = std::atoi(argv[i + 1]);
    else if (a == "--min-consistent") options.minConsistentViews = std::atoi(argv[i + 1]);
    else if (a == "--window-radius") options.windowRadius = std::atoi(argv[i + 1]);
    else if (a == "--window-step") options.windowStep = std::atoi(argv[i + 1]);
    else if (a == "--bilateral") options.bilateralSigmaGrey = std::atof(argv[i + 1]);
    else if (a == "--min-consistent-hidden") options.minConsistentViewsWhereHidden = std::atoi(argv[i + 1]);
    else if (a == "--neighbours") options.neighbourViews = std::atoi(argv[i + 1]);
    else if (a == "--source-cost-cap") options.sourceCostCap = std::atof(argv[i + 1]);
    else if (a == "--best-views") options.bestViews = std::atoi(argv[i + 1]);
    else if (a == "--max-depth-rel-error") options.maxDepthRelError = std::atof(argv[i + 1]);
    else if (a == "--max-normal-angle") options.maxNormalAngleDeg = std::atof(argv[i + 1]);
    else if (a == "--max-reproj") options.maxReprojPx = std::atof(argv[i + 1]);
    else if (a == "--max-cost") options.maxMatchingCost = std::atof(argv[i + 1]);
    else if (a == "--facing-share") options.viewFacingSeedShare = std::atof(argv[i + 1]);
    else if (a == "--cap-unjudged") options.capSourcesThatCannotJudge = std::atoi(argv[i + 1]) != 0;
    else if (a == "--model") modelFolder = argv[i + 1];
    else if (a == "--ply") ply = argv[i + 1];
    else if (a == "--print-plans") printPlans = std::atoi(argv[i + 1]) != 0;
    else { std::fprintf(stderr, "bench_dense: unknown option %s\n", a.c_str()); return 2; }
  }
  auto model = recto::reconstruct::readColmapModel(modelFolder);
  const bool trueCameras = modelFolder == folio / "truth";
  auto truth = recto::mesh::readPly(folio / "truth" / "mesh.ply");
  if (!model || !truth) {
    std::fprintf(stderr, "bench_dense: %s\n", (!model ? model.error() : truth.error()).message.c_str());
    return 1;
  }
  if (auto s = options.Check(); !s) {
    std::fprintf(stderr, "bench_dense: %s\n", s.error().message.c_str());
    return 2;
  }
  if (printPlans) {
    const auto plans = recto::reconstruct::planDenseViews(*model, options.neighbourViews, options.minTriangulationAngleDeg,
                                                          options.maxImageSize);
    for (std::size_t i = 0; i < plans.size(); ++i) {
      std::printf("%s: depth %.0f-%.0f, sources", model->cameras[i].imageName.c_str(), plans[i].minDepth, plans[i].maxDepth);
      for (int s : plans[i].sources) std::printf(" %s", model->cameras[std::size_t(s)].imageName.c_str());
      std::printf("\n");
    }
  }
  std::vector<double> walls;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    auto cloud = recto::reconstruct::denseStereo(*model, folio / "images", options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!cloud) { std::fprintf(stderr, "bench_dense: %s\n", cloud.error().message.c_str()); return 1; }
    walls.push_back(wall);
    const auto& s = cloud->stats;
    std::printf("run %d: %.1f s wall (load %.1f s, stereo %.1f s, fusion %.1f s); %zu images at %dx%d, %d threads\n", r + 1, wall,
                s.loadSeconds, s.stereoSeconds, s.fusionSeconds, model->cameras.size(), s.stereoWidth, s.stereoHeight,
                options.threads);
    std::printf("  %lld depth pixels, %lld consistent, %lld fused points (voxel %.3f mm)\n",
                static_cast<long long>(s.depthPixels), static_cast<long long>(s.consistentPixels),
                static_cast<long long>(cloud->points.rows()), s.voxelSize);
    if (trueCameras) {
      const auto a = recto::reconstruct::test::evaluateCloud(*cloud, truth->V, truth->F, model->cameras, 1 + options.minConsistentViews);
      std::printf("  over the sheet: %d points, distance median %.3f mm, 95%% %.3f mm, within 1 mm %.1f%%; normals median %.1f deg, "
                  "within 15 deg %.1f%%;\n  coverage (point within 2 mm) %.1f%% of the sheet seen by >= %d cameras, %.1f%% of that seen by >= 2\n",
                  a.evaluated, a.medianDistance, a.p95Distance, 100 * a.within1mm, a.medianNormalDeg, 100 * a.normalsWithin15,
                  100 * a.coverage, 1 + options.minConsistentViews, 100 * a.coverageTwoViews);
    }
    std::fflush(stdout);
    if (!ply.empty() && r == 0) {
      if (auto w = recto::reconstruct::writeDenseCloudPly(ply, *cloud); !w) std::fprintf(stderr, "bench_dense: %s\n", w.error().message.c_str());
    }
  }
  if (walls.empty()) return 0;  // --runs 0: the plans only
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::sort(walls.begin(), walls.end());
  std::printf("median %.1f s over %d run(s) (budget ~240 s on 2 cores); peak memory %.0f MB (ru_maxrss)\n",
              walls[walls.size() / 2], runs, double(u.ru_maxrss) / 1024.0);
  return 0;
}
