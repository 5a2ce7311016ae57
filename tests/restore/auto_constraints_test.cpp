// The automatic restoration constraints against the truth of synthetic folios: traced
// baselines lie on true baselines, the semi-automatic trace follows the line it starts on,
// letter detections give the true x-height on the page and follow the true stretch of the
// damage, the stems' lean follows the true shear, templates survive a save/load round trip; and
// the tracer runs on a real photo.
#include <gtest/gtest.h>

#include <optional>
#include <utility>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include "recto/restore/auto_constraints.h"
#include "recto/restore/restore_metrics.h"
#include "recto/synth/damage.h"
#include "recto/synth/page.h"
#include "recto/synth/sheet_mesh.h"
#include "test_support.h"

namespace recto::restore {
namespace {

// A damaged sheet textured with its own page image (texture coordinates = true page
// position), i.e. the textured mesh a perfect reconstruction would give.
struct Folio {
  mesh::TriangleMesh sheet;
  TextureImage texture;
  Eigen::MatrixX2d flat;  // true page position per vertex, mm
  std::vector<std::vector<Eigen::Vector2d>> baselines;
  double xHeightMm = 0;     // the font's x-height (line layout)
  double inkXHeightMm = 0;  // median ink box height of the x-height letters: what a letter measures
  double pageWidthMm = 0, pageHeightMm = 0;
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> initialBox;  // the drop cap's ink box, mm
};

std::unique_ptr<Folio> makeFolio(synth::Preset preset, std::uint64_t seed) {
  synth::DamageOptions damageOptions;
  damageOptions.preset = preset;
  const synth::DamageModel damage(damageOptions, seed);
  synth::PageOptions pageOptions;
  pageOptions.dpi = 254;  // 10 px/mm, the detectors' working resolution
  auto page = synth::makePage(damage, pageOptions, seed);
  RECTO_CHECK(page.isOk(), page.isOk() ? "" : page.error().message);
  synth::SheetMeshOptions meshOptions;
  meshOptions.targetTriangles = 20000;
  auto sheet = synth::makeSheetMesh(damage, meshOptions, seed);
  RECTO_CHECK(sheet.isOk(), sheet.isOk() ? "" : sheet.error().message);
  auto folio = std::make_unique<Folio>();
  folio->sheet = std::move(*sheet);
  folio->flat.resize(folio->sheet.V.rows(), 2);
  folio->flat.col(0) = folio->sheet.vertexScalars.at(synth::kFlatX);
  folio->flat.col(1) = folio->sheet.vertexScalars.at(synth::kFlatY);
  folio->pageWidthMm = page->widthMm;
  folio->pageHeightMm = page->heightMm;
  folio->texture.width = page->width;
  folio->texture.height = page->height;
  folio->texture.rgb.resize(std::size_t(page->width) * page->height * 3);
  for (std::size_t p = 0; p < std::size_t(page->width) * page->height; ++p) {
    for (int c = 0; c < 3; ++c) folio->texture.rgb[p * 3 + c] = page->rgba[p * 4 + c];
  }
  auto& m = folio->sheet;
  m.TC.resize(m.V.rows(), 2);
  m.TC.col(0) = folio->flat.col(0) / page->widthMm;
  m.TC.col(1) = (1.0 - folio->flat.col(1).array() / page->heightMm).matrix();
  m.FTC = m.F;
  m.texture = "page.png";
  std::vector<double> inkHeights;
  for (const auto& g : page->glyphs) {
    if (isXHeightLetter(g.character)) inkHeights.push_back(g.maxMm.y() - g.minMm.y());
    if (g.line < 0) folio->initialBox = std::pair(g.minMm, g.maxMm);
  }
  RECTO_CHECK(!inkHeights.empty(), "a page without x-height letters");
  std::nth_element(inkHeights.begin(), inkHeights.begin() + std::ptrdiff_t(inkHeights.size() / 2), inkHeights.end());
  folio->inkXHeightMm = inkHeights[inkHeights.size() / 2];
  for (const auto& l : page->lines) {
    folio->baselines.push_back(l.baselineMm);
    if (l.kind == synth::LineKind::Text) folio->xHeightMm = l.xHeightMm;
  }
  return folio;
}

Eigen::Vector2d truePage(const Folio& folio, const SurfacePoint& p) { return flatPosition(p, folio.sheet.F, folio.flat); }

// The automatic mode's page edges (page_edges.h) among its lines and verticals.
bool isEdge(const std::string& id) { return id.rfind("auto-edge-", 0) == 0; }

// y of a true baseline at x (NaN outside it); within `reach` mm past its ends, the y of the
// nearer end (the row goes on: a traced line may run past the last letter, or under a drop cap).
double baselineY(const std::vector<Eigen::Vector2d>& line, double x, double reach = 0) {
  if (x < line.front().x()) return x >= line.front().x() - reach ? line.front().y() : std::nan("");
  if (x > line.back().x()) return x <= line.back().x() + reach ? line.back().y() : std::nan("");
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    if (x <= line[i + 1].x()) {
      const double t = (x - line[i].x()) / std::max(1e-12, line[i + 1].x() - line[i].x());
      return line[i].y() + t * (line[i + 1].y() - line[i].y());
    }
  }
  return line.back().y();
}

// Nearest true baseline (index, |Δy|) of a page point, rows continued `reach` mm past their ends.
std::pair<int, double> nearestBaseline(const Folio& folio, const Eigen::Vector2d& q, double reach = 0) {
  int best = -1;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < folio.baselines.size(); ++i) {
    const double y = baselineY(folio.baselines[i], q.x(), reach);
    if (std::isfinite(y) && std::abs(y - q.y()) < d) d = std::abs(y - q.y()), best = int(i);
  }
  return {best, d};
}

