// The restoration solve against synthetic truth with truth-derived constraints: the issue's
// numbers, the comparison with LSCM, adversarial constraints and incremental edits.
#include "recto/restore/restoration.h"
#include "recto/restore/flat_raster.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "recto/param/poisson.h"
#include "restore_truth.h"

namespace recto::restore {
namespace {

using test::makeTruthFolio;

void expectIssueNumbers(synth::Preset preset, std::uint64_t seed) {
  const auto folio = makeTruthFolio(preset, seed, 20000);
  auto constraints = constraintsFromTruth(folio.sheet.V, folio.sheet.F, folio.truth);
  ASSERT_TRUE(constraints.isOk()) << constraints.error().message;
  ASSERT_GT(constraints->lines.size(), 20u);
  ASSERT_GT(constraints->scales.size(), 200u);
  auto restorer = Restorer::create(folio.sheet.V, folio.sheet.F);
  ASSERT_TRUE(restorer.isOk()) << restorer.error().message;
  ASSERT_TRUE(restorer->setConstraints(*constraints).isOk());
  auto restored = restorer->solve();
  ASSERT_TRUE(restored.isOk()) << restored.error().message;
  EXPECT_EQ(restored->report.flipped, 0);
  EXPECT_GT(restored->report.minDeterminant, 0);
  EXPECT_GE(restored->report.filledHoles, 1);  // the presets burn holes: they were closed
  auto recto = measureRestoration(folio.sheet.F, restored->uv, folio.truth);
  ASSERT_TRUE(recto.isOk()) << recto.error().message;
  auto lscm = measureLscm(folio.sheet.V, folio.sheet.F, folio.truth);
  ASSERT_TRUE(lscm.isOk()) << lscm.error().message;
 std::cout << synth::presetName(preset) << " seed " << seed << ": recto RMS " << recto->rmsErrorPercentWidth
            << " % (text block " << recto->textBlockRmsErrorPercentWidth << " %, scale " << recto->similarityScale << "), baselines " << recto->baselineRmsXHeight << " xh (worst "
            << recto->worstBaselineXHeight << "), parallel " << recto->parallelismDeg << " deg, x-height CV "
            << recto->xHeightCv << "; LSCM RMS " << lscm->rmsErrorPercentWidth << " % (text block "
            << lscm->textBlockRmsErrorPercentWidth << " %), baselines "
            << lscm->baselineRmsXHeight << " xh, CV " << lscm->xHeightCv << "; solve " << restored->report.totalSeconds
            << " s\n";
  // Inside the text block the writing measures the deformation: the issue's 0.5 %. Over the
  // whole sheet the burnt margins (no writing, shrink down to 0.45) are extrapolated from the
  // text, so the whole-sheet error is larger; it is bounded here and reported.
  EXPECT_LE(recto->textBlockRmsErrorPercentWidth, preset == synth::Preset::Crumpled ? 0.5 : 0.75);
  EXPECT_LE(recto->rmsErrorPercentWidth, 2.5);
  EXPECT_LT(recto->rmsErrorPercentWidth, lscm->rmsErrorPercentWidth);
  EXPECT_LE(recto->baselineRmsXHeight, 0.1);
  EXPECT_LE(recto->xHeightCv, 0.05);
  EXPECT_EQ(recto->flipped, 0);
  // The map comes out in page millimetres: the alignment hardly rescales it.
  EXPECT_NEAR(recto->similarityScale, 1.0, 0.03);
  EXPECT_NEAR(restored->report.restoredXHeightMm, folio.truth.xHeightMm, 1e-6 * folio.truth.xHeightMm);
  // LSCM keeps the shrinkage: its baselines bend and its letters vary in size.
  EXPECT_GT(lscm->textBlockRmsErrorPercentWidth, recto->textBlockRmsErrorPercentWidth);
  EXPECT_GT(lscm->baselineRmsXHeight, 20.0 * recto->baselineRmsXHeight);
  EXPECT_GT(lscm->xHeightCv, 3.0 * recto->xHeightCv);
}

TEST(Restoration, ShrunkFolioWithTruthConstraintsMeetsTheIssue) { expectIssueNumbers(synth::Preset::Shrunk, 2); }

TEST(Restoration, CrumpledFolioWithTruthConstraintsMeetsTheIssue) { expectIssueNumbers(synth::Preset::Crumpled, 3); }

TEST(Restoration, ContradictoryLinesGiveAnErrorOrAFlipFreeMap) {
  const auto folio = makeTruthFolio(synth::Preset::Shrunk, 4, 8000);
  auto constraints = constraintsFromTruth(folio.sheet.V, folio.sheet.F, folio.truth);
  ASSERT_TRUE(constraints.isOk());
  // Each adversarial line joins the start of one true baseline to the end of one three lines
  // further down, so "share v" contradicts the true lines crossing it.
  const auto& lines = constraints->lines;
  ASSERT_GT(lines.size(), 10u);
  for (std::size_t i = 0; i + 3 < lines.size(); i += 4) {
    TextLine bad;
    bad.id = "contradiction-" + std::to_string(i);
    bad.origin = Origin::User;
    bad.points = {lines[i].points.front(), lines[i + 3].points.back()};
    constraints->lines.push_back(bad);
  }
  auto restorer = Restorer::create(folio.sheet.V, folio.sheet.F);
  ASSERT_TRUE(restorer.isOk());
  ASSERT_TRUE(restorer->setConstraints(*constraints).isOk());
  auto restored = restorer->solve();
  if (restored.isOk()) {
    EXPECT_EQ(restored->report.flipped, 0);
    EXPECT_EQ(param::countFlipped(folio.sheet.F, restored->uv), 0);
    EXPECT_GT(restored->report.minDeterminant, 0);
  } else {
    EXPECT_EQ(restored.error().code, ErrorCode::BadInput) << restored.error().message;
    EXPECT_NE(restored.error().message.find("without folding"), std::string::npos) << restored.error().message;
  }
}

TEST(Restoration, AddingALineChangesTheMapAndMatchesASolveFromScratch) {
  const auto folio = makeTruthFolio(synth::Preset::Crumpled, 5, 8000);
  auto all = constraintsFromTruth(folio.sheet.V, folio.sheet.F, folio.truth);
  ASSERT_TRUE(all.isOk());
  ConstraintSet partial = *all;
  partial.lines.clear();
  for (std::size_t i = 0; i < all->lines.size(); i += 4) partial.lines.push_back(all->lines[i]);
  const TextLine added = all->lines[2];
  ConstraintSet complete = partial;
  complete.lines.push_back(added);

  auto editor = Restorer::create(folio.sheet.V, folio.sheet.F);
  ASSERT_TRUE(editor.isOk());
  ASSERT_TRUE(editor->setConstraints(partial).isOk());
  auto before = editor->solve();
  ASSERT_TRUE(before.isOk()) << before.error().message;
  ASSERT_TRUE(editor->addLine(added).isOk());
  EXPECT_FALSE(editor->addLine(added).isOk());  // duplicate id
  auto after = editor->solve();
  ASSERT_TRUE(after.isOk()) << after.error().message;
  EXPECT_EQ(after->report.lines, int(complete.lines.size()));

  auto scratch = Restorer::create(folio.sheet.V, folio.sheet.F);
  ASSERT_TRUE(scratch.isOk());
  ASSERT_TRUE(scratch->setConstraints(complete).isOk());
  auto fresh = scratch->solve();
  ASSERT_TRUE(fresh.isOk()) << fresh.error().message;
  EXPECT_FALSE(fresh->report.warmStart);

  const double changed = (after->uv - before->uv).rowwise().norm().maxCoeff();
  const double mismatch = (after->uv - fresh->uv).rowwise().norm().maxCoeff();
  std::cout << "energies: before " << before->report.energy << " after " << after->report.energy << " (warm "
            << after->report.warmStart << ") scratch " << fresh->report.energy << "\n";
  std::cout << "adding a line moved vertices by up to " << changed << " mm; warm vs scratch " << mismatch << " mm\n";
  EXPECT_GT(changed, 0.01);
  EXPECT_LT(mismatch, 0.01);
  // The added line's points now share v.
  double vmin = 1e300, vmax = -1e300;
  for (const auto& p : added.points) {
    const auto f = folio.sheet.F.row(p.face);
    double v = 0;
    for (int c = 0; c < 3; ++c) v += p.barycentric[c] * after->uv(f[c], 1);
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
  }
  EXPECT_LT(vmax - vmin, 1e-6);

  // Removing it again returns to the first map.
  ASSERT_TRUE(editor->removeLine(added.id).isOk());
  auto back = editor->solve();
  ASSERT_TRUE(back.isOk());
  EXPECT_LT((back->uv - before->uv).rowwise().norm().maxCoeff(), 0.01);
}

// The text block's left edge as a margin: the restored page holds its points on one u, and
// whether a vertical is listed top to bottom or bottom to top changes nothing (its sense is
// taken from the lines).
TEST(Restoration, AMarginIsStraightWhicheverWayItIsListed) {
  const auto folio = makeTruthFolio(synth::Preset::Shrunk, 2, 8000);
  auto constraints = constraintsFromTruth(folio.sheet.V, folio.sheet.F, folio.truth);
  ASSERT_TRUE(constraints.isOk());
  const FlatLocator locator(folio.truth.flat, folio.sheet.F);
  Vertical margin;
  margin.id = "left";
  for (double y = folio.truth.textBlockMm[1]; y <= folio.truth.textBlockMm[3]; y += 10) {
    if (auto p = locator.locate({folio.truth.textBlockMm[0], y})) margin.points.push_back(*p);
  }
  ASSERT_GE(margin.points.size(), 10u);
  Eigen::MatrixX2d maps[2];
  for (int reversed = 0; reversed < 2; ++reversed) {
    ConstraintSet set = *constraints;
    set.verticals = {margin};
    if (reversed) std::reverse(set.verticals[0].points.begin(), set.verticals[0].points.end());
    auto restorer = Restorer::create(folio.sheet.V, folio.sheet.F);
    ASSERT_TRUE(restorer.isOk());
    ASSERT_TRUE(restorer->setConstraints(set).isOk());
    auto restored = restorer->solve();
    ASSERT_TRUE(restored.isOk()) << restored.error().message;
    EXPECT_EQ(restored->report.flipped, 0);
    double lo = 1e9, hi = -1e9;
    for (const auto& p : margin.points) {
      const double u = flatPosition(p, folio.sheet.F, restored->uv).x();
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    EXPECT_LT(hi - lo, 1e-6);
    maps[reversed] = restored->uv;
  }
  EXPECT_LT((maps[0] - maps[1]).cwiseAbs().maxCoeff(), 1e-9);
}

// A flat sheet sheared and stretched by one known J = [α, β·s; 0, β] (text along x): lines,
// letters, an ellipse and the stems' lean say exactly that, so the restoration inverts it
// exactly; without the lean the shear stays in the page.
TEST(Restoration, AUniformShearIsUndoneByTheStemsLean) {
  constexpr int n = 30;
  constexpr double alpha = 0.9, beta = 0.8, shear = 0.15, h0 = 3.0;
  Eigen::MatrixX2d page((n + 1) * (n + 1), 2);
  Eigen::MatrixX3d V((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d p(10.0 * i, 10.0 * j);  // page mm, y up
      page.row(j * (n + 1) + i) = p.transpose();
      V.row(j * (n + 1) + i) << alpha * p.x() + beta * shear * p.y(), beta * p.y(), 0.0;
    }
  }
  Eigen::MatrixX3i F(2 * n * n, 3);
  for (int j = 0, f = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      F.row(f++) << a, a + 1, a + n + 2;
      F.row(f++) << a, a + n + 2, a + n + 1;
    }
  }
  const FlatLocator locator(page, F);
  ConstraintSet set;
  set.nominalXHeightMm = h0;
  set.handLean = 0;
  for (double y = 25; y < 300; y += 50) {
    TextLine line;
    line.id = "l" + std::to_string(set.lines.size());
    for (double x = 5; x < 300; x += 20) line.points.push_back(*locator.locate({x, y}));
    set.lines.push_back(line);
  }
  for (double y = 15; y < 300; y += 40) {
    for (double x = 15; x < 300; x += 40) {
      // One sample of each kind at the point, each measuring only what its kind measures.
      const auto add = [&](ScaleSample::Kind kind, const char* prefix) -> ScaleSample& {
        ScaleSample& s = set.scales.emplace_back();
        s.id = prefix + std::to_string(set.scales.size());
        s.kind = kind;
        s.at = *locator.locate({x, y});
        return s;
      };
      add(ScaleSample::Kind::Letter, "a").xHeightMm = beta * h0;
      ScaleSample& ellipse = add(ScaleSample::Kind::Ellipse, "e");
      ellipse.along = alpha;
      ellipse.across = beta;
      add(ScaleSample::Kind::Slant, "s").lean = shear;
    }
  }
  // The best similarity from the restored map (v up) onto the page: RMS of what is left, mm.
  const auto residual = [&](const ConstraintSet& constraints) {
    auto restorer = Restorer::create(V, F);
    EXPECT_TRUE(restorer.isOk());
    EXPECT_TRUE(restorer->setConstraints(constraints).isOk());
    auto restored = restorer->solve();
    EXPECT_TRUE(restored.isOk()) << restored.error().message;
    if (!restored) return std::numeric_limits<double>::infinity();
    EXPECT_EQ(restored->report.flipped, 0);
    const Eigen::Matrix3d S = Eigen::umeyama(restored->uv.transpose(), page.transpose(), true);
    const Eigen::MatrixXd moved = (S.topLeftCorner<2, 2>() * restored->uv.transpose()).colwise() + S.topRightCorner<2, 1>();
    return std::sqrt((moved - page.transpose()).colwise().squaredNorm().mean());
  };
  EXPECT_LT(residual(set), 1e-6);
  ConstraintSet unslanted = set;
  std::erase_if(unslanted.scales, [](const ScaleSample& s) { return s.kind == ScaleSample::Kind::Slant; });
  EXPECT_GT(residual(unslanted), 3.0);  // a 0.15 shear over 300 mm moves points by many mm
}

TEST(Restoration, WithoutLinesOrVerticalsTheTextDirectionIsUndefined) {
  const auto folio = makeTruthFolio(synth::Preset::Shrunk, 2, 3000);
  auto restorer = Restorer::create(folio.sheet.V, folio.sheet.F);
  ASSERT_TRUE(restorer.isOk());
  auto r = restorer->solve();
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.error().code, ErrorCode::BadInput);
  EXPECT_NE(r.error().message.find("text line or vertical"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace recto::restore
