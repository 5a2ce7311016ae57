#include "recto/mesh/topology.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <unordered_map>

namespace recto::mesh {
namespace {

std::int64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::int64_t(a) << 32) | std::uint32_t(b);
}

}  // namespace

EdgeTopology edgeTopology(const Eigen::MatrixX3i& F, int vertexCount) {
  (void)vertexCount;
  EdgeTopology t;
  std::unordered_map<std::int64_t, int> index;
  index.reserve(std::size_t(F.rows()) * 2);
  std::vector<std::array<int, 2>> edges, faces;
  std::vector<int> faceCount;
  t.faceEdges.resize(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, (k + 1) % 3), b = F(f, (k + 2) % 3);
      auto [it, inserted] = index.emplace(edgeKey(a, b), int(edges.size()));
      if (inserted) {
        edges.push_back({std::min(a, b), std::max(a, b)});
        faces.push_back({f, -1});
        faceCount.push_back(1);
      } else {
        const int e = it->second;
        if (faceCount[std::size_t(e)] == 1) faces[std::size_t(e)][1] = f;
        ++faceCount[std::size_t(e)];
      }
      t.faceEdges(f, k) = it->second;
    }
  }
  t.edges.resize(Eigen::Index(edges.size()), 2);
  t.edgeFaces.resize(Eigen::Index(edges.size()), 2);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    t.edges.row(Eigen::Index(e)) << edges[e][0], edges[e][1];
    t.edgeFaces.row(Eigen::Index(e)) << faces[e][0], faces[e][1];
    if (faceCount[e] > 2) t.nonManifoldEdges.push_back(int(e));
  }
  return t;
}

std::vector<std::vector<int>> boundaryLoops(const Eigen::MatrixX3i& F, int vertexCount) {
  // Directed boundary half-edges a→b (those whose twin b→a is absent).
  std::unordered_map<std::int64_t, int> directed;
  for (int f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) directed[(std::int64_t(F(f, k)) << 32) | std::uint32_t(F(f, (k + 1) % 3))]++;
  }
  std::vector<std::vector<int>> next(static_cast<std::size_t>(vertexCount));
  for (const auto& [key, count] : directed) {
    const int a = int(key >> 32), b = int(key & 0xffffffff);
    if (directed.count((std::int64_t(b) << 32) | std::uint32_t(a)) == 0) next[std::size_t(a)].push_back(b);
  }
  std::vector<std::vector<int>> loops;
  for (int start = 0; start < vertexCount; ++start) {
    while (!next[std::size_t(start)].empty()) {
      std::vector<int> loop;
      int v = start;
      do {
        loop.push_back(v);
        const int w = next[std::size_t(v)].back();
        next[std::size_t(v)].pop_back();
        v = w;
      } while (v != start && !next[std::size_t(v)].empty());
      loops.push_back(std::move(loop));
    }
  }
  std::sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return loops;
}