// Page → surface Jacobian of a face (3×2): its columns' lengths are the true α, β.
Eigen::Matrix<double, 3, 2> trueJacobian(const Folio& folio, int f) {
  const auto& V = folio.sheet.V;
  const auto& F = folio.sheet.F;
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = (V.row(F(f, 1)) - V.row(F(f, 0))).transpose();
  E.col(1) = (V.row(F(f, 2)) - V.row(F(f, 0))).transpose();
  Eigen::Matrix2d D;
  D.col(0) = (folio.flat.row(F(f, 1)) - folio.flat.row(F(f, 0))).transpose();
  D.col(1) = (folio.flat.row(F(f, 2)) - folio.flat.row(F(f, 0))).transpose();
  return E * D.inverse();
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const Eigen::Map<const Eigen::VectorXd> x(a.data(), Eigen::Index(a.size())), y(b.data(), Eigen::Index(b.size()));
  const Eigen::VectorXd dx = x.array() - x.mean(), dy = y.array() - y.mean();
  return dx.dot(dy) / std::sqrt(dx.squaredNorm() * dy.squaredNorm());
}

// RMS of log(measured / truth) about its median (measured scales are relative to a template).
double logErrorRms(const std::vector<double>& measured, const std::vector<double>& truth) {
  std::vector<double> e;
  for (std::size_t i = 0; i < measured.size(); ++i) e.push_back(std::log(measured[i] / truth[i]));
  std::vector<double> byValue = e;
  std::nth_element(byValue.begin(), byValue.begin() + std::ptrdiff_t(byValue.size() / 2), byValue.end());
  double sq = 0;
  for (double v : e) sq += std::pow(v - byValue[byValue.size() / 2], 2);
  return std::sqrt(sq / double(e.size()));
}

// Standard deviation of log(x).
double logSpread(const std::vector<double>& x) {
  double mean = 0, sq = 0;
  for (double v : x) mean += std::log(v) / double(x.size());
  for (double v : x) sq += std::pow(std::log(v) - mean, 2);
  return std::sqrt(sq / double(x.size()));
}

struct Detected {
  std::unique_ptr<Folio> folio;
  AutoConstraintDetails details;
};

