#include "recto/reconstruct/sheet_cleanup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <numeric>
#include <random>
#include <set>

#include <Eigen/Eigenvalues>

#include "recto/core/log.h"
#include "sheet_remesh.h"

namespace recto::reconstruct {
namespace {

double luma(const mesh::TriangleMesh& m, Eigen::Index v) {
  return 0.2126 * m.C(v, 0) + 0.7152 * m.C(v, 1) + 0.0722 * m.C(v, 2);
}

double medianEdgeLength(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  std::vector<double> len;
  len.reserve(std::size_t(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) len.push_back((V.row(F(f, k)) - V.row(F(f, (k + 1) % 3))).norm());
  }
  if (len.empty()) return 0.0;
  std::nth_element(len.begin(), len.begin() + std::ptrdiff_t(len.size() / 2), len.end());
  return len[len.size() / 2];
}

// Keeps the faces with keep[f], drops unreferenced vertices (carrying colours along).
void keepFaces(mesh::TriangleMesh& m, const std::vector<char>& keep) {
  std::vector<int> newIndex(std::size_t(m.V.rows()), -1);
  Eigen::Index nf = 0;
  int nv = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    if (!keep[std::size_t(f)]) continue;
    for (int k = 0; k < 3; ++k) {
      int& idx = newIndex[std::size_t(m.F(f, k))];
      if (idx < 0) idx = nv++;
    }
    ++nf;
  }
  Eigen::MatrixX3i F(nf, 3);
  nf = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    if (!keep[std::size_t(f)]) continue;
    for (int k = 0; k < 3; ++k) F(nf, k) = newIndex[std::size_t(m.F(f, k))];
    ++nf;
  }
  Eigen::MatrixX3d V(nv, 3);
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 3> C(m.C.rows() == m.V.rows() ? nv : 0, 3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const int idx = newIndex[std::size_t(v)];
    if (idx < 0) continue;
    V.row(idx) = m.V.row(v);
    if (C.rows() > 0) C.row(idx) = m.C.row(v);
  }
  m.V = std::move(V);
  m.F = std::move(F);
  m.C = std::move(C);
  m.N.resize(0, 3);
}

// Copies vertices as splitAlongEdges says.
void applySplit(mesh::TriangleMesh& m, const SplitMesh& split) {
  Eigen::MatrixX3d V(Eigen::Index(split.source.size()), 3);
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 3> C(m.C.rows() == m.V.rows() ? V.rows() : 0, 3);
  for (std::size_t i = 0; i < split.source.size(); ++i) {
    V.row(Eigen::Index(i)) = m.V.row(split.source[i]);
    if (C.rows() > 0) C.row(Eigen::Index(i)) = m.C.row(split.source[i]);
  }
  m.V = std::move(V);
  m.C = std::move(C);
  m.F = split.F;
}