std::vector<int> faceComponents(const Eigen::MatrixX3i& F, int vertexCount, int* count) {
  const EdgeTopology t = edgeTopology(F, vertexCount);
  std::vector<int> parent(static_cast<std::size_t>(F.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    return x;
  };
  for (Eigen::Index e = 0; e < t.edgeFaces.rows(); ++e) {
    if (t.edgeFaces(e, 1) >= 0) parent[std::size_t(find(t.edgeFaces(e, 0)))] = find(t.edgeFaces(e, 1));
  }
  std::vector<int> id(static_cast<std::size_t>(F.rows()), -1);
  std::unordered_map<int, int> compact;
  for (int f = 0; f < F.rows(); ++f) {
    auto [it, inserted] = compact.emplace(find(f), int(compact.size()));
    id[std::size_t(f)] = it->second;
  }
  if (count != nullptr) *count = int(compact.size());
  return id;
}

std::vector<int> unreferencedVertices(const Eigen::MatrixX3i& F, int vertexCount) {
  std::vector<bool> used(static_cast<std::size_t>(vertexCount), false);
  for (Eigen::Index i = 0; i < F.size(); ++i) used[std::size_t(F.data()[i])] = true;
  std::vector<int> out;
  for (int v = 0; v < vertexCount; ++v) {
    if (!used[std::size_t(v)]) out.push_back(v);
  }
  return out;
}

std::vector<int> nonManifoldVertices(const Eigen::MatrixX3i& F, int vertexCount) {
  // A vertex is manifold when its incident faces are connected through edges at that vertex.
  std::vector<std::vector<int>> incident(static_cast<std::size_t>(vertexCount));
  for (int f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) incident[std::size_t(F(f, k))].push_back(f);
  }
  std::vector<int> out;
  for (int v = 0; v < vertexCount; ++v) {
    const auto& faces = incident[std::size_t(v)];
    if (faces.size() < 2) continue;
    // Union faces sharing a second vertex (an edge through v).
    std::vector<int> parent(faces.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)];
      return x;
    };
    std::unordered_map<int, int> firstFaceOfNeighbour;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        const int w = F(faces[i], k);
        if (w == v) continue;
        auto [it, inserted] = firstFaceOfNeighbour.emplace(w, int(i));
        if (!inserted) parent[std::size_t(find(int(i)))] = find(it->second);
      }
    }
    int roots = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) roots += find(int(i)) == int(i);
    if (roots > 1) out.push_back(v);
  }
  return out;
}

TopologySummary describeTopology(const Eigen::MatrixX3i& F, int vertexCount) {
  TopologySummary s;
  const EdgeTopology t = edgeTopology(F, vertexCount);
  s.faces = int(F.rows());
  s.edges = int(t.edges.rows());
  s.unreferencedVertices = int(unreferencedVertices(F, vertexCount).size());
  s.vertices = vertexCount - s.unreferencedVertices;
  faceComponents(F, vertexCount, &s.components);
  s.boundaryLoops = int(boundaryLoops(F, vertexCount).size());
  s.nonManifoldEdges = int(t.nonManifoldEdges.size());
  s.nonManifoldVertices = int(nonManifoldVertices(F, vertexCount).size());
  s.eulerCharacteristic = s.vertices - s.edges + s.faces;
  // χ = 2 − 2g − b for one connected orientable surface with b boundary loops.
  s.genus = s.components == 1 ? (2 - s.boundaryLoops - s.eulerCharacteristic) / 2 : 0;
  return s;
}

Status checkConnectedManifold(const TopologySummary& s) {
  if (s.faces == 0) return Error{ErrorCode::BadInput, "the mesh has no faces"};
  if (s.nonManifoldEdges > 0) {
    return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(s.nonManifoldEdges) +
                                          " non-manifold edges (shared by more than two triangles)"};
  }
  if (s.nonManifoldVertices > 0) {
    return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(s.nonManifoldVertices) +
                                          " non-manifold (bow-tie) vertices"};
  }
  if (s.components != 1) {
    return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(s.components) + " disconnected pieces"};
  }
  return {};
}

Status checkDisc(const Eigen::MatrixX3i& F, int vertexCount) {
  if (F.rows() == 0) return Error{ErrorCode::BadInput, "the mesh has no faces"};
  const TopologySummary s = describeTopology(F, vertexCount);
  if (auto status = checkConnectedManifold(s); !status) return status;
  if (s.boundaryLoops != 1) {
    return Error{ErrorCode::BadInput, s.boundaryLoops == 0
                                          ? std::string("the mesh is closed (no boundary); a disc has one boundary loop")
                                          : "the mesh has " + std::to_string(s.boundaryLoops) +
                                                " boundary loops (holes); a disc has one"};
  }
  if (s.genus != 0) {
    return Error{ErrorCode::BadInput, "the mesh has " + std::to_string(s.genus) + " handles (genus); a disc has none"};
  }
  return {};
}

}  // namespace recto::mesh
