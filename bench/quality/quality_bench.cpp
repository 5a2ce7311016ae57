// bench_quality: issue 6's speed figure — computing all QA maps of a side (visibility and view
// selection, DPI and anisotropy per vertex in the most-weighted and the best camera, figures,
// histograms, worst regions, heat maps and the report) on a synthetic folio's true mesh and
// cameras. Target: ≤ 2 s for a 50k-triangle side.
// Usage: bench_quality FOLIO_DIR [--runs N] [--out DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "recto/core/memory_tuning.h"
#include "recto/mesh/mesh_io.h"
#include "recto/quality/effective_dpi.h"
#include "recto/quality/quality_files.h"
#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/sheet_texture.h"

using namespace recto;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();  // as the product's mains do: timings match the tools
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_quality FOLIO_DIR [--runs N] [--out DIR]\n");
    return 2;
  }
  const fs::path folio = argv[1];
  int runs = 3;
  fs::path out = fs::temp_directory_path() / "bench_quality";
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--runs") == 0) runs = std::max(1, std::atoi(argv[i + 1]));
    else if (std::strcmp(argv[i], "--out") == 0) out = argv[i + 1];
  }
  auto mesh = mesh::readMesh(folio / "truth" / "mesh.ply");
  auto model = reconstruct::readColmapModel(folio / "truth");
  if (!mesh || !model) {
    std::fprintf(stderr, "bench_quality: %s\n", (!mesh ? mesh.error() : model.error()).message.c_str());
    return 1;
  }
  std::vector<double> see, maps, files, total;
  for (int run = 0; run < runs; ++run) {
    const auto t0 = Clock::now();
    auto seen = reconstruct::seeSheet(mesh->V, mesh->F, model->cameras, {}, JobContext::none());
    if (!seen) {
      std::fprintf(stderr, "bench_quality: %s\n", seen.error().message.c_str());
      return 1;
    }
    see.push_back(since(t0));
    const auto t1 = Clock::now();
    const quality::DpiMaps dpi =
        quality::computeDpiMaps(mesh->V, seen->normals, model->cameras, seen->visibility, seen->views, 1.0);
    maps.push_back(since(t1));
    const auto t2 = Clock::now();
    auto written = quality::writeQualityFiles(*mesh, *model, *seen, 1.0, {}, {}, out);
    if (!written) {
      std::fprintf(stderr, "bench_quality: %s\n", written.error().message.c_str());
      return 1;
    }
    files.push_back(since(t2));
    // What `recto-cli quality` and the book's QA job do: visibility + the files (which compute
    // the maps themselves); the separate map timing above is that step alone.
    total.push_back(see.back() + files.back());
    if (dpi.dpi.size() != mesh->V.rows()) return 1;
  }
  std::printf("%s: %lld vertices, %lld triangles, %zu cameras; median of %d runs, seconds\n\n", folio.string().c_str(),
              static_cast<long long>(mesh->V.rows()), static_cast<long long>(mesh->F.rows()), model->cameras.size(), runs);
  std::printf("| step | seconds |\n|---|---:|\n");
  std::printf("| visibility (Embree) + view selection | %.3f |\n", median(see));
  std::printf("| DPI and anisotropy maps alone | %.3f |\n", median(maps));
  std::printf("| maps + figures + histograms + worst regions + PNGs + report (writeQualityFiles) | %.3f |\n",
              median(files));
  std::printf("| all QA of the side (target <= 2 s at 50k triangles) | %.3f |\n", median(total));
  return 0;
}
