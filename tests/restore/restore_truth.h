#pragma once
// A synthetic folio made in memory for the restoration tests: the damaged sheet mesh and its
// page (no photographs, no atlas), with the truth in restore::SyntheticTruth form.
#include <gtest/gtest.h>

#include "recto/restore/restore_metrics.h"
#include "recto/synth/damage.h"
#include "recto/synth/page.h"
#include "recto/synth/sheet_mesh.h"

namespace recto::test {

struct TruthFolio {
  mesh::TriangleMesh sheet;
  synth::Page page;
  restore::SyntheticTruth truth;
};

/// The sheet (about `triangles` faces) and page (at `dpi`) of a folio of `preset` and `seed`.
inline TruthFolio makeTruthFolio(synth::Preset preset, std::uint64_t seed, int triangles, double dpi = 50) {
  synth::DamageOptions damageOptions;
  damageOptions.preset = preset;
  const synth::DamageModel damage(damageOptions, seed);
  synth::PageOptions pageOptions;
  pageOptions.dpi = dpi;
  auto page = synth::makePage(damage, pageOptions, seed);
  RECTO_CHECK(page.isOk(), page.isOk() ? "" : page.error().message);
  synth::SheetMeshOptions meshOptions;
  meshOptions.targetTriangles = triangles;
  auto sheet = synth::makeSheetMesh(damage, meshOptions, seed);
  RECTO_CHECK(sheet.isOk(), sheet.isOk() ? "" : sheet.error().message);
  TruthFolio folio{std::move(*sheet), std::move(*page), {}};
  restore::SyntheticTruth& t = folio.truth;
  t.flat.resize(folio.sheet.V.rows(), 2);
  t.flat.col(0) = folio.sheet.vertexScalars.at(synth::kFlatX);
  t.flat.col(1) = folio.sheet.vertexScalars.at(synth::kFlatY);
  for (const auto& l : folio.page.lines) {
    if (l.kind != synth::LineKind::Text) continue;
    t.baselines.push_back(l.baselineMm);
    t.xHeightMm = l.xHeightMm;
  }
  for (const auto& g : folio.page.glyphs) t.glyphs.push_back({g.character, g.line, g.minMm, g.maxMm});
  t.lineSpacingMm = folio.page.lineSpacingMm;
  t.pageWidthMm = folio.page.widthMm;
  t.pageHeightMm = folio.page.heightMm;
  const auto& m = folio.page.margins;
  t.textBlockMm << m.left, m.top, folio.page.widthMm - m.right, folio.page.heightMm - m.bottom;
  return folio;
}

}  // namespace recto::test
