#include "recto/restore/baseline_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "image_ops.h"

namespace recto::restore {

double baselineRowAt(const TracedBaseline& line, double x) {
  const auto& p = line.points;
  if (p.empty() || x < p.front().x() || x > p.back().x()) return std::numeric_limits<double>::quiet_NaN();
  const auto it = std::lower_bound(p.begin(), p.end(), x, [](const Eigen::Vector2d& a, double v) { return a.x() < v; });
  if (it == p.begin()) return it->y();
  const auto a = *(it - 1), b = *it;
  const double t = b.x() > a.x() ? (x - a.x()) / (b.x() - a.x()) : 0.0;
  return a.y() + t * (b.y() - a.y());
}

Status BaselineTracerOptions::Check() const {
  if (!(sigmaAcross > 0) || !(sigmaAlong > 0) || !(columnStep > 0)) {
    return Error{ErrorCode::BadInput, "tracer filter sizes and column step must be positive"};
  }
  if (maxRowStep < 1) return Error{ErrorCode::BadInput, "tracer maximum row step must be at least 1"};
  if (!(stepCost >= 0)) return Error{ErrorCode::BadInput, "tracer step cost must not be negative"};
  if (!(stretch > 0) || !(maxGap > 0) || !(minLength >= 0) || !(maxKink > 0) || !(seedStrip > 0)) {
    return Error{ErrorCode::BadInput, "tracer lengths must be positive"};
  }
  return {};
}

BaselineTracer::BaselineTracer(const GreyImage& image, const WritingScale& scale, const BaselineTracerOptions& options)
    : image_(image), scale_(scale), options_(options) {
  RECTO_CHECK(options.Check().isOk(), "bad baseline tracer options");
  RECTO_CHECK(scale.xHeightPx > 0 && scale.linePitchPx > 0, "writing scale must be positive");
  RECTO_CHECK(image.width > 0 && image.height > 0 && image.value.size() == std::size_t(image.width) * image.height,
              "tracer image is empty or inconsistent");
  const double xh = scale.xHeightPx;
  step_ = std::max(1.0, options.columnStep * xh);
  std::vector<float> b(image.value.size());
  for (std::size_t p = 0; p < b.size(); ++p) b[p] = image.mask[p] ? image.value[p] : 1.0f;
  // Gaussian along x, derivative of Gaussian along y. The derivative kernel is −x g(x)/σ², so
  // the correlation is −∂B/∂y: negative where brightness rises downwards (ink above,
  // parchment below), i.e. at a baseline.
  response_ = detail::separable(b, image.width, image.height, detail::gaussianKernel(options.sigmaAlong * xh, 0),
                                detail::gaussianKernel(options.sigmaAcross * xh, 1));
  std::vector<double> sample;
  for (std::size_t p = 0; p < response_.size(); p += 7) {
    if (image.mask[p]) sample.push_back(std::abs(response_[p]));
  }
  const double robust = std::max(1e-9, detail::quantile(sample, 0.98));
  for (float& r : response_) r = float(r / robust);
}

double BaselineTracer::response(int x, int y) const {
  if (!image_.inside(x, y)) return 0.0;
  return response_[std::size_t(y) * image_.width + x];
}

bool BaselineTracer::onSheet(double x, double y) const {
  const int ix = int(std::floor(x));
  return image_.valid(ix, int(std::floor(y))) && image_.valid(ix, int(std::floor(y - scale_.xHeightPx))) &&
         image_.valid(ix, int(std::floor(y + 0.3 * scale_.xHeightPx)));
}

bool BaselineTracer::evidenceAt(double x, double y) const {
  const int ix = int(std::floor(x)), iy = int(std::floor(y));
  double best = 0;
  for (int d = -1; d <= 1; ++d) best = std::min(best, response(ix, iy + d));
  return -best >= options_.evidence;
}

std::vector<double> BaselineTracer::solve(double x0, double y0, int dir, int columns, std::optional<double> targetRow,
                                          const std::vector<std::vector<int>>* occupied, double slope) const {
  const int m = options_.maxRowStep;
  const int reach = std::max(2, std::min(columns * m, int(scale_.linePitchPx)));
  const int centre = int(std::floor(y0));
  const int lo = centre - reach, n = 2 * reach + 1;
  const double inf = std::numeric_limits<double>::infinity();
  const double forbidRadius = 0.5 * scale_.linePitchPx;
  std::vector<double> prev(static_cast<std::size_t>(n), inf), cur(static_cast<std::size_t>(n));
  std::vector<std::int8_t> back(std::size_t(n) * (columns + 1), 0);
  // State i at column c is row lo + i + shift(c): offsets from the course of `slope`.
  const auto shift = [&](int c) { return int(std::lround(slope * dir * c * step_)); };
  prev[std::size_t(reach)] = 0.0;
  for (int c = 1; c <= columns; ++c) {
    const int x = int(std::floor(x0 + dir * c * step_));
    const std::vector<int>* occ = nullptr;
    if (occupied && x >= 0 && x < int(occupied->size())) occ = &(*occupied)[std::size_t(x)];
    for (int i = 0; i < n; ++i) {
      double best = inf;
      int arg = 0;
      for (int d = -m; d <= m; ++d) {
        const int j = i - d;
        if (j < 0 || j >= n || prev[std::size_t(j)] == inf) continue;
        const double v = prev[std::size_t(j)] + options_.stepCost * std::abs(d);
        if (v < best) best = v, arg = d;
      }
      if (best == inf) {
        cur[std::size_t(i)] = inf;
        continue;
      }
      const int y = lo + i + shift(c);
      double unary = response(x, y);
      if (occ) {
        for (int yo : *occ) {
          if (std::abs(y - yo) < forbidRadius) unary += 1e3;
        }
      }
      cur[std::size_t(i)] = best + unary;
      back[std::size_t(c) * n + i] = std::int8_t(arg);
    }
    std::swap(prev, cur);
  }
  int end = 0;
  if (targetRow) {
    end = std::clamp(int(std::floor(*targetRow)) - lo - shift(columns), 0, n - 1);
    // The target may lie beyond the reachable fan when it is far off; take the nearest reachable.
    if (prev[std::size_t(end)] == inf) {
      int bestI = -1;
      for (int i = 0; i < n; ++i) {
        if (prev[std::size_t(i)] < inf && (bestI < 0 || std::abs(i - end) < std::abs(bestI - end))) bestI = i;
      }
      end = std::max(0, bestI);
    }
  } else {
    for (int i = 0; i < n; ++i) {
      if (prev[std::size_t(i)] < prev[std::size_t(end)]) end = i;
    }
  }
  std::vector<double> rows(std::size_t(columns) + 1);
  int i = end;
  for (int c = columns; c >= 0; --c) {
    rows[std::size_t(c)] = lo + i + shift(c);
    if (c > 0) i -= back[std::size_t(c) * n + i];
  }
  // Sub-pixel: the parabola through the response at the chosen row and its neighbours.
  for (int c = 0; c <= columns; ++c) {
    const int x = int(std::floor(x0 + dir * c * step_));
    const int y = int(rows[std::size_t(c)]);
    const double a = response(x, y - 1), b = response(x, y), d = response(x, y + 1);
    const double den = a - 2 * b + d;
    double off = den > 1e-12 ? 0.5 * (a - d) / den : 0.0;
    rows[std::size_t(c)] = y + 0.5 + std::clamp(off, -0.5, 0.5);
  }
  if (targetRow) rows.back() = *targetRow;
  rows.front() = y0;
  return rows;
}

std::vector<Eigen::Vector2d> BaselineTracer::traceDirection(const Eigen::Vector2d& from, std::vector<Eigen::Vector2d> forced,
                                                            int dir, bool toEnd,
                                                            const std::vector<std::vector<int>>* occupied) const {
  std::vector<Eigen::Vector2d> points;
  Eigen::Vector2d cur = from;
  for (const Eigen::Vector2d& f : forced) {
    const int columns = int(std::lround(std::abs(f.x() - cur.x()) / step_));
    if (columns >= 1) {
      const double step = std::abs(f.x() - cur.x()) / columns;
      const auto rows = solve(cur.x(), cur.y(), dir, columns, f.y(), occupied);
      for (int c = 1; c < columns; ++c) points.emplace_back(cur.x() + dir * c * step, rows[std::size_t(c)]);
    }
    points.push_back(f);
    cur = f;
  }
  const int stretchColumns = std::max(4, int(options_.stretch * scale_.xHeightPx / step_));
  const int gapColumns = std::max(2, int(options_.maxGap * scale_.xHeightPx / step_));
  const std::size_t committed = points.size();  // forced part is never trimmed
  std::size_t lastEvidence = committed;         // points[0, lastEvidence) are kept
  int gap = 0;
  for (int round = 0; round < 10000; ++round) {
    const auto rows = solve(cur.x(), cur.y(), dir, stretchColumns, std::nullopt, occupied);
    // Commit two thirds of a stretch when going on (a free DP end is less sure).
    const int keep = toEnd ? std::max(1, 2 * stretchColumns / 3) : stretchColumns;
    bool stopped = false;
    for (int c = 1; c <= keep; ++c) {
      const Eigen::Vector2d p(cur.x() + dir * c * step_, rows[std::size_t(c)]);
      if (!onSheet(p.x(), p.y())) {
        stopped = true;
        break;
      }
      points.push_back(p);
      if (evidenceAt(p.x(), p.y())) {
        gap = 0;
        lastEvidence = points.size();
      } else if (++gap > gapColumns) {
        stopped = true;
        break;
      }
    }
    if (stopped || !toEnd || points.empty()) break;
    cur = points.back();
  }
  points.resize(std::max(committed, lastEvidence));
  trimEndHook(points, committed);
  return points;
}

void BaselineTracer::extendAlongCourse(TracedBaseline& line, int dir, std::vector<std::vector<int>>& occupied) const {
  // Where the sheet shrank unevenly a line curves in the text image, more steeply than the
  // tracer's row steps follow: go on from the end along the course of its last x-heights, a
  // short stretch at a time, while there is baseline evidence and the course bends gently.
  const double xh = scale_.xHeightPx;
  const int columns = std::max(4, int(2.0 * xh / step_));
  const int gapColumns = std::max(2, int(options_.maxGap * xh / step_));
  std::vector<Eigen::Vector2d> added;
  int gap = 0;
  double lastSlope = std::nan("");
  const Eigen::Vector2d start = dir > 0 ? line.points.back() : line.points.front();
  for (int round = 0; round < 1000; ++round) {
    const Eigen::Vector2d end = added.empty() ? start : added.back();
    detail::LineFit course;
    const auto addCourse = [&](const Eigen::Vector2d& p) {
      if (std::abs(p.x() - end.x()) <= 4 * xh) course.add(p.x(), p.y());
    };
    for (const auto& p : line.points) addCourse(p);
    for (const auto& p : added) addCourse(p);
    if (course.count() < 8) break;
    const double slope = std::clamp(course.slope(), -0.7, 0.7);
    if (std::isfinite(lastSlope) && std::abs(slope - lastSlope) > 0.15) break;  // a bend, not a curve
    lastSlope = slope;
    const auto rows = solve(end.x(), end.y(), dir, columns, std::nullopt, &occupied, slope);
    bool stopped = false;
    for (int c = 1; c <= columns; ++c) {
      const Eigen::Vector2d p(end.x() + dir * c * step_, rows[std::size_t(c)]);
      // Off the sheet, or into another line's rows (where the two meet, not more of this one).
      if (!onSheet(p.x(), p.y()) || rowHeld(occupied, p.x(), p.y())) {
        stopped = true;
        break;
      }
      added.push_back(p);
      if (evidenceAt(p.x(), p.y())) {
        gap = 0;
      } else if (++gap > gapColumns) {
        stopped = true;
        break;
      }
    }
    if (stopped) break;
  }
  // Keep up to the last evidence.
  while (!added.empty() && !evidenceAt(added.back().x(), added.back().y())) added.pop_back();
  if (added.empty()) return;
  added.insert(added.begin(), start);
  holdRows(occupied, added);
  added.erase(added.begin());
  if (dir > 0) {
    line.points.insert(line.points.end(), added.begin(), added.end());
  } else {
    line.points.insert(line.points.begin(), added.rbegin(), added.rend());
  }
}

bool BaselineTracer::rowHeld(const std::vector<std::vector<int>>& occupied, double x, double y) const {
  const int ix = std::clamp(int(x), 0, image_.width - 1);
  const auto& held = occupied[std::size_t(ix)];
  return std::any_of(held.begin(), held.end(), [&](int yo) { return std::abs(y - yo) < 0.5 * scale_.linePitchPx; });
}

void BaselineTracer::holdRows(std::vector<std::vector<int>>& occupied, const std::vector<Eigen::Vector2d>& points) const {
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d a = points[i], b = points[i + 1];
    const int xa = int(std::floor(std::min(a.x(), b.x()))), xb = int(std::ceil(std::max(a.x(), b.x())));
    for (int x = std::max(0, xa); x <= std::min(image_.width - 1, xb); ++x) {
      const double t = std::abs(b.x() - a.x()) > 1e-9 ? std::clamp((x - a.x()) / (b.x() - a.x()), 0.0, 1.0) : 0.0;
      occupied[std::size_t(x)].push_back(int(a.y() + t * (b.y() - a.y())));
    }
  }
}

