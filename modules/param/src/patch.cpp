#include "recto/param/patch.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <unordered_map>

namespace recto::param {

Status PatchOptions::Check() const {
  if (!(radius > 0) || !std::isfinite(radius)) return Error{ErrorCode::BadInput, "the patch radius must be positive"};
  return {};
}

PatchExtractor::PatchExtractor(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) : V_(V), F_(F) {
  vertexFaceStart_.assign(std::size_t(V.rows()) + 1, 0);
  for (Eigen::Index i = 0; i < F.size(); ++i) {
    RECTO_CHECK(F.data()[i] >= 0 && F.data()[i] < V.rows(), "face index out of range");
    ++vertexFaceStart_[std::size_t(F.data()[i]) + 1];
  }
  for (std::size_t v = 0; v + 1 < vertexFaceStart_.size(); ++v) vertexFaceStart_[v + 1] += vertexFaceStart_[v];
  vertexFaces_.resize(std::size_t(F.size()));
  std::vector<int> fill(vertexFaceStart_.begin(), vertexFaceStart_.end() - 1);
  for (int f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) vertexFaces_[std::size_t(fill[std::size_t(F(f, k))]++)] = f;
  }
}

Result<Patch> PatchExtractor::extract(const SurfacePoint& centre, const PatchOptions& options) const {
  if (auto s = options.Check(); !s) return s.error();
  if (centre.face < 0 || centre.face >= F_.rows()) {
    return Error{ErrorCode::BadInput, "the patch centre refers to face " + std::to_string(centre.face) + " of " +
                                          std::to_string(F_.rows())};
  }
  const double r = options.radius;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) p += centre.barycentric(k) * V_.row(F_(centre.face, k)).transpose();
  // Dijkstra over mesh edges, seeded at the centre face's corners; only vertices within r settle.
  std::unordered_map<int, double> dist;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int k = 0; k < 3; ++k) {
    const int v = F_(centre.face, k);
    const double d = (V_.row(v).transpose() - p).norm();
    auto [it, inserted] = dist.emplace(v, d);
    if (!inserted && d < it->second) it->second = d;
    queue.emplace(d, v);
  }
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v] || d > r) continue;
    for (int i = vertexFaceStart_[std::size_t(v)]; i < vertexFaceStart_[std::size_t(v) + 1]; ++i) {
      const int f = vertexFaces_[std::size_t(i)];
      for (int k = 0; k < 3; ++k) {
        const int w = F_(f, k);
        if (w == v) continue;
        const double nd = d + (V_.row(w) - V_.row(v)).norm();
        if (nd > r) continue;
        auto [it, inserted] = dist.emplace(w, nd);
        if (inserted || nd < it->second) {
          it->second = nd;
          queue.emplace(nd, w);
        }
      }
    }
  }
  auto inside = [&](int v) {
    auto it = dist.find(v);
    return it != dist.end() && it->second <= r;
  };
  // Flood the faces with all corners inside, through shared edges, from the centre face.
  Patch patch;
  std::unordered_map<int, int> faceSeen, vertexIndex;
  std::vector<int> stack{centre.face};
  faceSeen.emplace(centre.face, 0);
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    patch.faces.push_back(f);
    for (int k = 0; k < 3; ++k) {
      const int a = F_(f, k), b = F_(f, (k + 1) % 3);
      for (int i = vertexFaceStart_[std::size_t(a)]; i < vertexFaceStart_[std::size_t(a) + 1]; ++i) {
        const int g = vertexFaces_[std::size_t(i)];
        if (g == f || faceSeen.count(g) != 0) continue;
        const bool sharesEdge = F_(g, 0) == b || F_(g, 1) == b || F_(g, 2) == b;
        if (!sharesEdge || !inside(F_(g, 0)) || !inside(F_(g, 1)) || !inside(F_(g, 2))) continue;
        faceSeen.emplace(g, 0);
        stack.push_back(g);
      }
    }
  }
  std::sort(patch.faces.begin(), patch.faces.end());
  patch.F.resize(Eigen::Index(patch.faces.size()), 3);
  for (std::size_t i = 0; i < patch.faces.size(); ++i) {
    const int f = patch.faces[i];
    if (f == centre.face) patch.centreFace = int(i);
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = vertexIndex.emplace(F_(f, k), int(patch.vertices.size()));
      if (inserted) patch.vertices.push_back(F_(f, k));
      patch.F(Eigen::Index(i), k) = it->second;
    }
  }
  patch.V.resize(Eigen::Index(patch.vertices.size()), 3);
  for (std::size_t i = 0; i < patch.vertices.size(); ++i) patch.V.row(Eigen::Index(i)) = V_.row(patch.vertices[i]);
  return patch;
}

}  // namespace recto::param
