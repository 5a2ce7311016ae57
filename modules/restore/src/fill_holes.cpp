#include "recto/restore/fill_holes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "recto/mesh/topology.h"
#include "recto/mesh/triangle_mesh.h"

namespace recto::restore {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Ear clipping of a counter-clockwise simple polygon; each step takes the ear whose smallest
/// angle is largest (better-shaped fill triangles). Returns index triples into `q`.
bool earClip(const std::vector<Eigen::Vector2d>& q, double minArea, std::vector<std::array<int, 3>>& out) {
  std::vector<int> ring(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) ring[i] = int(i);
  const auto minAngle = [&](int a, int b, int c) {
    const Eigen::Vector2d p[3] = {q[std::size_t(a)], q[std::size_t(b)], q[std::size_t(c)]};
    double m = M_PI;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d u = p[(k + 1) % 3] - p[k], w = p[(k + 2) % 3] - p[k];
      m = std::min(m, std::atan2(std::abs(cross2(u, w)), u.dot(w)));
    }
    return m;
  };
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    int best = -1;
    double bestQuality = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const int a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
      const Eigen::Vector2d &pa = q[std::size_t(a)], &pb = q[std::size_t(b)], &pc = q[std::size_t(c)];
      if (0.5 * cross2(pb - pa, pc - pa) <= minArea) continue;
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        const int v = ring[j];
        if (v == a || v == b || v == c) continue;
        const Eigen::Vector2d& p = q[std::size_t(v)];
        empty = !(cross2(pb - pa, p - pa) >= 0 && cross2(pc - pb, p - pb) >= 0 && cross2(pa - pc, p - pc) >= 0);
      }
      if (!empty) continue;
      const double quality = minAngle(a, b, c);
      if (quality > bestQuality) {
        bestQuality = quality;
        best = int(i);
      }
    }
    if (best < 0) return false;
    const std::size_t i = std::size_t(best);
    out.push_back({ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]});
    ring.erase(ring.begin() + std::ptrdiff_t(i));
  }
  const Eigen::Vector2d &pa = q[std::size_t(ring[0])], &pb = q[std::size_t(ring[1])], &pc = q[std::size_t(ring[2])];
  if (0.5 * cross2(pb - pa, pc - pa) <= minArea) return false;
  out.push_back({ring[0], ring[1], ring[2]});
  return true;
}

/// A triangulation's weight, compared worst bend first, then area (Liepa 2003).
struct FillWeight {
  double bend = std::numeric_limits<double>::infinity();  ///< largest angle between neighbouring normals
  double area = std::numeric_limits<double>::infinity();
  [[nodiscard]] bool operator<(const FillWeight& o) const { return bend < o.bend || (bend == o.bend && area < o.area); }
};

/// The least-bending triangulation of a 3D loop `p` (counter-clockwise seen from the front) by
/// dynamic programming over its sub-polygons. `outside[i]` is the unit normal of the mesh face
/// across the loop edge (i, i+1 mod n); `hasEdge(i, j)` says whether the mesh already joins loop
/// vertices i and j (such a diagonal would make an edge with three faces). Index triples into p.
template <class HasEdge>
bool triangulateOutline(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& outside,
                        const HasEdge& hasEdge, double minArea, std::vector<std::array<int, 3>>& out) {
  const int n = int(p.size());
  const auto at = [n](int i, int j) { return std::size_t(i) * std::size_t(n) + std::size_t(j); };
  std::vector<FillWeight> weight(std::size_t(n) * std::size_t(n));
  std::vector<int> apex(std::size_t(n) * std::size_t(n), -1);
  std::vector<Eigen::Vector3d> normal(std::size_t(n) * std::size_t(n), Eigen::Vector3d::Zero());
  const auto bendAcross = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  };
  // The normal of the face beyond edge (i, j) of a sub-polygon: the mesh's for a loop edge,
  // the chosen triangle of sub-polygon (i, j) for a diagonal.
  const auto beyond = [&](int i, int j) -> const Eigen::Vector3d& {
    return j == i + 1 ? outside[std::size_t(i)] : normal[at(i, j)];
  };
  for (int i = 0; i + 1 < n; ++i) weight[at(i, i + 1)] = FillWeight{0, 0};
  for (int span = 2; span < n; ++span) {
    for (int i = 0; i + span < n; ++i) {
      const int j = i + span;
      if (!(i == 0 && j == n - 1) && hasEdge(i, j)) continue;
      for (int k = i + 1; k < j; ++k) {
        const FillWeight &left = weight[at(i, k)], &right = weight[at(k, j)];
        if (!std::isfinite(left.area) || !std::isfinite(right.area)) continue;
        const Eigen::Vector3d c = (p[std::size_t(k)] - p[std::size_t(i)]).cross(p[std::size_t(j)] - p[std::size_t(i)]);
        const double area = 0.5 * c.norm();
        if (area <= minArea) continue;
        const Eigen::Vector3d nt = c / (2 * area);
        double bend = std::max({left.bend, right.bend, bendAcross(nt, beyond(i, k)), bendAcross(nt, beyond(k, j))});
        if (i == 0 && j == n - 1) bend = std::max(bend, bendAcross(nt, outside[std::size_t(n - 1)]));
        const FillWeight w{bend, left.area + right.area + area};
        if (w < weight[at(i, j)]) {
          weight[at(i, j)] = w;
          apex[at(i, j)] = k;
          normal[at(i, j)] = nt;
        }
      }
    }
  }
  if (apex[at(0, n - 1)] < 0) return false;
  std::vector<std::array<int, 2>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int k = apex[at(i, j)];
    out.push_back({i, k, j});
    todo.push_back({i, k});
    todo.push_back({k, j});
  }
  return true;
}

}  // namespace

