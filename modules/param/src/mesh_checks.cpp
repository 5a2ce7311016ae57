#include <Eigen/Dense>

#include "mesh_checks.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "recto/mesh/topology.h"
#include "recto/mesh/triangle_mesh.h"

namespace recto::param::detail {
namespace {

int findRoot(std::vector<int>& parent, int x) {
  while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
  return x;
}

void unite(std::vector<int>& parent, int a, int b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
}

// The topology requirement by recto::mesh's (hash-based) checks: slow, but the reference for
// every message.
Status referenceTopologyCheck(const Eigen::MatrixX3i& F, int nv, TopologyRequirement requirement) {
  if (requirement == TopologyRequirement::Disc) return mesh::checkDisc(F, nv);
  if (requirement == TopologyRequirement::ManifoldEdges) {
    const mesh::EdgeTopology t = mesh::edgeTopology(F, nv);
    if (!t.nonManifoldEdges.empty()) {
      return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(t.nonManifoldEdges.size()) +
                                            " non-manifold edges (shared by more than two triangles)"};
    }
    return {};
  }
  const mesh::TopologySummary s = mesh::describeTopology(F, nv);
  if (auto status = mesh::checkConnectedManifold(s); !status) return status;
  if (s.boundaryLoops == 0) return Error{ErrorCode::BadInput, "the mesh is closed (no boundary); it cannot be flattened"};
  return {};
}

}  // namespace

void analyzeTopology(const Eigen::MatrixX3i& F, int nv, MeshTopologyInfo& info) {
  info = MeshTopologyInfo{};
  const int nf = int(F.rows());
  const int nh = 3 * nf;
  // Half-edge h = 3f + k runs F(f,k) → F(f,k+1). Bucket by the smaller endpoint (counting sort),
  // then order each (short) bucket by the larger endpoint.
  std::vector<int> start(std::size_t(nv) + 1, 0);
  auto from = [&](int h) { return F(h / 3, h % 3); };
  auto to = [&](int h) { return F(h / 3, (h % 3 + 1) % 3); };
  for (int h = 0; h < nh; ++h) ++start[std::size_t(std::min(from(h), to(h))) + 1];
  for (int v = 0; v < nv; ++v) start[std::size_t(v) + 1] += start[std::size_t(v)];
  std::vector<int> order(static_cast<std::size_t>(nh)), other(static_cast<std::size_t>(nh));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int h = 0; h < nh; ++h) {
      const int a = from(h), b = to(h);
      const int slot = fill[std::size_t(std::min(a, b))]++;
      order[std::size_t(slot)] = h;
      other[std::size_t(slot)] = std::max(a, b);
    }
  }
  for (int v = 0; v < nv; ++v) {
    // Insertion sort by the other endpoint; buckets hold a vertex's few edges.
    for (int i = start[std::size_t(v)] + 1; i < start[std::size_t(v) + 1]; ++i) {
      const int h = order[std::size_t(i)], o = other[std::size_t(i)];
      int j = i - 1;
      while (j >= start[std::size_t(v)] && other[std::size_t(j)] > o) {
        order[std::size_t(j) + 1] = order[std::size_t(j)];
        other[std::size_t(j) + 1] = other[std::size_t(j)];
        --j;
      }
      order[std::size_t(j) + 1] = h;
      other[std::size_t(j) + 1] = o;
    }
  }
  std::vector<int> faceParent(static_cast<std::size_t>(nf)), cornerParent(static_cast<std::size_t>(nh));
  std::iota(faceParent.begin(), faceParent.end(), 0);
  std::iota(cornerParent.begin(), cornerParent.end(), 0);
  std::vector<int> next(std::size_t(nv), -1);
  const std::size_t edgeGuess = std::size_t(nh) / 2 + std::size_t(nv);
  info.edgeV0.reserve(edgeGuess);
  info.edgeV1.reserve(edgeGuess);
  info.edgeF0.reserve(edgeGuess);
  info.edgeF1.reserve(edgeGuess);
  for (int i = 0; i < nh;) {
    int j = i + 1;
    while (j < nh && other[std::size_t(j)] == other[std::size_t(i)] &&
           std::min(from(order[std::size_t(j)]), to(order[std::size_t(j)])) ==
               std::min(from(order[std::size_t(i)]), to(order[std::size_t(i)]))) {
      ++j;
    }
    const int h1 = order[std::size_t(i)];
    const int a = from(h1), b = to(h1);
    info.edgeV0.push_back(std::min(a, b));
    info.edgeV1.push_back(std::max(a, b));
    info.edgeF0.push_back(h1 / 3);
    if (j - i == 1) {
      info.edgeF1.push_back(-1);
      if (next[std::size_t(a)] >= 0) return;  // two boundary edges leave a: a bow-tie
      next[std::size_t(a)] = b;
    } else if (j - i == 2) {
      const int h2 = order[std::size_t(i) + 1];
      if (from(h2) != b) return;  // both faces run the edge the same way: not oriented
      const int f = h1 / 3, g = h2 / 3;
      info.edgeF1.push_back(g);
      unite(faceParent, f, g);
      // Corners at a (f's corner h1 % 3, g's corner after h2) and at b.
      unite(cornerParent, h1, 3 * g + (h2 % 3 + 1) % 3);
      unite(cornerParent, 3 * f + (h1 % 3 + 1) % 3, h2);
    } else {
      return;  // a non-manifold edge
    }
    i = j;
  }
  // Every vertex's corners must form one fan.
  std::vector<int> fan(std::size_t(nv), -1);
  int used = 0;
  for (int h = 0; h < nh; ++h) {
    const int v = from(h), root = findRoot(cornerParent, h);
    if (fan[std::size_t(v)] < 0) {
      fan[std::size_t(v)] = root;
      ++used;
    } else if (fan[std::size_t(v)] != root) {
      return;  // a bow-tie vertex
    }
  }
  for (int f = 0; f < nf; ++f) info.components += findRoot(faceParent, f) == f;
  for (int s = 0; s < nv; ++s) {
    if (next[std::size_t(s)] < 0) continue;
    std::vector<int> loop;
    int v = s;
    do {
      loop.push_back(v);
      const int w = next[std::size_t(v)];
      next[std::size_t(v)] = -1;
      v = w;
    } while (v != s && v >= 0 && next[std::size_t(v)] >= 0);
    if (v != s) return;  // an open chain: not a manifold boundary
    info.loops.push_back(std::move(loop));
  }
  std::stable_sort(info.loops.begin(), info.loops.end(), [](const auto& x, const auto& y) { return x.size() > y.size(); });
  (void)used;
  info.valid = true;
}