// Each preset's folio and its detections are made once for all tests.
Detected& detected(synth::Preset preset) {
  static std::map<synth::Preset, Detected> cache;
  auto it = cache.find(preset);
  if (it == cache.end()) {
    Detected d;
    d.folio = makeFolio(preset, preset == synth::Preset::Shrunk ? 3 : 4);
    auto details = detectConstraintsDetailed(d.folio->sheet, d.folio->texture);
    RECTO_CHECK(details.isOk(), details.isOk() ? "" : details.error().message);
    d.details = std::move(*details);
    it = cache.emplace(preset, std::move(d)).first;
  }
  return it->second;
}

void checkLines(synth::Preset preset) {
  const Detected& d = detected(preset);
  const Folio& folio = *d.folio;
  const double xh = folio.xHeightMm;
  const auto& lines = d.details.constraints.lines;
  ASSERT_GE(lines.size(), 10u);
  // Page-x extent of each true line covered by traced points assigned to it.
  std::vector<std::vector<double>> covered(folio.baselines.size());
  int jumping = 0;
  // A point past a line's end is still on its row (a drop cap is about 3 x-heights wide).
  const double reach = 3.5 * xh;
  for (const TextLine& line : lines) {
    if (isEdge(line.id)) continue;  // checked by checkEdges
    std::map<int, int> votes;
    std::vector<std::pair<int, double>> near;
    for (const auto& p : line.points) {
      near.push_back(nearestBaseline(folio, truePage(folio, p), reach));
      ++votes[near.back().first];
    }
    const int owner = std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    int off = 0;
    double signedSum = 0;
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      const Eigen::Vector2d q = truePage(folio, line.points[i]);
      const double y = owner >= 0 ? baselineY(folio.baselines[std::size_t(owner)], q.x(), reach) : std::nan("");
      if (std::isfinite(y)) signedSum += q.y() - y;
      if (!std::isfinite(y) || std::abs(y - q.y()) > 0.3 * xh) {
        ++off;
        continue;
      }
      if (std::isfinite(baselineY(folio.baselines[std::size_t(owner)], q.x()))) covered[std::size_t(owner)].push_back(q.x());
    }
    // A point or two may stray (a descender's tail, a stain at the line's end).
    if (off > std::max(2, int(line.points.size() / 20))) {
      ++jumping;
      const Eigen::Vector2d first = truePage(folio, line.points.front()), last = truePage(folio, line.points.back());
      ADD_FAILURE() << line.id << ": " << off << " of " << line.points.size() << " points off true baseline " << owner
                    << " (mean page y − true y " << signedSum / double(line.points.size()) << " mm; page ("
                    << first.transpose() << ") to (" << last.transpose() << ") mm)";
    }
  }
  EXPECT_EQ(jumping, 0);
  int found = 0, text = 0;
  for (std::size_t i = 0; i < folio.baselines.size(); ++i) {
    const auto& b = folio.baselines[i];
    const double length = b.back().x() - b.front().x();
    if (length < 30) continue;  // short marginal notes
    ++text;
    auto xs = covered[i];
    std::sort(xs.begin(), xs.end());
    double cover = 0;
    // A gap wider than 1.5 point spacings between a line's points is not covered.
    const double spacing = 1.5 * AutoConstraintOptions{}.pointSpacingMm;
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) cover += std::min(xs[k + 1] - xs[k], spacing);
    if (cover >= 0.7 * length) ++found;
  }
  ::testing::Test::RecordProperty("lines_found", found);
  EXPECT_GE(found, int(std::ceil(0.8 * text))) << found << " of " << text << " true lines found over 70 % of their length";
}

