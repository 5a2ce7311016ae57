// bench_restore_eval: issue 7's metric table for one synthetic folio. Restores truth/folio.obj
// with automatic constraints (and, for reference, with constraints derived from the truth), runs
// the global LSCM of the same mesh, and measures all three against truth/mesh.ply's flat_x/flat_y
// and page.json (restore_metrics.h). Three reference rows, without constraints, show what the
// Jacobian model can reach at best. Usage: bench_restore_eval FOLIO_DIR [MAP_DIR] (with MAP_DIR,
// each restoration's error after the similarity as a heat map over the page, MAP_DIR/*.ppm).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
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
#include <Eigen/Geometry>

namespace fs = std::filesystem;
using namespace recto;

namespace {

void row(const char* method, const restore::RestoreMetrics& m, double seconds) {
  std::printf("| %-22s | %6.2f %% | %6.2f %% | %7.3f | %7.3f | %6.2f %% | %5d | %6.1f |\n", method, m.rmsErrorPercentWidth,
              m.textBlockRmsErrorPercentWidth, m.baselineRmsXHeight, m.parallelismDeg, m.xHeightCv * 100, m.flipped,
              seconds);
}

// Writes the per-vertex error after the best similarity as a PPM heat map over the true page
// (2 mm per pixel; black 0, red 2.5 mm, yellow ≥ 5 mm), for seeing where a method goes wrong.
void writeErrorMap(const fs::path& path, const Eigen::MatrixX2d& uv, const restore::SyntheticTruth& truth) {
  Eigen::MatrixX2d page = uv;
  page.col(1) = -page.col(1);
  const Eigen::Matrix3d S = Eigen::umeyama(page.transpose(), truth.flat.transpose(), true);
  const int w = int(truth.pageWidthMm / 2) + 1, h = int(truth.pageHeightMm / 2) + 1;
  std::vector<double> sum(std::size_t(w * h), 0.0), count(sum.size(), 0.0);
  for (Eigen::Index i = 0; i < uv.rows(); ++i) {
    const Eigen::Vector2d t = truth.flat.row(i).transpose();
    const Eigen::Vector2d a = S.topLeftCorner<2, 2>() * page.row(i).transpose() + S.topRightCorner<2, 1>();
    const int x = std::clamp(int(t.x() / 2), 0, w - 1), y = std::clamp(int(t.y() / 2), 0, h - 1);
    sum[std::size_t(y * w + x)] += (a - t).norm();
    count[std::size_t(y * w + x)] += 1;
  }
  std::FILE* f = std::fopen(path.string().c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P6\n%d %d\n255\n", w, h);
  for (std::size_t p = 0; p < sum.size(); ++p) {
    const double e = count[p] > 0 ? sum[p] / count[p] / 5.0 : -1;
    const unsigned char rgb[3] = {e < 0 ? (unsigned char)40 : (unsigned char)(255 * std::clamp(2 * e, 0.0, 1.0)),
                                  e < 0 ? (unsigned char)60 : (unsigned char)(255 * std::clamp(2 * e - 1, 0.0, 1.0)),
                                  (unsigned char)(e < 0 ? 90 : 0)};
    std::fwrite(rgb, 1, 3, f);
  }
  std::fclose(f);
}

int fail(const std::string& what, const Error& e) {
  std::cerr << "bench_restore_eval: " << what << ": " << e.message << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();  // as the product's mains do: timings match the tools
  if (argc < 2) {
    std::cerr << "usage: bench_restore_eval FOLIO_DIR [MAP_DIR]\n";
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

  auto filled = restore::fillHoles(mesh->V, mesh->F);
  if (!filled) return fail("holes", filled.error());
  const auto frames = param::triangleFrames(mesh->V, *filled);
  Eigen::MatrixX2d up = truth->flat;  // v up, as the solvers map
  up.col(1) = -up.col(1);
  const auto exact = param::mapJacobians(frames, *filled, up);
  // The true shear and α/β of face t.
  const auto trueShearAt = [&](std::size_t t) {
    const Eigen::Matrix2d D = exact[t].inverse();  // surface per page, v up
    return restore::trueShear({D(0, 0), D(1, 0), 0.0}, {D(0, 1), D(1, 1), 0.0});
  };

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
    if (argc > 2) writeErrorMap(fs::path(argv[2]) / (source.automatic ? "auto.ppm" : "truth.ppm"), solved->uv, *truth);
    std::printf("|   (%zu lines, %zu verticals, %zu scale samples) |\n", set->lines.size(), set->verticals.size(), set->scales.size());
    // Slant samples against the true shear: a sample's lean should be s + h·α/β for the
    // hand's lean h; fit h (median) and report the rest.
    std::vector<std::array<double, 3>> slants;  // lean, true s, α/β
    for (const auto& sample : set->scales) {
      if (sample.kind != restore::ScaleSample::Kind::Slant) continue;
      const auto shear = trueShearAt(std::size_t(sample.at.face));
      slants.push_back({sample.lean, shear.shear, shear.ratio});
    }
    {
      std::vector<double> ratios;
      for (const auto& sample : set->scales) {
        if (sample.kind != restore::ScaleSample::Kind::Letter) continue;
        ratios.push_back(trueShearAt(std::size_t(sample.at.face)).ratio);
      }
      // What the letters cannot give: they measure α/β relative to a template cut from this
      // sheet, taken as isotropic on the median (jacobian_field.h).
      if (!ratios.empty()) {
        std::nth_element(ratios.begin(), ratios.begin() + std::ptrdiff_t(ratios.size() / 2), ratios.end());
        std::printf("|   median true α/β at the letters %.4f |\n", ratios[ratios.size() / 2]);
      }
    }
    if (!slants.empty()) {
      std::vector<double> hands;
      for (const auto& [lean, s, ratio] : slants) hands.push_back((lean - s) / ratio);
      std::nth_element(hands.begin(), hands.begin() + std::ptrdiff_t(hands.size() / 2), hands.end());
      const double h = hands[hands.size() / 2];
      double err = 0, spread = 0, mean = 0;
      for (const auto& [lean, s, ratio] : slants) mean += s / double(slants.size());
      for (const auto& [lean, s, ratio] : slants) {
        err += std::pow(lean - h * ratio - s, 2);
        spread += std::pow(s - mean, 2);
      }
      std::printf("|   slant: %zu samples, hand lean %.4f fitted (set: %.4f), shear error RMS %.4f, true shear mean %.4f, sd %.4f |\n",
                  slants.size(), h, set->handLean, std::sqrt(err / double(slants.size())), mean,
                  std::sqrt(spread / double(slants.size())));
    }
  }
  // The model's reach, without any constraint: the inversion of the true Jacobians (a check
  // of the inversion: ~0), and of the true field seen through the model R(γ) diag(α, β) of
  // jacobian_field.h, which has no shear (the best any estimate of α, β, γ can do).
  {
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
