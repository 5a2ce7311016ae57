// bench_restore: how fast the restoration is on a synthetic folio — the first (cold) solve,
// adding one text line and re-solving (warm start; the target is ≤ 100 ms at 50k
// triangles), the same edit solved cold for reference, and the flattened raster at 600 DPI.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "recto/core/memory_tuning.h"
#include "recto/restore/flat_raster.h"
#include "recto/restore/restoration.h"
#include "recto/restore/restore_metrics.h"
#include "recto/synth/damage.h"
#include "recto/synth/page.h"
#include "recto/synth/sheet_mesh.h"

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "bench_restore: %s\n", what.c_str());
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();  // as the product's mains do: timings match the tools
  int triangles = 50000, runs = 5, rasterRuns = 1;
  std::uint64_t seed = 1;
  std::string preset = "crumpled";
  double dpi = 600;
  // The editor's options (RestoreOptions::forEditing) unless --continuation says otherwise.
  double continuationMm = recto::restore::RestoreOptions::forEditing().field.directionContinuationMm;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) die(a + " needs a value");
      return argv[++i];
    };
    if (a == "--triangles") {
      triangles = std::stoi(next());
    } else if (a == "--runs") {
      runs = std::max(1, std::stoi(next()));
    } else if (a == "--raster-runs") {
      rasterRuns = std::max(0, std::stoi(next()));
    } else if (a == "--seed") {
      seed = std::stoull(next());
    } else if (a == "--preset") {
      preset = next();
    } else if (a == "--dpi") {
      dpi = std::stod(next());
    } else if (a == "--continuation") {
      continuationMm = std::stod(next());
    } else {
      die("unknown option " + a +
          " (--triangles N --runs N --raster-runs N --seed N --preset P --dpi D --continuation MM)");
    }
  }
  using namespace recto;
  const auto parsed = synth::parsePreset(preset);
  if (!parsed) die("unknown preset " + preset);
  synth::DamageOptions damageOptions;
  damageOptions.preset = *parsed;
  const synth::DamageModel damage(damageOptions, seed);
  synth::PageOptions pageOptions;
  pageOptions.dpi = 100;  // the texture: its resolution does not change the raster's cost much
  auto page = synth::makePage(damage, pageOptions, seed);
  if (!page) die(page.error().message);
  synth::SheetMeshOptions meshOptions;
  meshOptions.targetTriangles = triangles;
  auto sheet = synth::makeSheetMesh(damage, meshOptions, seed);
  if (!sheet) die(sheet.error().message);
  restore::SyntheticTruth truth;
  truth.flat.resize(sheet->V.rows(), 2);
  truth.flat.col(0) = sheet->vertexScalars.at(synth::kFlatX);
  truth.flat.col(1) = sheet->vertexScalars.at(synth::kFlatY);
  for (const auto& l : page->lines) {
    if (l.kind != synth::LineKind::Text) continue;
    truth.baselines.push_back(l.baselineMm);
    truth.xHeightMm = l.xHeightMm;
  }
  for (const auto& g : page->glyphs) truth.glyphs.push_back({g.character, g.line, g.minMm, g.maxMm});
  truth.pageWidthMm = page->widthMm;
  truth.pageHeightMm = page->heightMm;
  auto all = restore::constraintsFromTruth(sheet->V, sheet->F, truth);
  if (!all) die(all.error().message);
  if (int(all->lines.size()) < runs + 2) die("too few lines for that many runs");
  // Withhold one line per run; each run adds one of them to the set and re-solves.
  restore::ConstraintSet base = *all;
  std::vector<restore::TextLine> withheld;
  base.lines.clear();
  for (std::size_t i = 0; i < all->lines.size(); ++i) {
    (i % 3 == 1 && int(withheld.size()) < runs ? withheld : base.lines).push_back(all->lines[i]);
  }
  std::printf("bench_restore: %s seed %llu, %lld vertices, %lld triangles, %zu lines (+%zu added one by one), %zu scale samples\n",
              preset.c_str(), static_cast<unsigned long long>(seed), static_cast<long long>(sheet->V.rows()),
              static_cast<long long>(sheet->F.rows()), base.lines.size(), withheld.size(), base.scales.size());

  auto t = Clock::now();
  restore::RestoreOptions restoreOptions = restore::RestoreOptions::forEditing();
  restoreOptions.field.directionContinuationMm = continuationMm;
  auto restorer = restore::Restorer::create(sheet->V, sheet->F, restoreOptions);
  if (!restorer) die(restorer.error().message);
  const double createMs = msSince(t);
  if (auto s = restorer->setConstraints(base); !s) die(s.error().message);
  t = Clock::now();
  auto first = restorer->solve();
  if (!first) die(first.error().message);
  const double firstMs = msSince(t);

  std::vector<double> warm, warmField, warmInversion, cold;
  restore::Restoration last = *first;
  for (const auto& line : withheld) {
    if (auto s = restorer->addLine(line); !s) die(s.error().message);
    t = Clock::now();
    auto r = restorer->solve();
    if (!r) die(r.error().message);
    warm.push_back(msSince(t));
    warmField.push_back(1000 * r->report.fieldSeconds);
    warmInversion.push_back(1000 * r->report.inversionSeconds);
    // Not warm-started when the new linear solution is already flip-free (taken as is, no
    // Newton iteration); otherwise a cold start means the warm one failed.
    if (!r->report.warmStart && r->report.iterations > 0) std::printf("  (run fell back to a cold start)\n");
    last = std::move(*r);
  }
  // Reference: the same final constraint set solved cold on a fresh Restorer.
  for (int i = 0; i < std::min(runs, 3); ++i) {
    auto fresh = restore::Restorer::create(sheet->V, sheet->F, restoreOptions);
    if (!fresh) die(fresh.error().message);
    if (auto s = fresh->setConstraints(restorer->constraints()); !s) die(s.error().message);
    t = Clock::now();
    auto r = fresh->solve();
    if (!r) die(r.error().message);
    cold.push_back(msSince(t));
  }

  std::vector<double> raster;
  long long rasterPixels = 0;
  if (rasterRuns > 0) {
    mesh::TriangleMesh textured;
    textured.V = sheet->V;
    textured.F = sheet->F;
    textured.TC.resize(sheet->V.rows(), 2);
    textured.TC.col(0) = truth.flat.col(0) / page->widthMm;
    textured.TC.col(1) = 1.0 - truth.flat.col(1).array() / page->heightMm;
    textured.FTC = sheet->F;
    restore::TextureImage texture;
    texture.width = page->width;
    texture.height = page->height;
    texture.rgb.resize(std::size_t(page->width) * page->height * 3);
    for (std::size_t p = 0; p < std::size_t(page->width) * page->height; ++p) {
      for (int c = 0; c < 3; ++c) texture.rgb[p * 3 + c] = page->rgba[p * 4 + c];
    }
    Eigen::MatrixX2d pageUv = last.uv;
    pageUv.col(1) = last.uv.col(1).maxCoeff() - last.uv.col(1).array();
    restore::FlatRasterOptions options;
    options.pixelsPerMm = dpi / 25.4;
    for (int i = 0; i < rasterRuns; ++i) {
      t = Clock::now();
      auto r = restore::renderFlatRaster(textured, texture, pageUv, options);
      if (!r) die(r.error().message);
      raster.push_back(msSince(t));
      rasterPixels = static_cast<long long>(r->width) * r->height;
    }
  }

  std::printf("\n| step | median ms | runs |\n|---|---:|---:|\n");
  std::printf("| Restorer::create (hole filling, frames, weights) | %.1f | 1 |\n", createMs);
  std::printf("| first solve (cold: fields + injective inversion) | %.1f | 1 |\n", firstMs);
  std::printf("| add one line + re-solve (warm) | %.1f | %zu |\n", median(warm), warm.size());
  // The slowest edit shows the occasional fresh fill-reducing order (flat_system.cpp).
  std::printf("|   slowest of these edits | %.1f | %zu |\n", warm.empty() ? 0.0 : *std::max_element(warm.begin(), warm.end()),
              warm.size());
  std::printf("|   of which γ field | %.1f | %zu |\n", median(warmField), warmField.size());
  std::printf("|   of which injective inversion | %.1f | %zu |\n", median(warmInversion), warmInversion.size());
  std::printf("| same constraints, cold solve on a fresh Restorer (reference) | %.1f | %zu |\n", median(cold), cold.size());
  if (!raster.empty()) {
    std::printf("| flattened raster at %.0f DPI (%.1f Mpx) | %.1f | %zu |\n", dpi, rasterPixels / 1e6, median(raster),
                raster.size());
  }
  std::printf("\nlast solve: %d flipped, min det %.3g, energy %.4g, %d Newton iterations\n", last.report.flipped,
              last.report.minDeterminant, last.report.energy, last.report.iterations);
  return 0;
}