void checkLetters(synth::Preset preset) {
  const Detected& d = detected(preset);
  const Folio& folio = *d.folio;
  std::vector<double> along, across, trueAlong, trueAcross, pageXh;
  for (const ScaleSample& s : d.details.constraints.scales) {
    if (s.kind != ScaleSample::Kind::Letter) continue;
    const auto J = trueJacobian(folio, s.at.face);
    along.push_back(s.along);
    across.push_back(s.across);
    trueAlong.push_back(J.col(0).norm());
    trueAcross.push_back(J.col(1).norm());
    pageXh.push_back(s.xHeightMm / J.col(1).norm());
  }
  ASSERT_GE(along.size(), 50u);
  // The anisotropy the letters measure (relative to the template: compared about the
  // medians) follows the true one letter by letter; matches on other letters at their own
  // widths would leave an RMS of 0.27.
  std::vector<double> ratio, trueRatio;
  for (std::size_t i = 0; i < along.size(); ++i) ratio.push_back(along[i] / across[i]), trueRatio.push_back(trueAlong[i] / trueAcross[i]);
  const double ratioRms = logErrorRms(ratio, trueRatio);
  ::testing::Test::RecordProperty("anisotropy_rms", std::to_string(ratioRms));
  EXPECT_LT(ratioRms, 0.1);
  std::vector<double> sorted = pageXh;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double medianXh = sorted[sorted.size() / 2];
  // The template's box is the ink box of its letter (the font's x-height is a quarter more).
  EXPECT_NEAR(medianXh, folio.inkXHeightMm, 0.05 * folio.inkXHeightMm);
  // Letter by letter, each scale against the true stretch at its face (about the medians: the
  // template's own size is relative): within a few per cent. Where the true stretch varies by
  // more than that over the page, the letters must also follow it; where it hardly varies (the
  // shrunk folio: 1 %), a correlation measures only the letters' noise.
  EXPECT_LT(logErrorRms(along, trueAlong), 0.06);
  EXPECT_LT(logErrorRms(across, trueAcross), 0.05);
  const double rAlong = pearson(along, trueAlong), rAcross = pearson(across, trueAcross);
  ::testing::Test::RecordProperty("r_along", std::to_string(rAlong));
  ::testing::Test::RecordProperty("r_across", std::to_string(rAcross));
  if (logSpread(trueAlong) > 0.02) {
    EXPECT_GT(rAlong, 0.5);
  }
  if (logSpread(trueAcross) > 0.02) {
    EXPECT_GT(rAcross, 0.5);
  }
  // Line pitch samples exist and also follow the true across stretch.
  std::vector<double> pitch, truePitch;
  for (const ScaleSample& s : d.details.constraints.scales) {
    if (s.kind != ScaleSample::Kind::LinePitch) continue;
    EXPECT_TRUE(std::isnan(s.along));
    pitch.push_back(s.across);
    truePitch.push_back(trueJacobian(folio, s.at.face).col(1).norm());
  }
  ASSERT_GE(pitch.size(), 50u);
  EXPECT_GT(pearson(pitch, truePitch), 0.5);
}

