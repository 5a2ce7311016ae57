// Renders the default crumpled folio (24 images at 1600 px, 300 DPI page, 50k triangles) and
// reports wall time, CPU time and peak memory per run, and the median over runs.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "recto/core/memory_tuning.h"
#include "recto/synth/synthesize.h"

namespace fs = std::filesystem;

namespace {
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();  // as the product's mains do: timings match the tools
  int runs = 1, threads = 2, images = 24, width = 1600;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (a == "--runs") runs = v;
    else if (a == "--threads") threads = v;
    else if (a == "--images") images = v;
    else if (a == "--width") width = v;
    else { std::fprintf(stderr, "usage: bench_synth [--runs N] [--threads N] [--images N] [--width PX]\n"); return 2; }
  }
  const fs::path root = fs::temp_directory_path() / "recto-bench-synth";
  std::vector<double> walls;
  for (int r = 0; r < runs; ++r) {
    fs::remove_all(root);
    fs::create_directories(root);
    recto::synth::SynthOptions o;  // defaults: crumpled, seed 1, 300 DPI, 50k triangles
    o.images = images;
    o.width = width;
    o.threads = threads;
    const double cpu0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    auto summary = recto::synth::synthesizeFolio(o, root / "folio");
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!summary) { std::fprintf(stderr, "bench_synth: %s\n", summary.error().message.c_str()); return 1; }
    walls.push_back(wall);
    std::printf("run %d: %.1f s wall, %.1f s CPU, %d images %dx%d, %lld triangles, page %dx%d, median %.0f DPI\n", r + 1, wall,
                cpuSeconds() - cpu0, summary->images, summary->width, summary->height, static_cast<long long>(summary->faces),
                summary->pageWidth, summary->pageHeight, summary->medianDpi);
    std::fflush(stdout);
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::sort(walls.begin(), walls.end());
  std::printf("median %.1f s over %d run(s) on %d threads (target < 120 s); peak memory %.0f MB (ru_maxrss)\n",
              walls[walls.size() / 2], runs, threads, double(u.ru_maxrss) / 1024.0);
  fs::remove_all(root);
  return 0;
}