// One non-separating cycle of a surface with genus > 0 (tree–cotree, Eppstein 2003), on the
// surface closed by a cone over every boundary loop; the cones' vertices are leaves of the
// primal tree and their spokes go into the dual tree first, so the cycle uses real edges only.
// Returns the shortest such cycle as vertex pairs, empty when there is none.
std::vector<Eigen::Vector2i> nonSeparatingCycle(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  const int nv = int(V.rows());
  const auto loops = mesh::boundaryLoops(F, nv);
  // Closed surface: faces F plus cone faces (b, a, apex) for every boundary edge a→b.
  std::vector<Eigen::Vector3i> faces;
  for (Eigen::Index f = 0; f < F.rows(); ++f) faces.emplace_back(F.row(f).transpose());
  const int realFaces = int(faces.size());
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const int apex = nv + int(l);
    for (std::size_t i = 0; i < loops[l].size(); ++i) {
      faces.emplace_back(loops[l][(i + 1) % loops[l].size()], loops[l][i], apex);
    }
  }
  Eigen::MatrixX3i G(Eigen::Index(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) G.row(Eigen::Index(i)) = faces[i].transpose();
  const int total = nv + int(loops.size());
  const auto topo = mesh::edgeTopology(G, total);
  const Eigen::Index ne = topo.edges.rows();
  // Primal BFS tree over the real vertices, then one spoke per apex.
  std::vector<std::vector<std::pair<int, int>>> adj(static_cast<std::size_t>(total));
  for (Eigen::Index e = 0; e < ne; ++e) {
    adj[std::size_t(topo.edges(e, 0))].push_back({topo.edges(e, 1), int(e)});
    adj[std::size_t(topo.edges(e, 1))].push_back({topo.edges(e, 0), int(e)});
  }
  std::vector<int> parent(std::size_t(total), -1), parentEdge(std::size_t(total), -1), depth(std::size_t(total), -1);
  std::vector<char> inTree(std::size_t(ne), 0);
  std::deque<int> queue = {0};
  depth[0] = 0;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (auto [w, e] : adj[std::size_t(v)]) {
      if (w >= nv || depth[std::size_t(w)] >= 0) continue;
      depth[std::size_t(w)] = depth[std::size_t(v)] + 1;
      parent[std::size_t(w)] = v;
      parentEdge[std::size_t(w)] = e;
      inTree[std::size_t(e)] = 1;
      queue.push_back(w);
    }
  }
  for (int a = nv; a < total; ++a) {
    for (auto [w, e] : adj[std::size_t(a)]) {
      if (depth[std::size_t(w)] < 0) continue;
      depth[std::size_t(a)] = depth[std::size_t(w)] + 1;
      parent[std::size_t(a)] = w;
      parentEdge[std::size_t(a)] = e;
      inTree[std::size_t(e)] = 1;
      break;
    }
  }
  // Dual spanning tree (Kruskal) over edges not in the primal tree, spokes first.
  std::vector<int> uf(faces.size());
  std::iota(uf.begin(), uf.end(), 0);
  auto find = [&](int x) {
    while (uf[std::size_t(x)] != x) x = uf[std::size_t(x)] = uf[std::size_t(uf[std::size_t(x)])];
    return x;
  };
  std::vector<char> inCotree(std::size_t(ne), 0);
  for (int pass = 0; pass < 2; ++pass) {
    for (Eigen::Index e = 0; e < ne; ++e) {
      const bool spoke = topo.edges(e, 1) >= nv;
      if (inTree[std::size_t(e)] || spoke != (pass == 0) || topo.edgeFaces(e, 1) < 0) continue;
      const int a = find(topo.edgeFaces(e, 0)), b = find(topo.edgeFaces(e, 1));
      if (a == b) continue;
      uf[std::size_t(a)] = b;
      inCotree[std::size_t(e)] = 1;
    }
  }
  (void)realFaces;
  std::vector<Eigen::Vector2i> best;
  double bestLength = std::numeric_limits<double>::infinity();
  for (Eigen::Index e = 0; e < ne; ++e) {
    if (inTree[std::size_t(e)] || inCotree[std::size_t(e)]) continue;
    int a = topo.edges(e, 0), b = topo.edges(e, 1);
    if (a >= nv || b >= nv) continue;
    std::vector<Eigen::Vector2i> cycle = {Eigen::Vector2i(a, b)};
    double length = (V.row(a) - V.row(b)).norm();
    while (a != b) {
      int& deeper = depth[std::size_t(a)] >= depth[std::size_t(b)] ? a : b;
      const int p = parent[std::size_t(deeper)];
      if (p < 0) break;
      cycle.emplace_back(deeper, p);
      length += (V.row(deeper) - V.row(p)).norm();
      deeper = p;
    }
    if (a == b && length < bestLength) bestLength = length, best = std::move(cycle);
  }
  return best;
}

}  // namespace

Status TablePlaneOptions::Check() const {
  if (!(toleranceEdges > 0)) return Error{ErrorCode::BadInput, "TablePlaneOptions.toleranceEdges must be positive"};
  if (!(darkLuma >= 0 && darkLuma <= 255)) return Error{ErrorCode::BadInput, "TablePlaneOptions.darkLuma must be in [0, 255]"};
  if (iterations < 1) return Error{ErrorCode::BadInput, "TablePlaneOptions.iterations must be at least 1"};
  if (!(minInlierFraction > 0 && minInlierFraction <= 1)) {
    return Error{ErrorCode::BadInput, "TablePlaneOptions.minInlierFraction must be in (0, 1]"};
  }
  if (!(maxUnderShare >= 0)) return Error{ErrorCode::BadInput, "TablePlaneOptions.maxUnderShare must not be negative"};
  return {};
}

