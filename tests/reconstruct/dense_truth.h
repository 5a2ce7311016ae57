#pragma once
// Accuracy of a dense cloud against a synthetic folio's true sheet mesh: distances of the fused
// points to the surface, normal errors and coverage of the visible sheet. Shared by the dense
// stereo tests and bench/reconstruct/dense_bench.cpp.
//
// The truth mesh is the sheet alone; the table (black velvet), the colour checker and the ball
// bearings beside it are not in it. Points are therefore judged only over the sheet's outline
// seen from above (its xy footprint, rasterised on a 1 mm grid and shrunk by 2 mm), where
// everything a camera sees is sheet.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "recto/mesh/triangle_mesh.h"
#include "recto/reconstruct/camera.h"
#include "recto/reconstruct/dense_stereo.h"
#include "recto/reconstruct/visibility.h"

namespace recto::reconstruct::test {

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
inline Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                         const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// Point-to-mesh distances up to `cell` (farther points report +∞), with a uniform grid of
/// triangles.
class MeshDistance {
 public:
  MeshDistance(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, double cell) : V_(V), F_(F), cell_(cell) {
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      Eigen::Vector3d lo = V.row(F(f, 0)).transpose(), hi = lo;
      for (int k = 1; k < 3; ++k) {
        lo = lo.cwiseMin(V.row(F(f, k)).transpose());
        hi = hi.cwiseMax(V.row(F(f, k)).transpose());
      }
      const Eigen::Vector3i a = index(lo), b = index(hi);
      for (int x = a.x(); x <= b.x(); ++x)
        for (int y = a.y(); y <= b.y(); ++y)
          for (int z = a.z(); z <= b.z(); ++z) cells_[key({x, y, z})].push_back(int(f));
    }
  }
  /// Distance from p to the mesh and the nearest face (−1 when farther than the cell size).
  double distance(const Eigen::Vector3d& p, int* face = nullptr) const {
    double best = std::numeric_limits<double>::infinity();
    int bestFace = -1;
    const Eigen::Vector3i c = index(p);
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z) {
          auto it = cells_.find(key(c + Eigen::Vector3i(x, y, z)));
          if (it == cells_.end()) continue;
          for (int f : it->second) {
            const double d = (closestOnTriangle(p, V_.row(F_(f, 0)).transpose(), V_.row(F_(f, 1)).transpose(), V_.row(F_(f, 2)).transpose()) - p).norm();
            if (d < best) {
              best = d;
              bestFace = f;
            }
          }
        }
    if (best > cell_) return std::numeric_limits<double>::infinity();
    if (face != nullptr) *face = bestFace;
    return best;
  }

 private:
  [[nodiscard]] Eigen::Vector3i index(const Eigen::Vector3d& p) const { return (p / cell_).array().floor().cast<int>().matrix(); }
  static std::int64_t key(const Eigen::Vector3i& i) {
    return (std::int64_t(i.x() + (1 << 20)) << 42) | (std::int64_t(i.y() + (1 << 20)) << 21) | std::int64_t(i.z() + (1 << 20));
  }
  const Eigen::MatrixX3d& V_;
  const Eigen::MatrixX3i& F_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

/// The sheet's outline seen from above on a 1 mm grid, shrunk by `shrinkMm`.
class SheetFootprint {
 public:
  SheetFootprint(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, int shrinkMm = 2) {
    lo_ = (V.leftCols<2>().colwise().minCoeff().transpose().array() - 4).matrix();
    const Eigen::Vector2d hi = (V.leftCols<2>().colwise().maxCoeff().transpose().array() + 4).matrix();
    w_ = int(hi.x() - lo_.x()) + 1;
    h_ = int(hi.y() - lo_.y()) + 1;
    std::vector<char> full(std::size_t(w_) * h_, 0);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const Eigen::Vector2d a = V.row(F(f, 0)).head<2>().transpose() - lo_, b = V.row(F(f, 1)).head<2>().transpose() - lo_,
                            c = V.row(F(f, 2)).head<2>().transpose() - lo_;
      const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      if (std::abs(area) < 1e-12) continue;
      const int x0 = int(std::floor(std::min({a.x(), b.x(), c.x()}))), x1 = int(std::ceil(std::max({a.x(), b.x(), c.x()})));
      const int y0 = int(std::floor(std::min({a.y(), b.y(), c.y()}))), y1 = int(std::ceil(std::max({a.y(), b.y(), c.y()})));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const Eigen::Vector2d p(x + 0.5, y + 0.5);
          auto edge = [&](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
            return ((v - u).x() * (p - u).y() - (v - u).y() * (p - u).x()) / area;
          };
          if (edge(a, b) >= -1e-9 && edge(b, c) >= -1e-9 && edge(c, a) >= -1e-9 && x >= 0 && y >= 0 && x < w_ && y < h_)
            full[std::size_t(y) * w_ + x] = 1;
        }
    }
    mask_ = full;
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        bool inside = true;
        for (int dy = -shrinkMm; dy <= shrinkMm && inside; ++dy)
          for (int dx = -shrinkMm; dx <= shrinkMm && inside; ++dx) {
            const int u = x + dx, v = y + dy;
            inside = u >= 0 && v >= 0 && u < w_ && v < h_ && full[std::size_t(v) * w_ + u];
          }
        mask_[std::size_t(y) * w_ + x] = inside ? 1 : 0;
      }
  }
  [[nodiscard]] bool contains(double x, double y) const {
    const int u = int(std::floor(x - lo_.x())), v = int(std::floor(y - lo_.y()));
    return u >= 0 && v >= 0 && u < w_ && v < h_ && mask_[std::size_t(v) * w_ + u] != 0;
  }

 private:
  Eigen::Vector2d lo_;
  int w_ = 0, h_ = 0;
  std::vector<char> mask_;
};

