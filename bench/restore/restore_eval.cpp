// bench_restore_eval: issue 7's metric table for one synthetic folio. Restores truth/folio.obj
// with automatic constraints (and, for reference, with constraints derived from the truth), runs
// the global LSCM of the same mesh, and measures all three against truth/mesh.ply's flat_x/flat_y
// and page.json (restore_metrics.h). Three reference rows, without constraints, show what the
// Jacobian model can reach at best. Usage: bench_restore_eval FOLIO_DIR
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "recto/core/memory_tuning.h"
#include "recto/mesh/mesh_io.h"
#include "recto/restore/auto_constraints.h"
#include "recto/restore/fill_holes.h"
#include "recto/restore/flat_raster.h"
#include "recto/restore/restoration.h"
#include "recto/restore/restore_metrics.h"
#include <Eigen/LU>

#include "recto/param/injective.h"
#include "recto/param/triangle_frames.h"

namespace fs = std::filesystem;
using namespace recto;

namespace {

void row(const char* method, const restore::RestoreMetrics& m, double seconds) {
  std::printf("| %-22s | %6.2f %% | %6.2f %% | %7.3f | %7.3f | %6.2f %% | %5d | %6.1f |\n", method, m.rmsErrorPercentWidth,
              m.textBlockRmsErrorPercentWidth, m.baselineRmsXHeight, m.parallelismDeg, m.xHeightCv * 100, m.flipped,
              seconds);
}

int fail(const std::string& what, const Error& e) {
  std::cerr << "bench_restore_eval: " << what << ": " << e.message << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();  // as the product's mains do: timings match the tools
  if (argc < 2) {
    std::cerr << "usage: bench_restore_eval FOLIO_DIR\n";
    return 2;
  }
  const fs::path folio = argv[1];
  auto truth = restore::readSyntheticTruth(folio / "truth");
  if (!truth) return fail("truth", truth.error());
  auto mesh = mesh::readObj(folio / "truth" / "folio.obj");
  if (!mesh) return fail("mesh", mesh.error());
  auto texture = restore::loadTexture(*mesh, folio / "truth");
  if (!texture) return fail("texture", texture.error());

  std::printf("%s: %lld triangles\n\n", folio.string().c_str(), static_cast<long long>(mesh->F.rows()));
  std::printf("| method                 | RMS/width | text block | baselines (xh) | parallel (°) | x-height CV | flipped | s |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  auto t0 = std::chrono::steady_clock::now();
  Eigen::MatrixX2d lscmUv;
  auto lscm = restore::measureLscm(mesh->V, mesh->F, *truth, &lscmUv);
  if (!lscm) return fail("LSCM", lscm.error());
  row("global LSCM", *lscm, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  struct Source {
    const char* name;
    bool automatic;
  };
  for (const Source source : {Source{"Recto, --auto", true}, Source{"Recto, truth constraints", false}}) {
    t0 = std::chrono::steady_clock::now();
    Result<restore::ConstraintSet> set = source.automatic
                                             ? restore::detectConstraints(*mesh, *texture)
                                             : restore::constraintsFromTruth(mesh->V, mesh->F, *truth);
    if (!set) {
      std::printf("| %-22s | failed: %s |\n", source.name, set.error().message.c_str());
      continue;
    }
    auto restorer = restore::Restorer::create(mesh->V, mesh->F);
    if (!restorer) return fail("restorer", restorer.error());
    if (auto s = restorer->setConstraints(*set); !s) {
      std::printf("| %-22s | refused: %s |\n", source.name, s.error().message.c_str());
      continue;
    }
    auto solved = restorer->solve();
    if (!solved) {
      std::printf("| %-22s | failed: %s |\n", source.name, solved.error().message.c_str());
      continue;
    }
    auto metrics = restore::measureRestoration(mesh->F, solved->uv, *truth);
    if (!metrics) return fail("metrics", metrics.error());
    row(source.name, *metrics, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::printf("|   (%zu lines, %zu verticals, %zu scale samples) |\n", set->lines.size(), set->verticals.size(), set->scales.size());
  }
  // The model's reach, without any constraint: the inversion of the true Jacobians (a check
  // of the inversion: ~0), and of the true field seen through the model R(γ) diag(α, β) of
  // jacobian_field.h, which has no shear (the best any estimate of α, β, γ can do).
  {
    auto filled = restore::fillHoles(mesh->V, mesh->F);
    if (!filled) return fail("holes", filled.error());
    const auto frames = param::triangleFrames(mesh->V, *filled);
    Eigen::MatrixX2d up = truth->flat;  // v up, as the solvers map
    up.col(1) = -up.col(1);
    const auto exact = param::mapJacobians(frames, *filled, up);
    // Exact inside the text block, the model outside: what knowing the writing's region
    // perfectly (shear included) leaves to the unwritten margins.
    std::vector<Eigen::Matrix2d> model(exact.size()), exactInBlock(exact.size());
    const auto& block = truth->textBlockMm;
    for (std::size_t t = 0; t < exact.size(); ++t) {
      const Eigen::Matrix2d D = exact[t].inverse();  // surface per page
      const double alpha = D.col(0).norm(), beta = D.col(1).norm();
      const Eigen::Vector2d d = D.col(0) / alpha;
      Eigen::Matrix2d J;
      J << alpha * d, beta * Eigen::Vector2d(-d.y(), d.x());
      model[t] = J.inverse();
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (int k = 0; k < 3; ++k) c += truth->flat.row((*filled)(Eigen::Index(t), k)).transpose() / 3.0;
      const bool inBlock = c.x() >= block[0] && c.y() >= block[1] && c.x() <= block[2] && c.y() <= block[3];
      exactInBlock[t] = inBlock ? exact[t] : model[t];
    }
    const std::pair<const char*, const std::vector<Eigen::Matrix2d>*> references[] = {
        {"true Jacobians", &exact}, {"true α, β, γ (model)", &model}, {"true J in text block", &exactInBlock}};
    for (const auto& [name, targets] : references) {
      t0 = std::chrono::steady_clock::now();
      auto solved = param::injectiveInversion(mesh->V, *filled, *targets, {});
      if (!solved) return fail("inversion", solved.error());
      auto metrics = restore::measureRestoration(mesh->F, solved->uv, *truth);
      if (!metrics) return fail("metrics", metrics.error());
      row(name, *metrics, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  return 0;
}