void BaselineTracer::trimEndHook(std::vector<Eigen::Vector2d>& points, std::size_t committed) const {
  // The last columns had no stretch beyond them to steady the DP, and where the ink ends they
  // may hook into a descender or towards the next row; a baseline runs straight over a few
  // x-heights, so the end must follow the course of the points before it.
  const double window = 3 * scale_.xHeightPx, limit = options_.maxKink * scale_.xHeightPx;
  while (points.size() > committed + 1) {
    const Eigen::Vector2d end = points.back();
    detail::LineFit course;
    for (const auto& p : points) {
      const double d = std::abs(p.x() - end.x());
      if (d >= window && d <= 2 * window) course.add(p.x(), p.y());
    }
    if (course.count() < 4 || std::abs(end.y() - course.at(end.x())) <= limit) return;
    points.pop_back();
  }
}

TracedBaseline BaselineTracer::traceFrom(const Eigen::Vector2d& start, const std::vector<Eigen::Vector2d>& userPoints,
                                         bool toEnd) const {
  // Snap the start to the strongest baseline response within ±0.3 x-height.
  Eigen::Vector2d s = start;
  {
    const int x = int(std::floor(start.x()));
    const int r = std::max(1, int(0.3 * scale_.xHeightPx));
    double best = std::numeric_limits<double>::infinity();
    for (int d = -r; d <= r; ++d) {
      const int y = int(std::floor(start.y())) + d;
      if (response(x, y) < best) best = response(x, y), s.y() = y + 0.5;
    }
  }
  std::vector<Eigen::Vector2d> right, left;
  for (const auto& p : userPoints) (p.x() >= s.x() ? right : left).push_back(p);
  std::sort(right.begin(), right.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  std::sort(left.begin(), left.end(), [](const auto& a, const auto& b) { return a.x() > b.x(); });
  const auto r = traceDirection(s, right, +1, toEnd, nullptr);
  const auto l = traceDirection(s, left, -1, toEnd, nullptr);
  TracedBaseline out;
  out.points.assign(l.rbegin(), l.rend());
  out.points.push_back(s);
  out.points.insert(out.points.end(), r.begin(), r.end());
  double sum = 0;
  for (const auto& p : out.points) sum += -response(int(std::floor(p.x())), int(std::floor(p.y())));
  out.meanResponse = sum / double(out.points.size());
  return out;
}

std::vector<TracedBaseline> splitAtKinks(const TracedBaseline& line, double windowPx, double maxKinkPx, double minLengthPx) {
  const auto& p = line.points;
  const int n = int(p.size());
  std::vector<double> kink(std::size_t(n), 0.0);
  // Straight-line fits on each side of every point; the difference of their predictions
  // one window ahead is the bend.
  const auto fit = [&](int a, int b, double* slope, double* at, double x) {
    detail::LineFit f;
    for (int i = a; i < b; ++i) f.add(p[std::size_t(i)].x(), p[std::size_t(i)].y());
    *slope = f.slope();
    *at = f.at(x);
  };
  for (int i = 0; i < n; ++i) {
    int a = i, b = i;
    while (a > 0 && std::abs(p[std::size_t(a - 1)].x() - p[std::size_t(i)].x()) <= windowPx) --a;
    while (b + 1 < n && std::abs(p[std::size_t(b + 1)].x() - p[std::size_t(i)].x()) <= windowPx) ++b;
    if (i - a < 3 || b - i < 3) continue;
    double sl, al, sr, ar;
    fit(a, i + 1, &sl, &al, p[std::size_t(i)].x());
    fit(i, b + 1, &sr, &ar, p[std::size_t(i)].x());
    kink[std::size_t(i)] = std::abs(al - ar) + std::abs(sl - sr) * windowPx;
  }
  std::vector<TracedBaseline> out;
  std::vector<Eigen::Vector2d> piece;
  const auto flush = [&] {
    if (piece.size() >= 2 && std::abs(piece.back().x() - piece.front().x()) >= minLengthPx) {
      out.push_back({piece, line.meanResponse});
    }
    piece.clear();
  };
  for (int i = 0; i < n; ++i) {
    if (kink[std::size_t(i)] > maxKinkPx) {
      flush();
      continue;
    }
    piece.push_back(p[std::size_t(i)]);
  }
  flush();
  return out;
}

Result<std::vector<TracedBaseline>> BaselineTracer::traceAll(const JobContext& context) const {
  const double xh = scale_.xHeightPx, pitch = scale_.linePitchPx;
  const int strip = std::max(8, int(options_.seedStrip * xh));
  struct Seed {
    double x, y, strength;
  };
  std::vector<Seed> seeds;
  for (int x0 = 0; x0 < image_.width; x0 += strip / 2) {
    const int x1 = std::min(image_.width, x0 + strip);
    std::vector<double> prof(std::size_t(image_.height), 0.0);
    for (int y = 0; y < image_.height; ++y) {
      int count = 0;
      double s = 0;
      for (int x = x0; x < x1; x += 2) {
        if (!image_.valid(x, y)) continue;
        ++count;
        s += std::max(0.0, -response(x, y));
      }
      prof[std::size_t(y)] = count > 0 ? s / count : 0.0;
    }
    const int half = std::max(1, int(0.4 * pitch));
    for (int y = 0; y < image_.height; ++y) {
      const double v = prof[std::size_t(y)];
      if (v < options_.evidence) continue;
      bool peak = true;
      for (int j = std::max(0, y - half); j <= std::min(image_.height - 1, y + half) && peak; ++j) {
        peak = prof[std::size_t(j)] < v || (prof[std::size_t(j)] == v && j >= y);
      }
      if (peak) seeds.push_back({0.5 * (x0 + x1), y + 0.5, v});
    }
  }
  std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.strength > b.strength; });

  std::vector<std::vector<int>> occupied(std::size_t(image_.width));
  std::vector<TracedBaseline> lines;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    if (k % 16 == 0) {
      if (context.stopRequested()) return Error{ErrorCode::Cancelled, "tracing baselines was stopped"};
      context.progress(double(k) / double(seeds.size()), "tracing baselines");
    }
    // Snap the seed to the best row under its strip centre.
    Eigen::Vector2d s(seeds[k].x, seeds[k].y);
    {
      double best = std::numeric_limits<double>::infinity();
      const int r = std::max(1, int(0.3 * xh));
      for (int d = -r; d <= r; ++d) {
        const int y = int(seeds[k].y) + d;
        if (response(int(s.x()), y) < best) best = response(int(s.x()), y), s.y() = y + 0.5;
      }
    }
    if (rowHeld(occupied, s.x(), s.y()) || !onSheet(s.x(), s.y()) || !evidenceAt(s.x(), s.y())) continue;
    const auto r = traceDirection(s, {}, +1, true, &occupied);
    const auto l = traceDirection(s, {}, -1, true, &occupied);
    TracedBaseline line;
    line.points.assign(l.rbegin(), l.rend());
    line.points.push_back(s);
    line.points.insert(line.points.end(), r.begin(), r.end());
    for (auto& piece : splitAtKinks(line, 3.0 * xh, options_.maxKink * xh, options_.minLength * xh)) {
      double sum = 0;
      for (const auto& p : piece.points) sum += -response(int(std::floor(p.x())), int(std::floor(p.y())));
      piece.meanResponse = sum / double(piece.points.size());
      if (piece.meanResponse < options_.evidence) continue;
      // A trace that doubled back along a line already held (its own, or one found before) is
      // a copy of it, not another line.
      const auto held = std::count_if(piece.points.begin(), piece.points.end(),
                                      [&](const Eigen::Vector2d& p) { return rowHeld(occupied, p.x(), p.y()); });
      if (2 * held > std::ptrdiff_t(piece.points.size())) continue;
      holdRows(occupied, piece.points);
      lines.push_back(std::move(piece));
    }
  }
  lines = joinPiecesOfOneLine(std::move(lines), 12.0 * xh, options_.maxKink * xh, 6.0 * xh);
  for (auto& line : lines) {
    extendAlongCourse(line, +1, occupied);
    extendAlongCourse(line, -1, occupied);
  }
  std::sort(lines.begin(), lines.end(), [](const TracedBaseline& a, const TracedBaseline& b) {
    return a.points[a.points.size() / 2].y() < b.points[b.points.size() / 2].y();
  });
  context.progress(1.0, "tracing baselines");
  return lines;
}