/// Figures of a cloud against the truth (distances in the mesh's unit, mm for a folio).
struct CloudAccuracy {
  int evaluated = 0;             ///< points over the sheet footprint
  double medianDistance = 0;     ///< to the true surface
  double p95Distance = 0;
  double within1mm = 0;          ///< fraction of evaluated points
  double normalsWithin15 = 0;    ///< fraction with the normal within 15° of the true one
  double medianNormalDeg = 0;
  /// Area fraction of the sheet seen by ≥ `minCameras` cameras with a fused point within 2 mm.
  double coverage = 0;
  /// The same over the sheet seen by ≥ 2 cameras (what two-view stereo could reach at best).
  double coverageTwoViews = 0;
};

inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = std::size_t(q * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

/// Evaluates `cloud` against the sheet mesh V, F seen by `cameras`. Coverage counts the sheet
/// seen by at least `minCameras` cameras: a fused point needs its reference view and
/// DenseOptions::minConsistentViews agreeing views, so pass 1 + minConsistentViews.
inline CloudAccuracy evaluateCloud(const DenseCloud& cloud, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                   const std::vector<Camera>& cameras, int minCameras) {
  const MeshDistance distance(V, F, 4.0);
  const SheetFootprint footprint(V, F);
  Eigen::MatrixX3d faceN = mesh::faceNormals(V, F);
  if (faceN.col(2).sum() < 0) faceN = -faceN;  // the sheet lies face up: true normals point up
  std::vector<double> distances, angles;
  CloudAccuracy a;
  for (Eigen::Index i = 0; i < cloud.points.rows(); ++i) {
    const Eigen::Vector3d p = cloud.points.row(i).transpose();
    if (!footprint.contains(p.x(), p.y())) continue;
    int face = -1;
    const double d = distance.distance(p, &face);
    distances.push_back(d);
    if (face >= 0) {
      const double c = std::clamp(cloud.normals.row(i).dot(faceN.row(face)), -1.0, 1.0);
      angles.push_back(std::acos(c) * 180 / std::numbers::pi);
    } else {
      angles.push_back(180);
    }
  }
  a.evaluated = int(distances.size());
  if (distances.empty()) return a;
  a.medianDistance = quantile(distances, 0.5);
  a.p95Distance = quantile(distances, 0.95);
  a.within1mm = double(std::count_if(distances.begin(), distances.end(), [](double d) { return d <= 1.0; })) / double(distances.size());
  a.normalsWithin15 = double(std::count_if(angles.begin(), angles.end(), [](double d) { return d <= 15.0; })) / double(angles.size());
  a.medianNormalDeg = quantile(angles, 0.5);

  // Coverage: vertices over the footprint seen by two cameras, weighted by their area.
  const Eigen::MatrixX3d N = normalsFacingCameras(V, mesh::vertexNormals(V, F), cameras);
  const Visibility visibility = computeVisibility(V, F, N, cameras, VisibilityOptions{}, JobContext::none()).value();
  const Eigen::VectorXd areas = mesh::faceAreas(V, F);
  Eigen::VectorXd vertexArea = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) vertexArea(F(f, k)) += areas(f) / 3;
  const double cell = 2.0;
  std::unordered_map<std::int64_t, std::vector<Eigen::Index>> grid;
  auto key = [&](const Eigen::Vector3i& c) {
    return (std::int64_t(c.x() + (1 << 20)) << 42) | (std::int64_t(c.y() + (1 << 20)) << 21) | std::int64_t(c.z() + (1 << 20));
  };
  for (Eigen::Index i = 0; i < cloud.points.rows(); ++i)
    grid[key((cloud.points.row(i).transpose() / cell).array().floor().cast<int>().matrix())].push_back(i);
  double seen = 0, covered = 0, seenTwo = 0, coveredTwo = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    int cams = 0;
    for (std::size_t c = 0; c < cameras.size(); ++c) cams += visibility.sees(c, v) ? 1 : 0;
    const Eigen::Vector3d p = V.row(v).transpose();
    if (cams < 2 || !footprint.contains(p.x(), p.y())) continue;
    const Eigen::Vector3i c = (p / cell).array().floor().cast<int>().matrix();
    bool hit = false;
    for (int x = -1; x <= 1 && !hit; ++x)
      for (int y = -1; y <= 1 && !hit; ++y)
        for (int z = -1; z <= 1 && !hit; ++z) {
          auto it = grid.find(key(c + Eigen::Vector3i(x, y, z)));
          if (it == grid.end()) continue;
          for (Eigen::Index i : it->second) {
            if ((cloud.points.row(i).transpose() - p).norm() <= cell) {
              hit = true;
              break;
            }
          }
        }
    seenTwo += vertexArea(v);
    coveredTwo += hit ? vertexArea(v) : 0;
    if (cams >= minCameras) {
      seen += vertexArea(v);
      covered += hit ? vertexArea(v) : 0;
    }
  }
  a.coverage = seen > 0 ? covered / seen : 0;
  a.coverageTwoViews = seenTwo > 0 ? coveredTwo / seenTwo : 0;
  return a;
}

}  // namespace recto::reconstruct::test