Status SheetCleanupOptions::Check() const {
  if (auto s = table.Check(); !s) return s;
  if (!checkerCorners.empty() && checkerCorners.size() != 4) {
    return Error{ErrorCode::BadInput, "SheetCleanupOptions.checkerCorners must be empty or hold four corners"};
  }
  if (!(checkerMarginEdges >= 0)) return Error{ErrorCode::BadInput, "SheetCleanupOptions.checkerMarginEdges must not be negative"};
  if (!(maxFilledHolePerimeterEdges >= 0)) {
    return Error{ErrorCode::BadInput, "SheetCleanupOptions.maxFilledHolePerimeterEdges must not be negative"};
  }
  if (targetTriangles != 0 && targetTriangles < 100) {
    return Error{ErrorCode::BadInput, "SheetCleanupOptions.targetTriangles must be 0 or at least 100"};
  }
  if (remeshIterations < 1) return Error{ErrorCode::BadInput, "SheetCleanupOptions.remeshIterations must be at least 1"};
  if (!(noticeStrayShare >= 0 && noticeStrayShare <= 1)) {
    return Error{ErrorCode::BadInput, "SheetCleanupOptions.noticeStrayShare must be in [0, 1]"};
  }
  return {};
}

std::string strayPieceNotice(const SheetCleanupReport& report, const SheetCleanupOptions& options, const std::string& unit) {
  if (!(report.sheetArea > 0) || !(report.largestStrayArea > options.noticeStrayShare * report.sheetArea)) return {};
  char size[96];
  std::snprintf(size, sizeof size, "%.0f %s² (%.1f %% of the sheet)", report.largestStrayArea, unit.c_str(),
                100 * report.largestStrayArea / report.sheetArea);
  const bool onlyParchment = report.table.inliers > 0 && options.checkerCorners.size() == 4;
  return std::string("clean-up: a piece of ") + size + " is not joined to the sheet and was left out; " +
         (onlyParchment ? "if it is a fold's flap, what joins it to the sheet lies inside the fold, under the flap, "
                          "and only photographs that look in there can show it"
                        : "it may be the colour checker or the table, or a fold's flap that no photograph sees under");
}

SplitMesh splitAlongEdges(const Eigen::MatrixX3i& F, int vertexCount, const std::vector<Eigen::Vector2i>& cutEdges) {
  const auto topo = mesh::edgeTopology(F, vertexCount);
  std::set<std::pair<int, int>> cut;
  for (const auto& e : cutEdges) cut.insert({std::min(e.x(), e.y()), std::max(e.x(), e.y())});
  // Union–find over face corners: two corners at the same vertex join across an uncut
  // manifold edge they share.
  const Eigen::Index nc = F.rows() * 3;
  std::vector<int> uf(static_cast<std::size_t>(nc));
  std::iota(uf.begin(), uf.end(), 0);
  auto find = [&](int x) {
    while (uf[std::size_t(x)] != x) x = uf[std::size_t(x)] = uf[std::size_t(uf[std::size_t(x)])];
    return x;
  };
  auto cornerOf = [&](int f, int v) {
    for (int k = 0; k < 3; ++k) {
      if (F(f, k) == v) return f * 3 + k;
    }
    return -1;
  };
  for (Eigen::Index e = 0; e < topo.edges.rows(); ++e) {
    const int f = topo.edgeFaces(e, 0), g = topo.edgeFaces(e, 1);
    if (g < 0) continue;
    const int a = topo.edges(e, 0), b = topo.edges(e, 1);
    if (cut.count({a, b}) != 0) continue;
    if (std::find(topo.nonManifoldEdges.begin(), topo.nonManifoldEdges.end(), int(e)) != topo.nonManifoldEdges.end()) {
      continue;
    }
    for (int v : {a, b}) {
      const int ca = find(cornerOf(f, v)), cb = find(cornerOf(g, v));
      if (ca != cb) uf[std::size_t(ca)] = cb;
    }
  }
  SplitMesh out;
  out.F.resize(F.rows(), 3);
  std::vector<int> firstRoot(std::size_t(vertexCount), -1);
  std::vector<int> vertexOfRoot(std::size_t(nc), -1);
  out.source.resize(std::size_t(vertexCount));
  std::iota(out.source.begin(), out.source.end(), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k), root = find(int(f * 3 + k));
      if (vertexOfRoot[std::size_t(root)] < 0) {
        if (firstRoot[std::size_t(v)] < 0) {
          firstRoot[std::size_t(v)] = root;
          vertexOfRoot[std::size_t(root)] = v;
        } else {
          vertexOfRoot[std::size_t(root)] = int(out.source.size());
          out.source.push_back(v);
        }
      }
      out.F(f, k) = vertexOfRoot[std::size_t(root)];
    }
  }
  return out;
}