Result<Eigen::MatrixX3i> fillHoles(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, int* holes) {
  const auto loops = mesh::boundaryLoops(F, int(V.rows()));
  if (loops.empty()) return Error{ErrorCode::BadInput, "the mesh has no boundary (a closed surface is not a sheet)"};
  // The outline triangulation is cubic in time and quadratic in memory in the loop's length
  // (600 vertices: 16 MB); a longer hole whose outline folds is not a gap to close.
  constexpr std::size_t kMaxOutline = 600;
  const Eigen::MatrixX3d faceN = mesh::faceNormals(V, F);
  const Eigen::VectorXd faceA = mesh::faceAreas(V, F);
  std::vector<std::vector<int>> facesOf(std::size_t(V.rows()));
  if (loops.size() > 1) {
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      for (int c = 0; c < 3; ++c) facesOf[std::size_t(F(f, c))].push_back(int(f));
    }
  }
  const auto faceHas = [&](int f, int v) { return F(f, 0) == v || F(f, 1) == v || F(f, 2) == v; };
  std::vector<std::array<int, 3>> added;
  const double diagonal = mesh::boundingBoxDiagonal(V);
  const double minArea = 1e-10 * diagonal * diagonal;
  for (std::size_t h = 1; h < loops.size(); ++h) {
    const auto& loop = loops[h];
    // Faces' orientation runs a hole clockwise seen from the front: reversed it is
    // counter-clockwise, the orientation the fill faces need to match their neighbours.
    const std::vector<int> ring(loop.rbegin(), loop.rend());
    const std::size_t n = ring.size();
    // The loop's plane: centroid and the area-weighted normal of the faces around it.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    for (int v : ring) {
      centre += V.row(v).transpose();
      for (int f : facesOf[std::size_t(v)]) normal += faceA(f) * faceN.row(f).transpose();
    }
    centre /= double(n);
    std::vector<std::array<int, 3>> tris;
    bool closed = false;
    if (normal.norm() > 0) {
      normal.normalize();
      const Eigen::Vector3d a = normal.unitOrthogonal(), b = normal.cross(a);
      std::vector<Eigen::Vector2d> q;
      for (int v : ring) {
        const Eigen::Vector3d d = V.row(v).transpose() - centre;
        q.emplace_back(d.dot(a), d.dot(b));
      }
      closed = earClip(q, minArea, tris);
    }
    if (!closed && n <= kMaxOutline) {
      tris.clear();
      std::vector<Eigen::Vector3d> p(n), outside(n, Eigen::Vector3d::Zero());
      for (std::size_t i = 0; i < n; ++i) {
        p[i] = V.row(ring[i]).transpose();
        // The one face with the boundary edge ring[i] → ring[i+1].
        const int u = ring[i], w = ring[(i + 1) % n];
        for (int f : facesOf[std::size_t(u)]) {
          if (faceHas(f, w)) outside[i] = faceN.row(f).transpose();
        }
      }
      const auto hasEdge = [&](int i, int j) {
        const int u = ring[std::size_t(i)], w = ring[std::size_t(j)];
        return std::any_of(facesOf[std::size_t(u)].begin(), facesOf[std::size_t(u)].end(),
                           [&](int f) { return faceHas(f, w); });
      };
      closed = triangulateOutline(p, outside, hasEdge, minArea, tris);
    }
    if (!closed) {
      return Error{ErrorCode::BadInput, "hole " + std::to_string(h) + " (" + std::to_string(n) +
                                            " boundary vertices) cannot be closed: " +
                                            (n > kMaxOutline ? "its outline is too long and folds over itself"
                                                             : "every way to close it needs a degenerate "
                                                               "triangle or an edge the mesh already has")};
    }
    for (const auto& t : tris) added.push_back({ring[std::size_t(t[0])], ring[std::size_t(t[1])], ring[std::size_t(t[2])]});
  }
  Eigen::MatrixX3i out(F.rows() + Eigen::Index(added.size()), 3);
  out.topRows(F.rows()) = F;
  for (std::size_t i = 0; i < added.size(); ++i) {
    out.row(F.rows() + Eigen::Index(i)) << added[i][0], added[i][1], added[i][2];
  }
  if (holes != nullptr) *holes = int(loops.size()) - 1;
  return out;
}

}  // namespace recto::restore