std::vector<TracedBaseline> joinPiecesOfOneLine(std::vector<TracedBaseline> lines, double maxGapPx, double tolerancePx,
                                                double fitPx) {
  // Straight fit of a line's points within fitPx of one of its ends, evaluated at x.
  const auto endCourse = [&](const TracedBaseline& l, bool atEnd, double x) {
    detail::LineFit fit;
    const double from = atEnd ? l.points.back().x() : l.points.front().x();
    for (const auto& p : l.points) {
      if (std::abs(p.x() - from) <= fitPx) fit.add(p.x(), p.y());
    }
    return fit.count() >= 2 ? fit.at(x) : (atEnd ? l.points.back().y() : l.points.front().y());
  };
  for (bool joined = true; joined;) {
    joined = false;
    std::size_t bestA = 0, bestB = 0;
    double bestGap = maxGapPx;
    for (std::size_t a = 0; a < lines.size(); ++a) {
      for (std::size_t b = 0; b < lines.size(); ++b) {
        if (a == b) continue;
        const Eigen::Vector2d end = lines[a].points.back(), start = lines[b].points.front();
        const double gap = start.x() - end.x();
        if (!(gap > 0 && gap <= bestGap)) continue;
        // Each piece's course carried over the gap must meet the other piece.
        if (std::abs(endCourse(lines[a], true, start.x()) - start.y()) > tolerancePx ||
            std::abs(endCourse(lines[b], false, end.x()) - end.y()) > tolerancePx) {
          continue;
        }
        bestGap = gap, bestA = a, bestB = b, joined = true;
      }
    }
    if (joined) {
      TracedBaseline& a = lines[bestA];
      const TracedBaseline& b = lines[bestB];
      const double n = double(a.points.size() + b.points.size());
      a.meanResponse = (a.meanResponse * double(a.points.size()) + b.meanResponse * double(b.points.size())) / n;
      a.points.insert(a.points.end(), b.points.begin(), b.points.end());
      lines.erase(lines.begin() + std::ptrdiff_t(bestB));
    }
  }
  return lines;
}

}  // namespace recto::restore