Result<TablePlane> fitTablePlane(const mesh::TriangleMesh& surface, double h, const TablePlaneOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  RECTO_CHECK(h > 0, "fitTablePlane: h must be positive");
  const bool colours = surface.C.rows() == surface.V.rows();
  std::vector<int> candidates;
  for (Eigen::Index v = 0; v < surface.V.rows(); ++v) {
    if (!colours || luma(surface, v) < options.darkLuma) candidates.push_back(int(v));
  }
  if (candidates.size() < 3) return Error{ErrorCode::NotFound, "no dark table surface in the mesh"};
  const double tol = options.toleranceEdges * h;
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
  // Score on a subsample: the table has tens of thousands of vertices.
  const std::size_t stride = std::max<std::size_t>(1, candidates.size() / 20000);
  const std::size_t sampled = (candidates.size() + stride - 1) / stride;
  const Eigen::Index allStride = std::max<Eigen::Index>(1, surface.V.rows() / 20000);
  const Eigen::MatrixX3d N = surface.N.rows() == surface.V.rows() ? surface.N : mesh::vertexNormals(surface.V, surface.F);
  // The table carries everything: a plane with much of the surface under it (on the side its
  // inliers' normals face away from) runs through the sheet, e.g. along its dark burnt margin
  // when the velvet has few points, and "below the table" would then take a part of the sheet.
  // Counted on the same footing as the inliers: vertices per candidate subsampled.
  auto under = [&](const Eigen::Vector3d& n, double d, double upSign) {
    std::size_t count = 0;
    for (Eigen::Index v = 0; v < surface.V.rows(); v += allStride) {
      count += upSign * (n.dot(surface.V.row(v).transpose()) + d) < -tol;
    }
    return double(count) * double(allStride) / double(stride);
  };
  Eigen::Vector3d bestN = Eigen::Vector3d::UnitZ();
  double bestD = 0;
  std::size_t bestCount = 0;
  bool bestSupports = false;
  for (int it = 0; it < options.iterations; ++it) {
    const Eigen::Vector3d a = surface.V.row(candidates[pick(rng)]).transpose();
    const Eigen::Vector3d b = surface.V.row(candidates[pick(rng)]).transpose();
    const Eigen::Vector3d c = surface.V.row(candidates[pick(rng)]).transpose();
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12 * std::max(1.0, (b - a).squaredNorm())) continue;
    n.normalize();
    const double d = -n.dot(a);
    std::size_t count = 0;
    double up = 0;
    for (std::size_t i = 0; i < candidates.size(); i += stride) {
      const int v = candidates[i];
      if (std::abs(n.dot(surface.V.row(v).transpose()) + d) < tol) ++count, up += N.row(v).dot(n);
    }
    if (count <= bestCount && (bestSupports || count == 0)) continue;
    // Only a plane that could be the table at all (minInlierFraction) may win by the rule, so
    // that a plane through a few dark points with nothing under it cannot beat a real table.
    const bool supports = double(count) >= options.minInlierFraction * double(sampled) &&
                          under(n, d, up < 0 ? -1.0 : 1.0) <= options.maxUnderShare * double(count);
    if ((supports && !bestSupports) || (supports == bestSupports && count > bestCount)) {
      bestCount = count, bestN = n, bestD = d, bestSupports = supports;
    }
  }
  // Least-squares refinement on all inliers (twice: the inlier set moves with the plane).
  TablePlane plane;
  plane.normal = bestN;
  plane.offset = bestD;
  for (int round = 0; round < 2; ++round) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<int> in;
    for (int v : candidates) {
      if (std::abs(plane.signedDistance(surface.V.row(v).transpose())) < tol) in.push_back(v), mean += surface.V.row(v).transpose();
    }
    if (in.size() < 3) break;
    mean /= double(in.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int v : in) {
      const Eigen::Vector3d x = surface.V.row(v).transpose() - mean;
      cov += x * x.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d n = eig.eigenvectors().col(0);
    if (n.dot(plane.normal) < 0) n = -n;
    plane.normal = n;
    plane.offset = -n.dot(mean);
    plane.inliers = int(in.size());
  }
  if (double(plane.inliers) < options.minInlierFraction * double(candidates.size())) {
    return Error{ErrorCode::NotFound, "no table plane: the best plane holds " + std::to_string(plane.inliers) + " of " +
                                          std::to_string(candidates.size()) + " dark vertices"};
  }
  // Up is where the surface normals of the table point (towards the cameras).
  double up = 0, sq = 0;
  for (int v : candidates) {
    const double d = plane.signedDistance(surface.V.row(v).transpose());
    if (std::abs(d) < tol) up += N.row(v).dot(plane.normal), sq += d * d;
  }
  if (up < 0) plane.normal = -plane.normal, plane.offset = -plane.offset;
  plane.rms = std::sqrt(sq / std::max(1, plane.inliers));
  return plane;
}

