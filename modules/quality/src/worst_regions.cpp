#include "recto/quality/worst_regions.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

#include "recto/quality/quality_report.h"

namespace recto::quality {
namespace {

// Vertex neighbours through the edges of F.
std::vector<std::vector<int>> vertexNeighbours(Eigen::Index vertices, const Eigen::MatrixX3i& F) {
  std::vector<std::vector<int>> adjacent;
  adjacent.resize(std::size_t(vertices));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      adjacent[std::size_t(F(f, k))].push_back(F(f, (k + 1) % 3));
      adjacent[std::size_t(F(f, (k + 1) % 3))].push_back(F(f, k));
    }
  }
  for (auto& a : adjacent) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adjacent;
}

// Per vertex: the geodesic-ish distance (along edges, mm) to the sheet's border, capped.
std::vector<double> distanceToBorder(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                     const std::vector<std::vector<int>>& adjacent, double cap) {
  // Border vertices: on an edge used by one face.
  std::vector<std::pair<int, int>> edges;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::minmax(F(f, k), F(f, (k + 1) % 3)));
  }
  std::sort(edges.begin(), edges.end());
  std::vector<double> d(std::size_t(V.rows()), cap);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) {
      for (int v : {edges[i].first, edges[i].second}) {
        d[std::size_t(v)] = 0;
        queue.emplace(0.0, v);
      }
    }
    i = j;
  }
  while (!queue.empty()) {
    const auto [dist, v] = queue.top();
    queue.pop();
    if (dist > d[std::size_t(v)]) continue;
    for (int w : adjacent[std::size_t(v)]) {
      const double nd = dist + (V.row(v) - V.row(w)).norm();
      if (nd < d[std::size_t(w)]) {
        d[std::size_t(w)] = nd;
        queue.emplace(nd, w);
      }
    }
  }
  return d;
}

std::string placeName(const Eigen::Vector3d& centre, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const auto third = [](double x, double a, double b) { return b > a ? std::clamp(int(3 * (x - a) / (b - a)), 0, 2) : 1; };
  const int col = third(centre.x(), lo.x(), hi.x());
  const int row = third(centre.y(), lo.y(), hi.y());  // +y is the top
  static const char* rows[] = {"bottom", "middle", "top"};
  static const char* cols[] = {"left", "centre", "right"};
  if (row == 1 && col == 1) return "centre";
  if (row == 1) return std::string("middle ") + cols[col];
  if (col == 1) return std::string(rows[row]) + " centre";
  return std::string(rows[row]) + " " + cols[col];
}

}  // namespace

std::vector<WorstRegion> worstRegions(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& N,
                                      const Eigen::VectorXd& dpi, double thresholdDpi, int maxRegions,
                                      double minAreaMm2) {
  const Eigen::Index n = V.rows();
  if (n == 0 || F.rows() == 0 || dpi.size() != n || N.rows() != n) return {};
  const auto adjacent = vertexNeighbours(n, F);
  const Eigen::VectorXd area = vertexAreas(V, F);
  const auto below = [&](Eigen::Index v) { return !(dpi(v) >= thresholdDpi); };  // NaN counts as below
  constexpr double kEdgeMm = 10.0;
  const std::vector<double> border = distanceToBorder(V, F, adjacent, kEdgeMm * 2);
  const Eigen::Vector3d lo = V.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = V.colwise().maxCoeff().transpose();

  std::vector<int> component(std::size_t(n), -1);
  std::vector<WorstRegion> regions;
  for (Eigen::Index seed = 0; seed < n; ++seed) {
    if (!below(seed) || component[std::size_t(seed)] >= 0) continue;
    const int id = int(regions.size());
    std::vector<int> members{int(seed)};
    component[std::size_t(seed)] = id;
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (int w : adjacent[std::size_t(members[i])]) {
        if (below(w) && component[std::size_t(w)] < 0) {
          component[std::size_t(w)] = id;
          members.push_back(w);
        }
      }
    }
    WorstRegion r;
    double seenArea = 0, dpiSum = 0, unseen = 0, nearBorder = 0, creased = 0;
    for (int v : members) {
      const double a = area(v);
      r.areaMm2 += a;
      r.centre += a * V.row(v).transpose();
      if (std::isnan(dpi(v))) {
        unseen += a;
      } else {
        seenArea += a;
        dpiSum += a * dpi(v);
      }
      if (border[std::size_t(v)] < kEdgeMm) nearBorder += a;
      // A fold or crease: the normal turns by more than 30° to a neighbour.
      for (int w : adjacent[std::size_t(v)]) {
        if (N.row(v).dot(N.row(w)) < std::cos(30.0 * M_PI / 180.0)) {
          creased += a;
          break;
        }
      }
    }
    if (r.areaMm2 <= 0) continue;
    r.centre /= r.areaMm2;
    r.meanDpi = seenArea > 0 ? dpiSum / seenArea : 0.0;
    r.unseenFraction = unseen / r.areaMm2;
    r.kind = nearBorder > 0.5 * r.areaMm2 ? "edge" : creased > 0.1 * r.areaMm2 ? "fold or crease" : "interior";
    r.place = placeName(r.centre, lo, hi);
    regions.push_back(r);
  }
  regions.erase(std::remove_if(regions.begin(), regions.end(), [&](const WorstRegion& r) { return r.areaMm2 < minAreaMm2; }),
                regions.end());
  std::sort(regions.begin(), regions.end(), [](const WorstRegion& a, const WorstRegion& b) { return a.areaMm2 > b.areaMm2; });
  if (int(regions.size()) > maxRegions) regions.resize(std::size_t(std::max(0, maxRegions)));
  return regions;
}

}  // namespace recto::quality
