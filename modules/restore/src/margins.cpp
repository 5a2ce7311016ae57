#include "recto/restore/margins.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <utility>

#include "image_ops.h"
#include "recto/restore/flat_raster.h"

namespace recto::restore {

Status MarginOptions::Check() const {
  if (!(inkThreshold > 0 && inkThreshold < 1)) return Error{ErrorCode::BadInput, "the ink threshold must lie in (0, 1)"};
  if (!(bandLow >= 0 && bandHigh > bandLow)) return Error{ErrorCode::BadInput, "the x-band must run upwards from the baseline"};
  if (!(endGap > 0) || !(endReach > 0) || !(endLead >= 0) || !(tolerance > 0) || !(maxLineGap > 0) ||
      !(maxBridge >= 0)) {
    return Error{ErrorCode::BadInput, "margin gap and tolerance lengths must be positive"};
  }
  if (minLines < 2) return Error{ErrorCode::BadInput, "a margin needs at least two lines"};
  return {};
}

namespace {

// Baseline row at column x: linear between the traced points, constant beyond the ends.
double baselineRow(const TracedBaseline& line, double x) {
  const auto& p = line.points;
  if (x <= p.front().x()) return p.front().y();
  if (x >= p.back().x()) return p.back().y();
  const auto it = std::lower_bound(p.begin(), p.end(), x, [](const Eigen::Vector2d& a, double v) { return a.x() < v; });
  const auto a = *(it - 1), b = *it;
  return b.x() > a.x() ? a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y()) : a.y();
}

// A few lines in a row without a clean end (a burn, an initial, a line the tracer split) cut a
// margin in two. The pieces of one margin lie on one nearly vertical straight line, which the
// drift that single linkage allows does not: join the nearest pair of chains (ends' indices
// into `at`, restored u, v), one of them a margin already and neither a lone end, each nearly
// vertical and both on one straight fit of u over v within the tolerance, until no pair does.
// (The ragged ends of a paragraph's last lines can line up too, but slanted.)
void joinPiecesOfOneMargin(std::vector<std::vector<std::size_t>>& groups, const std::vector<Eigen::Vector2d>& at,
                           const MarginOptions& options, double xHeightMm) {
  constexpr double kMaxSlope = 0.05;  // |du/dv|: the shear a first restoration leaves is ~1 %
  const auto span = [&](const std::vector<std::size_t>& g) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i : g) lo = std::min(lo, at[i].y()), hi = std::max(hi, at[i].y());
    return std::pair(lo, hi);
  };
  // Whether the fit of u over v through the given chains is nearly vertical and keeps every end
  // within the tolerance.
  const auto straight = [&](std::initializer_list<const std::vector<std::size_t>*> chains) {
    detail::LineFit fit;
    for (const auto* g : chains) {
      for (std::size_t i : *g) fit.add(at[i].y(), at[i].x());
    }
    if (std::abs(fit.slope()) > kMaxSlope) return false;
    for (const auto* g : chains) {
      for (std::size_t i : *g) {
        if (std::abs(at[i].x() - fit.at(at[i].y())) > options.tolerance * xHeightMm) return false;
      }
    }
    return true;
  };
  for (bool joined = true; joined;) {
    joined = false;
    double bestGap = options.maxBridge * xHeightMm;
    std::size_t bestA = 0, bestB = 0;
    for (std::size_t a = 0; a < groups.size(); ++a) {
      for (std::size_t b = a + 1; b < groups.size(); ++b) {
        const std::size_t larger = std::max(groups[a].size(), groups[b].size());
        const std::size_t smaller = std::min(groups[a].size(), groups[b].size());
        if (int(larger) < options.minLines || smaller < 2) continue;
        const auto [loA, hiA] = span(groups[a]);
        const auto [loB, hiB] = span(groups[b]);
        const double gap = std::max(loB - hiA, loA - hiB);  // negative where they overlap in v
        // Each piece on its own and both together: a slanted run fits a tilted joint line.
        if (gap > 0 && gap <= bestGap && straight({&groups[a]}) && straight({&groups[b]}) &&
            straight({&groups[a], &groups[b]})) {
          bestGap = gap, bestA = a, bestB = b, joined = true;
        }
      }
    }
    if (joined) {
      groups[bestA].insert(groups[bestA].end(), groups[bestB].begin(), groups[bestB].end());
      groups.erase(groups.begin() + std::ptrdiff_t(bestB));
    }
  }
}

}  // namespace