// The stems' lean on the surface is the hand's own lean (measured on the undamaged page, where
// nothing is sheared) carried through the true deformation: with D = ∂surface/∂page, d the
// text direction and β the stretch across it, the page's up lands along β(d⊥ + s·d) and a
// stem leaning h along hα·d more (jacobian_field.h), so lean = s + h·α/β.
void checkSlants(synth::Preset preset) {
  const Detected& d = detected(preset);
  const Folio& folio = *d.folio;
  GreyImage page;
  page.width = folio.texture.width;
  page.height = folio.texture.height;
  for (std::size_t p = 0; p < std::size_t(page.width) * page.height; ++p) {
    const std::uint8_t* c = &folio.texture.rgb[p * 3];
    page.value.push_back(float((0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]) / 255.0));
    page.mask.push_back(1);
  }
  constexpr double kPxPerMm = 10.0;  // the folio's page is made at 254 DPI
  page = flattenBackground(page, 4.0 * kPxPerMm);
  std::vector<TracedBaseline> lines;
  for (const auto& b : folio.baselines) {
    TracedBaseline line;
    for (const auto& p : b) line.points.push_back(kPxPerMm * p);
    lines.push_back(line);
  }
  const WritingScale scale{d.details.scale.linePitchPx, folio.inkXHeightMm * kPxPerMm};
  std::vector<double> handLeans;
  for (const SlantDetection& s : detectSlants(page, lines, scale)) handLeans.push_back(s.lean);
  ASSERT_GE(handLeans.size(), 50u);
  std::nth_element(handLeans.begin(), handLeans.begin() + std::ptrdiff_t(handLeans.size() / 2), handLeans.end());
  const double hand = handLeans[handLeans.size() / 2];
  ::testing::Test::RecordProperty("hand_lean", std::to_string(hand));

  std::vector<double> shear, trueShear, error;
  for (const ScaleSample& s : d.details.constraints.scales) {
    if (s.kind != ScaleSample::Kind::Slant) continue;
    const auto D = trueJacobian(folio, s.at.face);
    const auto truth = restore::trueShear(D.col(0), -D.col(1));  // page y runs down
    shear.push_back(s.lean - hand * truth.ratio);
    trueShear.push_back(truth.shear);
    error.push_back(shear.back() - trueShear.back());
  }
  ASSERT_GE(shear.size(), 100u);
  double sq = 0, mean = 0, spread = 0;
  for (double e : error) sq += e * e;
  for (double t : trueShear) mean += t / double(trueShear.size());
  for (double t : trueShear) spread += (t - mean) * (t - mean) / double(trueShear.size());
  const double rms = std::sqrt(sq / double(error.size())), r = pearson(shear, trueShear);
  ::testing::Test::RecordProperty("shear_rms", std::to_string(rms));
  ::testing::Test::RecordProperty("shear_r", std::to_string(r));
  ::testing::Test::RecordProperty("true_shear_sd", std::to_string(std::sqrt(spread)));
  // Measured 0.019 (shrunk) and 0.029 (crumpled) against a true shear of sd 0.04-0.05; a
  // detector that read nothing would leave about that sd.
  EXPECT_LT(rms, 0.04) << "true shear sd " << std::sqrt(spread);
  if (std::sqrt(spread) > 0.02) {
    EXPECT_GT(r, 0.6);
  }
}

TEST(AutoConstraints, ShrunkLinesLieOnTrueBaselines) { checkLines(synth::Preset::Shrunk); }
TEST(AutoConstraints, CrumpledLinesLieOnTrueBaselines) { checkLines(synth::Preset::Crumpled); }
TEST(AutoConstraints, ShrunkLettersGiveTrueXHeightAndStretch) { checkLetters(synth::Preset::Shrunk); }
TEST(AutoConstraints, CrumpledLettersGiveTrueXHeightAndStretch) { checkLetters(synth::Preset::Crumpled); }
TEST(AutoConstraints, ShrunkStemsLeanByTheTrueShear) { checkSlants(synth::Preset::Shrunk); }
TEST(AutoConstraints, CrumpledStemsLeanByTheTrueShear) { checkSlants(synth::Preset::Crumpled); }