Status validateForParam(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, TopologyRequirement requirement,
                        MeshTopologyInfo* info) {
  if (F.rows() == 0) return Error{ErrorCode::BadInput, "the mesh has no faces"};
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    if (!V.row(v).allFinite()) {
      return Error{ErrorCode::BadInput, "vertex " + std::to_string(v) + " has a non-finite position"};
    }
  }
  const Eigen::Index nv = V.rows();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (F(f, k) < 0 || F(f, k) >= nv) {
        return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " refers to vertex " +
                                              std::to_string(F(f, k)) + " of " + std::to_string(nv)};
      }
    }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2)) {
      return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " repeats a vertex"};
    }
  }
  const double diagonal = mesh::boundingBoxDiagonal(V);
  const double minArea = 1e-12 * diagonal * diagonal;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    if (!(0.5 * (b - a).cross(c - a).norm() > minArea)) {
      return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " has zero area (a degenerate triangle)"};
    }
  }
  MeshTopologyInfo local;
  MeshTopologyInfo& t = info != nullptr ? *info : local;
  analyzeTopology(F, int(nv), t);
  if (t.valid) {
    // Euler characteristic over referenced vertices: χ = V − E + F = 2 − 2g − b (one piece).
    const int edges = int(t.edgeV0.size());
    std::vector<char> used(std::size_t(nv), 0);
    for (Eigen::Index i = 0; i < F.size(); ++i) used[std::size_t(F.data()[i])] = 1;
    const int vertices = int(std::count(used.begin(), used.end(), char(1)));
    const int chi = vertices - edges + int(F.rows());
    const int loops = int(t.loops.size());
    bool ok = false;
    switch (requirement) {
      case TopologyRequirement::Disc: ok = t.components == 1 && loops == 1 && chi == 1; break;
      case TopologyRequirement::ConnectedWithBoundary: ok = t.components == 1 && loops >= 1; break;
      case TopologyRequirement::ManifoldEdges: ok = true; break;
    }
    if (ok) return {};
  }
  // Not the common case: the reference checks give the reason (or accept what the fast pass
  // was stricter about, e.g. an unoriented mesh where only edge-manifoldness is required).
  return referenceTopologyCheck(F, int(nv), requirement);
}

}  // namespace recto::param::detail