LineInkEnds lineInkEnds(const GreyImage& image, const TracedBaseline& line, const WritingScale& scale,
                        const MarginOptions& options) {
  LineInkEnds out;
  if (line.points.size() < 2 || !(scale.xHeightPx > 0)) return out;
  const double xh = scale.xHeightPx;
  // A column has ink when two pixels of its x-band are dark (one dark speck is noise); it is
  // off the sheet when half of its band is, and then no end can be told from a burnt edge.
  enum class Column { Ink, Blank, Off };
  const auto column = [&](int x) {
    const double y = baselineRow(line, x + 0.5);
    int dark = 0, valid = 0, all = 0;
    for (int r = int(std::floor(y - options.bandHigh * xh)); r <= int(std::ceil(y - options.bandLow * xh)); ++r, ++all) {
      if (!image.valid(x, r)) continue;
      ++valid;
      if (image.at(x, r) < options.inkThreshold) ++dark;
    }
    if (dark >= 2) return Column::Ink;
    return 2 * valid < all ? Column::Off : Column::Blank;
  };
  // The tracer ends a line a little past its last baseline evidence: the first (last) ink
  // near that end is where the writing begins (ends), if the band before (after) it is bare
  // parchment. Ink there means the line goes on (the tracer cut it); no sheet, a burnt edge.
  const int reach = int(std::lround(options.endReach * xh)), gap = std::max(2, int(std::lround(options.endGap * xh)));
  const int lead = int(std::lround(options.endLead * xh));
  for (const int dir : {-1, 1}) {
    const int traced = int(std::lround(dir < 0 ? line.points.front().x() : line.points.back().x()));
    std::optional<int> edge;
    for (int k = -lead; k <= reach && !edge; ++k) {
      const int x = traced - dir * k;
      if (x >= 0 && x < image.width && column(x) == Column::Ink) edge = x;
    }
    if (!edge) continue;
    bool bare = true;
    for (int k = 1; k <= gap && bare; ++k) {
      const int x = *edge + dir * k;
      bare = x >= 0 && x < image.width && column(x) == Column::Blank;
    }
    if (!bare) continue;
    const double x = dir < 0 ? *edge : *edge + 1.0;
    (dir < 0 ? out.start : out.end) = Eigen::Vector2d(x, baselineRow(line, x));
  }
  return out;
}

Result<std::vector<Vertical>> chainAlignedEnds(const LineEndPoints& ends, const Eigen::MatrixX3i& F,
                                               const Eigen::MatrixX2d& uv, double xHeightMm, const std::string& idPrefix,
                                               const MarginOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  if (!(xHeightMm > 0) || !std::isfinite(xHeightMm)) return Error{ErrorCode::BadInput, "margins need a positive x-height"};
  struct End {
    SurfacePoint point;
    Eigen::Vector2d at;
  };
  std::vector<End> found;
  for (const auto& e : ends) {
    if (e) found.push_back({*e, flatPosition(*e, F, uv)});
  }
  // Single linkage: ends of lines close in v whose u agree join one margin, so a margin may
  // drift slowly (what is left of the shear before this constraint) but not jump.
  std::vector<int> parent(found.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    return i;
  };
  for (std::size_t i = 0; i < found.size(); ++i) {
    for (std::size_t j = i + 1; j < found.size(); ++j) {
      const Eigen::Vector2d d = found[j].at - found[i].at;
      if (std::abs(d.y()) <= options.maxLineGap * xHeightMm && std::abs(d.x()) <= options.tolerance * xHeightMm) {
        parent[std::size_t(root(int(j)))] = root(int(i));
      }
    }
  }
  std::vector<std::vector<std::size_t>> groups(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) groups[std::size_t(root(int(i)))].push_back(i);
  std::erase_if(groups, [](const auto& g) { return g.empty(); });
  std::vector<Eigen::Vector2d> at;
  for (const End& e : found) at.push_back(e.at);
  joinPiecesOfOneMargin(groups, at, options, xHeightMm);
  std::vector<Vertical> out;
  for (auto& g : groups) {
    if (int(g.size()) < options.minLines) continue;
    std::sort(g.begin(), g.end(), [&](std::size_t a, std::size_t b) { return found[a].at.y() > found[b].at.y(); });
    Vertical v;
    v.origin = Origin::Automatic;
    for (std::size_t i : g) v.points.push_back(found[i].point);
    out.push_back(std::move(v));
  }
  // Left to right, then numbered, so ids follow the page.
  std::sort(out.begin(), out.end(), [&](const Vertical& a, const Vertical& b) {
    return flatPosition(a.points.front(), F, uv).x() < flatPosition(b.points.front(), F, uv).x();
  });
  for (std::size_t i = 0; i < out.size(); ++i) out[i].id = idPrefix + "-" + std::to_string(i + 1);
  return out;
}

}  // namespace recto::restore