// Every detected margin is a vertical on the true page: its points, the first or last ink of
// their lines, share the true page x (a letter's side bearing apart), and there is at least
// the text block's left edge.
void checkMargins(synth::Preset preset) {
  const Detected& d = detected(preset);
  const Folio& folio = *d.folio;
  const auto& verticals = d.details.constraints.verticals;
  ASSERT_GE(verticals.size(), 1u);
  std::size_t longest = 0;
  for (const Vertical& v : verticals) {
    if (isEdge(v.id)) continue;  // checked by checkEdges
    double lo = 1e9, hi = -1e9;
    for (const auto& p : v.points) {
      const double x = truePage(folio, p).x();
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    EXPECT_LT(hi - lo, 0.3 * folio.xHeightMm) << v.id << ": its " << v.points.size() << " points spread over " << hi - lo
                                             << " mm of the true page";
    longest = std::max(longest, v.points.size());
  }
  EXPECT_GE(longest, std::size_t(0.5 * double(folio.baselines.size()))) << "no margin runs along half of the lines";
}

TEST(AutoConstraints, ShrunkMarginsAreTrueVerticals) { checkMargins(synth::Preset::Shrunk); }
TEST(AutoConstraints, CrumpledMarginsAreTrueVerticals) { checkMargins(synth::Preset::Crumpled); }

// Every detected page edge lies on a side of the true page that the fire left intact: a
// vertical on x = 0 or the page width, a horizontal on y = 0 or the page height, each point
// within a millimetre (a corner's vertex may sit on the burnt side's first millimetre). The
// synthetic damage burns two or three sides, so at least one side is intact and found over
// half its length.
void checkEdges(synth::Preset preset) {
  const Detected& d = detected(preset);
  const Folio& folio = *d.folio;
  const auto check = [&](const std::string& id, const std::vector<SurfacePoint>& points, bool vertical) {
    const double far = vertical ? folio.pageWidthMm : folio.pageHeightMm;
    double lo = 1e9, hi = -1e9, side = 0;
    for (const auto& p : points) {
      const Eigen::Vector2d q = truePage(folio, p);
      const double across = vertical ? q.x() : q.y();
      side = std::max(side, std::min(across, far - across));
      const double along = vertical ? q.y() : q.x();
      lo = std::min(lo, along);
      hi = std::max(hi, along);
    }
    EXPECT_LT(side, 1.0) << id << ": a point lies " << side << " mm inside the true page's side";
    return hi - lo;
  };
  double longest = 0;
  const auto& edges = d.details.edges;
  for (const TextLine& l : edges.horizontals) longest = std::max(longest, check(l.id, l.points, false) / folio.pageWidthMm);
  for (const Vertical& v : edges.verticals) longest = std::max(longest, check(v.id, v.points, true) / folio.pageHeightMm);
  EXPECT_GE(longest, 0.5) << "no intact page edge found over half its side";
  // They are in the constraint set.
  std::size_t inSet = 0;
  for (const TextLine& l : d.details.constraints.lines) inSet += isEdge(l.id);
  for (const Vertical& v : d.details.constraints.verticals) inSet += isEdge(v.id);
  EXPECT_EQ(inSet, edges.horizontals.size() + edges.verticals.size());
}

TEST(AutoConstraints, ShrunkEdgesAreIntactSidesOfThePage) { checkEdges(synth::Preset::Shrunk); }
TEST(AutoConstraints, CrumpledEdgesAreIntactSidesOfThePage) { checkEdges(synth::Preset::Crumpled); }

TEST(AutoConstraints, SemiAutomaticTraceFollowsItsLine) {
  const Detected& d = detected(synth::Preset::Crumpled);
  const Folio& folio = *d.folio;
  const auto& img = d.details.image;
  BaselineTracer tracer(img.grey, d.details.scale);
  int tried = 0;
  for (std::size_t li = 2; li < folio.baselines.size() && tried < 3; li += 7) {
    const auto& b = folio.baselines[li];
    if (b.back().x() - b.front().x() < 100) continue;
    // The pixel of the true baseline's middle: find the face holding that page point.
    const Eigen::Vector2d q(0.5 * (b.front().x() + b.back().x()), baselineY(b, 0.5 * (b.front().x() + b.back().x())));
    std::optional<SurfacePoint> start;
    for (Eigen::Index f = 0; f < folio.sheet.F.rows() && !start; ++f) {
      Eigen::Matrix2d D;
      const Eigen::Vector2d a = folio.flat.row(folio.sheet.F(f, 0)).transpose();
      D.col(0) = folio.flat.row(folio.sheet.F(f, 1)).transpose() - a;
      D.col(1) = folio.flat.row(folio.sheet.F(f, 2)).transpose() - a;
      const Eigen::Vector2d w = D.inverse() * (q - a);
      if (w.minCoeff() >= 0 && w.sum() <= 1) start = SurfacePoint{int(f), Eigen::Vector3d(1 - w.sum(), w.x(), w.y())};
    }
    if (!start) continue;
    ++tried;
    const Eigen::Vector2d pixel = img.raster.toPixel(flatPosition(*start, folio.sheet.F, img.uv));
    const TracedBaseline traced = tracer.traceFrom(pixel, {}, /*toEnd=*/true);
    ASSERT_GE(traced.points.size(), 10u);
    // On its row: near the true baseline, continued 3.5 x-heights past its ends as in
    // checkLines, and past a drop cap whose foot stands on the row (its ink continues the row).
    std::vector<Eigen::Vector2d> row = b;
    if (folio.initialBox && std::abs(folio.initialBox->second.y() - b.front().y()) < 0.3 * folio.xHeightMm) {
      row.insert(row.begin(), Eigen::Vector2d(folio.initialBox->first.x(), b.front().y()));
    }
    double minX = 1e9, maxX = -1e9;
    int off = 0;
    for (const auto& p : traced.points) {
      const auto sp = img.surfacePoint(folio.sheet.F, p);
      if (!sp) continue;
      const Eigen::Vector2d t = truePage(folio, *sp);
      const double y = baselineY(row, t.x(), 3.5 * folio.xHeightMm);
      const bool onRow = std::isfinite(y) && std::abs(y - t.y()) <= 0.3 * folio.xHeightMm;
      if (!onRow) ++off;
      if (onRow && std::isfinite(baselineY(b, t.x()))) minX = std::min(minX, t.x()), maxX = std::max(maxX, t.x());
    }
    EXPECT_LE(off, 3) << "line " << li;
    EXPECT_GE(maxX - minX, 0.6 * (b.back().x() - b.front().x())) << "line " << li;

    // A user point on the line, past where a one-stretch proposal ends, is passed through.
    const TracedBaseline stretch = tracer.traceFrom(pixel, {}, /*toEnd=*/false);
    EXPECT_LT(stretch.points.back().x() - stretch.points.front().x(), traced.points.back().x() - traced.points.front().x() + 1);
    const Eigen::Vector2d user = traced.points[traced.points.size() * 9 / 10];
    const TracedBaseline forced = tracer.traceFrom(pixel, {user});
    const bool passes = std::any_of(forced.points.begin(), forced.points.end(), [&](const Eigen::Vector2d& p) { return (p - user).norm() < 1e-9; });
    EXPECT_TRUE(passes);
  }
  EXPECT_GE(tried, 2);
}

TEST(AutoConstraints, TemplateRoundTrip) {
  const Detected& d = detected(synth::Preset::Shrunk);
  const LetterTemplate& letter = d.details.letter;
  EXPECT_GE(letter.members, 10);
  test::TempDir dir;
  ASSERT_TRUE(saveLetterTemplate(dir / "letter.png", letter).isOk());
  auto back = loadLetterTemplate(dir / "letter.png");
  ASSERT_TRUE(back.isOk()) << back.error().message;
  EXPECT_EQ(back->width, letter.width);
  EXPECT_EQ(back->height, letter.height);
  EXPECT_DOUBLE_EQ(back->xHeightMm, letter.xHeightMm);
  EXPECT_DOUBLE_EQ(back->widthMm, letter.widthMm);
  EXPECT_EQ(back->members, letter.members);
  double maxDiff = 0;
  for (std::size_t i = 0; i < letter.ink.size(); ++i) maxDiff = std::max(maxDiff, double(std::abs(back->ink[i] - letter.ink[i])));
  EXPECT_LE(maxDiff, 0.5 / 255.0 + 1e-6);
  // The reloaded template finds the same letters on the folio.
  const auto again = detectLetters(d.details.image, d.details.scale, *back);
  EXPECT_NEAR(double(again.size()), double(d.details.letters.size()), 0.05 * double(d.details.letters.size()) + 2);
  EXPECT_FALSE(loadLetterTemplate(dir / "missing.png").isOk());
}

// The text image reads left to right and top down: the affine fit of its (u, v) to the true page
// position (x right, y down the page) has a positive diagonal, so no half turn; and its face
// map agrees with its uv (each pixel centre lies in the face the map names), turned or not.
// The page can also be written upside down on the sheet: the texture turned half round (each
// vertex then shows the page at (W − x, H − y)).
TEST(AutoConstraints, TextImageStandsUpright) {
  for (const auto preset : {synth::Preset::Shrunk, synth::Preset::Crumpled}) {
    const auto folio = makeFolio(preset, 1);
    for (const bool turned : {false, true}) {
      TextureImage texture = folio->texture;
      Eigen::MatrixX2d page = folio->flat;
      if (turned) {
        const std::size_t n = texture.rgb.size() / 3;
        for (std::size_t i = 0; i < n / 2; ++i) {
          std::swap_ranges(texture.rgb.begin() + std::ptrdiff_t(3 * i), texture.rgb.begin() + std::ptrdiff_t(3 * i + 3),
                           texture.rgb.begin() + std::ptrdiff_t(3 * (n - 1 - i)));
        }
        page.col(0) = (folio->pageWidthMm - page.col(0).array()).matrix();
        page.col(1) = (folio->pageHeightMm - page.col(1).array()).matrix();
      }
      auto image = makeTextImage(folio->sheet, texture);
      ASSERT_TRUE(image.isOk()) << image.error().message;
      const std::string what =
          std::string(preset == synth::Preset::Shrunk ? "shrunk" : "crumpled") + (turned ? ", turned" : "");
      Eigen::MatrixXd A(page.rows(), 3);
      A << page, Eigen::VectorXd::Ones(page.rows());
      const Eigen::MatrixXd fit = A.colPivHouseholderQr().solve(image->uv);  // 3×2: page → (u, v)
      EXPECT_GT(fit(0, 0), 0.5) << what;
      EXPECT_GT(fit(1, 1), 0.5) << what;
      const FlatRaster& r = image->raster;
      int checked = 0, outside = 0;
      for (int y = 0; y < r.height; y += 7) {
        for (int x = 0; x < r.width; x += 7) {
          const int f = r.face[std::size_t(y) * r.width + x];
          if (f < 0) continue;
          const Eigen::Vector2d q = r.toFlat(Eigen::Vector2d(x + 0.5, y + 0.5));
          const Eigen::Vector2d a = image->uv.row(folio->sheet.F(f, 0)), b = image->uv.row(folio->sheet.F(f, 1)),
                                c = image->uv.row(folio->sheet.F(f, 2));
          Eigen::Matrix2d P;
          P << b - a, c - a;
          const Eigen::Vector2d w = P.inverse() * (q - a);
          ++checked;
          if (w.minCoeff() < -1e-6 || w.sum() > 1 + 1e-6) ++outside;
        }
      }
      EXPECT_GT(checked, 10000) << what;
      EXPECT_EQ(outside, 0) << what;
    }
  }
}

// A real photograph of a curled book page: the tracer runs on a plain image and finds lines.
TEST(AutoConstraints, TracerRunsOnARealCurledPage) {
  const char* shared = std::getenv("RECTO_SHARED_DATA");
  std::filesystem::path path = std::filesystem::path(shared ? shared : "../shared/data") / "pages/curled-pages/boston_cooking_a.jpg";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not available";
  auto image = loadGreyImage(path);
  ASSERT_TRUE(image.isOk()) << image.error().message;
  const GreyImage grey = flattenBackground(*image, 40.0);
  auto scale = estimateWritingScale(grey);
  ASSERT_TRUE(scale.isOk()) << scale.error().message;
  BaselineTracer tracer(grey, *scale);
  auto lines = tracer.traceAll();
  ASSERT_TRUE(lines.isOk());
  ::testing::Test::RecordProperty("real_lines", int(lines->size()));
  EXPECT_GE(lines->size(), 15u);
  // Neighbouring lines do not cross and keep about one pitch apart in their overlap.
  for (std::size_t i = 0; i + 1 < lines->size(); ++i) {
    const auto& a = (*lines)[i].points;
    const auto& b = (*lines)[i + 1].points;
    const double x = 0.5 * (std::max(a.front().x(), b.front().x()) + std::min(a.back().x(), b.back().x()));
    if (x < std::max(a.front().x(), b.front().x()) || x > std::min(a.back().x(), b.back().x())) continue;
    const auto ya = std::lower_bound(a.begin(), a.end(), x, [](const Eigen::Vector2d& p, double v) { return p.x() < v; })->y();
    const auto yb = std::lower_bound(b.begin(), b.end(), x, [](const Eigen::Vector2d& p, double v) { return p.x() < v; })->y();
    EXPECT_GT(yb - ya, 0.4 * scale->linePitchPx);
  }
}

}  // namespace
}  // namespace recto::restore
