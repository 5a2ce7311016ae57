#include "recto/restore/page_edges.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <Eigen/Eigenvalues>

#include "recto/mesh/topology.h"

namespace recto::restore {

Status PageEdgeOptions::Check() const {
  if (!(windowMm > 0) || !(toleranceMm > 0) || !(minLengthMm > 0) || !(pointSpacingMm > 0)) {
    return Error{ErrorCode::BadInput, "page edge lengths must be positive"};
  }
  if (!(maxAngleDeg > 0 && maxAngleDeg < 45)) return Error{ErrorCode::BadInput, "page edge angle must be in (0, 45) degrees"};
  return {};
}

namespace {

enum class Course { None, Horizontal, Vertical };

// A closed outline: its vertices' positions and arc lengths from vertex 0.
struct Outline {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> arc;
  double total = 0;  // the loop's length

  [[nodiscard]] int size() const { return int(p.size()); }
  // Arc length from vertex `from` forward to vertex `to`.
  [[nodiscard]] double forward(int from, int to) const {
    const double d = arc[std::size_t(to)] - arc[std::size_t(from)];
    return d >= 0 ? d : d + total;
  }
  // The stretch first..last (forward) widened by up to `reach` of arc at each end, never
  // round the whole loop.
  [[nodiscard]] std::pair<int, int> widened(int first, int last, double reach) const {
    const int n = size();
    int a = first, b = last;
    while (forward((a - 1 + n) % n, first) <= reach && (a - 1 + n) % n != b) a = (a - 1 + n) % n;
    while (forward(last, (b + 1) % n) <= reach && (b + 1) % n != a) b = (b + 1) % n;
    return {a, b};
  }
};

// The outline stretch of about `window` around each vertex of a closed loop: straight within
// the tolerance, and which way it runs.
std::vector<Course> stretchCourses(const Outline& outline, const PageEdgeOptions& options) {
  const int n = outline.size();
  const auto& p = outline.p;
  const double maxAngle = options.maxAngleDeg * std::numbers::pi / 180.0;
  std::vector<Course> course(std::size_t(n), Course::None);
  for (int i = 0; i < n; ++i) {
    const auto [first, last] = outline.widened(i, i, 0.5 * options.windowMm);
    std::vector<int> members;
    for (int k = first;; k = (k + 1) % n) {
      members.push_back(k);
      if (k == last) break;
    }
    if (members.size() < 4) continue;
    // A zigzag or a stretch folded back on itself is not an edge, however thin.
    if ((p[std::size_t(last)] - p[std::size_t(first)]).norm() < 0.8 * outline.forward(first, last)) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int k : members) mean += p[std::size_t(k)];
    mean /= double(members.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (int k : members) cov += (p[std::size_t(k)] - mean) * (p[std::size_t(k)] - mean).transpose();
    cov /= double(members.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    if (std::sqrt(std::max(0.0, eig.eigenvalues()(0))) > options.toleranceMm) continue;
    const Eigen::Vector2d t = eig.eigenvectors().col(1);
    const double fromU = std::atan2(std::abs(t.y()), std::abs(t.x()));  // in [0, π/2]
    if (fromU < maxAngle) course[std::size_t(i)] = Course::Horizontal;
    else if (std::numbers::pi / 2 - fromU < maxAngle) course[std::size_t(i)] = Course::Vertical;
  }
  return course;
}

}  // namespace

Result<PageEdges> findIntactEdges(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv, const std::string& idPrefix,
                                  const PageEdgeOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= uv.rows())) {
    return Error{ErrorCode::BadInput, "the page map has fewer positions than the mesh has vertices"};
  }
  PageEdges out;
  const auto loops = mesh::boundaryLoops(F, int(uv.rows()));
  // The outline is the loop that spans the page; the others are holes.
  const std::vector<int>* loop = nullptr;
  double widest = -1;
  for (const auto& candidate : loops) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (int v : candidate) {
      lo = lo.cwiseMin(uv.row(v).transpose());
      hi = hi.cwiseMax(uv.row(v).transpose());
    }
    if (const double area = (hi - lo).prod(); candidate.size() >= 3 && area > widest) {
      widest = area;
      loop = &candidate;
    }
  }
  if (!loop) return out;
  const int n = int(loop->size());
  Outline outline;
  outline.p.resize(std::size_t(n));
  outline.arc.assign(std::size_t(n), 0.0);
  auto& p = outline.p;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    p[std::size_t(i)] = uv.row((*loop)[std::size_t(i)]).transpose();
    if (!p[std::size_t(i)].allFinite()) return Error{ErrorCode::BadInput, "the page map has non-finite positions"};
    if (i > 0) outline.arc[std::size_t(i)] = outline.arc[std::size_t(i) - 1] + (p[std::size_t(i)] - p[std::size_t(i) - 1]).norm();
    centre += p[std::size_t(i)] / double(n);
  }
  outline.total = outline.arc.back() + (p.front() - p.back()).norm();
  if (outline.total < 2 * options.windowMm) return out;
  const std::vector<Course> course = stretchCourses(outline, options);

  // A corner of one face at each outline vertex, for its surface point.
  std::vector<SurfacePoint> at(std::size_t(uv.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      SurfacePoint& s = at[std::size_t(F(f, c))];
      if (s.face >= 0) continue;
      s.face = int(f);
      s.barycentric = Eigen::Vector3d::Unit(c);
    }
  }

  // Runs of one course, walked from a vertex where the course changes (none: no corner, so
  // no edge either — a sheet is not one straight line).
  int start = -1;
  for (int i = 0; i < n && start < 0; ++i) {
    if (course[std::size_t(i)] != course[std::size_t((i + n - 1) % n)]) start = i;
  }
  if (start < 0) return out;
  int tops = 0, bottoms = 0, lefts = 0, rights = 0;
  for (int k = 0; k < n;) {
    const int first = (start + k) % n;
    const Course c = course[std::size_t(first)];
    int length = 1;
    while (length < n - k && course[std::size_t((first + length) % n)] == c) ++length;
    k += length;
    if (c == Course::None) continue;
    const int last = (first + length - 1) % n;
    // Each member's whole stretch was straight: the run covers half a window beyond its ends.
    const auto [a, b] = outline.widened(first, last, 0.5 * options.windowMm);
    if (outline.forward(a, b) < options.minLengthMm) continue;
    std::vector<int> picked;
    double since = 0;
    for (int v = a;; v = (v + 1) % n) {
      if (picked.empty() || since >= options.pointSpacingMm || v == b) {
        if (!picked.empty() && v == b && since < 0.5 * options.pointSpacingMm) picked.back() = v;
        else picked.push_back(v);
        since = 0;
      }
      if (v == b) break;
      since += (p[std::size_t((v + 1) % n)] - p[std::size_t(v)]).norm();
    }
    if (picked.size() < 2) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int v : picked) mean += p[std::size_t(v)] / double(picked.size());
    // Page order: left to right, top to bottom (v up).
    std::sort(picked.begin(), picked.end(), [&](int x, int y) {
      return c == Course::Horizontal ? p[std::size_t(x)].x() < p[std::size_t(y)].x() : p[std::size_t(x)].y() > p[std::size_t(y)].y();
    });
    std::vector<SurfacePoint> points;
    for (int v : picked) points.push_back(at[std::size_t((*loop)[std::size_t(v)])]);
    if (c == Course::Horizontal) {
      const bool top = mean.y() > centre.y();
      TextLine line;
      line.id = idPrefix + (top ? "-top-" + std::to_string(++tops) : "-bottom-" + std::to_string(++bottoms));
      line.points = std::move(points);
      out.horizontals.push_back(std::move(line));
    } else {
      const bool left = mean.x() < centre.x();
      Vertical vertical;
      vertical.id = idPrefix + (left ? "-left-" + std::to_string(++lefts) : "-right-" + std::to_string(++rights));
      vertical.points = std::move(points);
      vertical.origin = Origin::Automatic;
      out.verticals.push_back(std::move(vertical));
    }
  }
  return out;
}

}  // namespace recto::restore