Result<SheetCleanupResult> cleanUpSheet(const mesh::TriangleMesh& surface, const SheetCleanupOptions& options,
                                        const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  if (surface.F.rows() == 0 || surface.V.rows() == 0) return Error{ErrorCode::BadInput, "the surface has no faces"};
  if (surface.F.minCoeff() < 0 || surface.F.maxCoeff() >= surface.V.rows()) {
    return Error{ErrorCode::BadInput, "the surface has face indices outside its vertices"};
  }
  if (!surface.V.allFinite()) return Error{ErrorCode::BadInput, "the surface has non-finite vertex positions"};
  SheetCleanupResult result;
  SheetCleanupReport& report = result.report;
  mesh::TriangleMesh m;
  m.V = surface.V;
  m.F = surface.F;
  m.N = surface.N.rows() == surface.V.rows() ? surface.N : mesh::vertexNormals(surface.V, surface.F);
  if (surface.C.rows() == surface.V.rows()) m.C = surface.C;
  const double h = medianEdgeLength(m.V, m.F);
  if (!(h > 0)) return Error{ErrorCode::BadInput, "the surface's faces are all degenerate"};
  report.medianEdgeLength = h;
  auto dropFaces = [&](const std::vector<char>& remove) {
    std::vector<char> keep(remove.size());
    Eigen::Index removed = 0;
    for (std::size_t f = 0; f < remove.size(); ++f) keep[f] = !remove[f], removed += remove[f];
    keepFaces(m, keep);
    return removed;
  };

  // 1. The table: dark (when coloured) and on the plane, or anywhere below it.
  context.progress(0.0, "finding the table");
  auto plane = fitTablePlane(m, h, options.table);
  if (plane) {
    report.table = *plane;
    const double tol = options.table.toleranceEdges * h;
    const bool colours = m.C.rows() == m.V.rows();
    std::vector<char> table(std::size_t(m.V.rows()), 0);
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
      const double d = plane->signedDistance(m.V.row(v).transpose());
      table[std::size_t(v)] = d < -tol || (d < tol && (!colours || luma(m, v) < options.table.darkLuma));
    }
    std::vector<char> remove(std::size_t(m.F.rows()), 0);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      remove[std::size_t(f)] = table[std::size_t(m.F(f, 0))] || table[std::size_t(m.F(f, 1))] || table[std::size_t(m.F(f, 2))];
    }
    report.tableFaces = dropFaces(remove);
  } else {
    log::warning("reconstruct", "clean-up: " + plane.error().message + "; keeping everything above no table");
  }
  if (m.F.rows() == 0) {
    return Error{ErrorCode::BadInput, "nothing but the table is left; the point cloud holds no sheet"};
  }
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "clean-up cancelled"};

  // 2. The checker card, when its corners are known.
  if (options.checkerCorners.size() == 4) {
    const auto& q = options.checkerCorners;
    const Eigen::Vector3d ox = q[1] - q[0], oy = q[3] - q[0];
    const Eigen::Vector3d n = ox.cross(oy).normalized();
    const double margin = options.checkerMarginEdges * h;
    std::vector<char> remove(std::size_t(m.F.rows()), 0);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      const Eigen::Vector3d c = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3.0 - q[0];
      const double u = c.dot(ox) / ox.squaredNorm(), w = c.dot(oy) / oy.squaredNorm();
      const double mu = margin / ox.norm(), mw = margin / oy.norm();
      remove[std::size_t(f)] = u > -mu && u < 1 + mu && w > -mw && w < 1 + mw && std::abs(c.dot(n)) < 4 * margin;
    }
    report.checkerFaces = dropFaces(remove);
    if (m.F.rows() == 0) return Error{ErrorCode::BadInput, "nothing but the colour checker is left"};
  }

  // 3. Non-manifold edges: their faces go (the hole is filled below when small).
  {
    const auto topo = mesh::edgeTopology(m.F, int(m.V.rows()));
    if (!topo.nonManifoldEdges.empty()) {
      std::vector<char> remove(std::size_t(m.F.rows()), 0);
      std::set<int> bad(topo.nonManifoldEdges.begin(), topo.nonManifoldEdges.end());
      for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) remove[std::size_t(f)] |= bad.count(topo.faceEdges(f, k)) != 0;
      }
      report.nonManifoldFaces = dropFaces(remove);
    }
  }

  if (m.F.rows() == 0) return Error{ErrorCode::BadInput, "no manifold part of the surface is left"};

  // 4. Bow-tie vertices split, then the largest component (by area) is the sheet.
  report.bowTieVertices = int(mesh::nonManifoldVertices(m.F, int(m.V.rows())).size());
  if (report.bowTieVertices > 0) applySplit(m, splitAlongEdges(m.F, int(m.V.rows()), {}));
  auto keepLargestComponent = [&] {
    int count = 0;
    const auto comp = mesh::faceComponents(m.F, int(m.V.rows()), &count);
    const Eigen::VectorXd area = mesh::faceAreas(m.V, m.F);
    std::vector<double> compArea(std::size_t(count), 0.0);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) compArea[std::size_t(comp[std::size_t(f)])] += area(f);
    const int sheet = int(std::max_element(compArea.begin(), compArea.end()) - compArea.begin());
    report.sheetArea = compArea[std::size_t(sheet)];
    for (int c = 0; c < count; ++c) {
      if (c != sheet) report.largestStrayArea = std::max(report.largestStrayArea, compArea[std::size_t(c)]);
    }
    std::vector<char> remove(std::size_t(m.F.rows()), 0);
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) remove[std::size_t(f)] = comp[std::size_t(f)] != sheet;
    report.strayComponents += count - 1;
    report.strayFaces += dropFaces(remove);
  };
  keepLargestComponent();
  context.progress(0.3, "filling small holes");
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "clean-up cancelled"};

  // 5. Holes: the longest boundary is the sheet's edge; short loops are gaps in the data.
  {
    auto loops = mesh::boundaryLoops(m.F, int(m.V.rows()));
    std::vector<double> length(loops.size());
    for (std::size_t i = 0; i < loops.size(); ++i) length[i] = mesh::loopLength(m.V, loops[i]);
    const std::size_t outer =
        loops.empty() ? 0 : std::size_t(std::max_element(length.begin(), length.end()) - length.begin());
    std::vector<Eigen::Vector3i> added;
    std::vector<Eigen::RowVector3d> newVertices;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      if (i == outer) continue;
      if (length[i] > options.maxFilledHolePerimeterEdges * h) {
        ++report.holesKept;
        continue;
      }
      ++report.holesFilled;
      const auto& loop = loops[i];
      if (loop.size() == 3) {
        added.emplace_back(loop[2], loop[1], loop[0]);
        continue;
      }
      Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
      for (int v : loop) c += m.V.row(v);
      c /= double(loop.size());
      const int apex = int(m.V.rows() + Eigen::Index(newVertices.size()));
      newVertices.push_back(c);
      for (std::size_t k = 0; k < loop.size(); ++k) added.emplace_back(loop[(k + 1) % loop.size()], loop[k], apex);
    }
    if (!added.empty()) {
      const Eigen::Index v0 = m.V.rows(), f0 = m.F.rows();
      m.V.conservativeResize(v0 + Eigen::Index(newVertices.size()), 3);
      for (std::size_t i = 0; i < newVertices.size(); ++i) m.V.row(v0 + Eigen::Index(i)) = newVertices[i];
      if (m.C.rows() == v0) {
        m.C.conservativeResize(m.V.rows(), 3);
        for (Eigen::Index v = v0; v < m.V.rows(); ++v) m.C.row(v).setConstant(128);
      }
      m.F.conservativeResize(f0 + Eigen::Index(added.size()), 3);
      for (std::size_t i = 0; i < added.size(); ++i) m.F.row(f0 + Eigen::Index(i)) = added[i].transpose();
    }
  }

  // 6. Handles: cut along one non-separating cycle at a time until the genus is 0.
  mesh::TopologySummary topology = mesh::describeTopology(m.F, int(m.V.rows()));
  while (topology.genus > 0 || topology.components > 1) {
    // Two pieces were found here once, after the cuts, on the crumpled set, and the run
    // failed; the cause is not known. The sheet is the larger piece.
    if (topology.components > 1) {
      keepLargestComponent();
      topology = mesh::describeTopology(m.F, int(m.V.rows()));
      continue;
    }
    if (!options.cutHandles) {
      return Error{ErrorCode::BadInput, "the sheet surface has " + std::to_string(topology.genus) +
                                            " handle(s) and cutting them is switched off"};
    }
    const auto cycle = nonSeparatingCycle(m.V, m.F);
    if (cycle.empty() || report.handlesCut > 4 * (topology.genus + 10)) {
      return Error{ErrorCode::BadInput, "the sheet surface keeps " + std::to_string(topology.genus) +
                                            " handle(s) that could not be cut open"};
    }
    applySplit(m, splitAlongEdges(m.F, int(m.V.rows()), cycle));
    ++report.handlesCut;
    topology = mesh::describeTopology(m.F, int(m.V.rows()));
  }
  if (auto s = mesh::checkConnectedManifold(topology); !s) {
    return Error{ErrorCode::BadInput, "clean-up could not repair the surface: " + s.error().message};
  }
  context.progress(0.5, "remeshing");
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "clean-up cancelled"};

  // 7. Isotropic remeshing to the target count: an equilateral triangle of edge L has area
  // √3/4·L²; one correction pass for the count the first pass reached.
  if (options.targetTriangles > 0) {
    const double area = mesh::faceAreas(m.V, m.F).sum();
    double L = std::sqrt(4.0 * area / (std::sqrt(3.0) * options.targetTriangles));
    const Eigen::MatrixX3d V0 = m.V;
    const Eigen::MatrixX3i F0 = m.F;
    for (int pass = 0; pass < 2; ++pass) {
      Eigen::MatrixX3d V = V0;
      Eigen::MatrixX3i F = F0;
      if (auto s = detail::remeshIsotropic(V, F, L, options.remeshIterations); !s) return s.error();
      m.V = std::move(V);
      m.F = std::move(F);
      const double ratio = double(m.F.rows()) / options.targetTriangles;
      if (std::abs(ratio - 1) < 0.04) break;
      L *= std::sqrt(ratio);
      context.progress(0.75, "remeshing");
    }
    m.C.resize(0, 3);
  }
  m.C.resize(0, 3);
  m.N = mesh::vertexNormals(m.V, m.F);
  result.report.topology = mesh::describeTopology(m.F, int(m.V.rows()));
  result.report.disc = mesh::checkDisc(m.F, int(m.V.rows())).isOk();
  result.sheet = std::move(m);
  log::info("reconstruct", "clean-up: " + std::to_string(report.tableFaces) + " table faces, " +
                               std::to_string(report.strayComponents) + " stray components, " +
                               std::to_string(report.holesFilled) + " holes filled, " +
                               std::to_string(report.holesKept) + " kept, " + std::to_string(report.handlesCut) +
                               " handles cut; " + std::to_string(result.sheet.F.rows()) + " triangles");
  context.progress(1.0, "clean-up done");
  return result;
}

}  // namespace recto::reconstruct
