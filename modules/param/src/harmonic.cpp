#include "recto/param/harmonic.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <string>
#include <unordered_map>

#include "recto/mesh/triangle_mesh.h"
#include "sparse_cholesky.h"

namespace recto::param {

Eigen::VectorXd cotangentEdgeWeights(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                     const Eigen::MatrixX2i& edges) {
  std::unordered_map<std::int64_t, int> index;
  index.reserve(std::size_t(edges.rows()) * 2);
  auto key = [](int a, int b) { return a < b ? (std::int64_t(a) << 32) | std::uint32_t(b) : (std::int64_t(b) << 32) | std::uint32_t(a); };
  for (int e = 0; e < edges.rows(); ++e) index.emplace(key(edges(e, 0), edges(e, 1)), e);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(edges.rows());
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int i = F(t, k), a = F(t, (k + 1) % 3), b = F(t, (k + 2) % 3);
      const Eigen::Vector3d ea = V.row(a) - V.row(i), eb = V.row(b) - V.row(i);
      const double s = ea.cross(eb).norm();
      if (!(s > 0)) continue;
      auto it = index.find(key(a, b));
      if (it != index.end()) w(it->second) += 0.5 * ea.dot(eb) / s;
    }
  }
  return w;
}

Eigen::VectorXd restorationEdgeWeights(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                       const Eigen::MatrixX2i& edges, double lambda) {
  const Eigen::MatrixX3d N = mesh::vertexNormals(V, F);
  Eigen::VectorXd w(edges.rows());
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const double c = std::clamp(N.row(edges(e, 0)).dot(N.row(edges(e, 1))), -1.0, 1.0);
    w(e) = std::pow(0.5 * (c + 1.0), lambda);
  }
  return w;
}

Status HarmonicOptions::Check() const {
  if (!std::isfinite(minWeight)) return Error{ErrorCode::BadInput, "minWeight must be finite"};
  return {};
}

struct HarmonicSolver::Impl {
  HarmonicOptions options;
  int n = 0;
  Eigen::MatrixX2i edges;
  std::vector<int> constrained;
  std::vector<int> freeIndex;  // vertex → free index, or -(constrained index) − 1
  int freeCount = 0;
  detail::SpMat Lff, Lfc;      // Lfc: free × constrained
  detail::SparseCholesky chol;
  bool factorized = false;
};

HarmonicSolver::HarmonicSolver(HarmonicOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
}
HarmonicSolver::~HarmonicSolver() = default;
HarmonicSolver::HarmonicSolver(HarmonicSolver&&) noexcept = default;
HarmonicSolver& HarmonicSolver::operator=(HarmonicSolver&&) noexcept = default;
int HarmonicSolver::analyzeCount() const { return impl_->chol.analyzeCount(); }

Status HarmonicSolver::analyze(int vertexCount, const Eigen::MatrixX2i& edges, const std::vector<int>& constrained) {
  if (auto s = impl_->options.Check(); !s) return s;
  Impl& m = *impl_;
  if (constrained.empty()) return Error{ErrorCode::BadInput, "harmonic interpolation needs at least one constrained vertex"};
  m.n = vertexCount;
  m.edges = edges;
  m.constrained = constrained;
  m.freeIndex.assign(std::size_t(vertexCount), 0);
  for (std::size_t i = 0; i < constrained.size(); ++i) {
    const int v = constrained[i];
    if (v < 0 || v >= vertexCount) {
      return Error{ErrorCode::BadInput, "constrained vertex " + std::to_string(v) + " is out of range"};
    }
    if (m.freeIndex[std::size_t(v)] < 0) return Error{ErrorCode::BadInput, "vertex " + std::to_string(v) + " is constrained twice"};
    m.freeIndex[std::size_t(v)] = -int(i) - 1;
  }
  m.freeCount = 0;
  for (int v = 0; v < vertexCount; ++v) {
    if (m.freeIndex[std::size_t(v)] >= 0) m.freeIndex[std::size_t(v)] = m.freeCount++;
  }
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (edges(e, 0) < 0 || edges(e, 0) >= vertexCount || edges(e, 1) < 0 || edges(e, 1) >= vertexCount ||
        edges(e, 0) == edges(e, 1)) {
      return Error{ErrorCode::BadInput, "edge " + std::to_string(e) + " has invalid vertices"};
    }
  }
  m.factorized = false;
  return {};
}

Status HarmonicSolver::factorize(const Eigen::VectorXd& weights) {
  Impl& m = *impl_;
  RECTO_CHECK(m.n > 0, "HarmonicSolver::factorize before analyze");
  if (weights.size() != m.edges.rows()) return Error{ErrorCode::BadInput, "one weight per edge is needed"};
  if (!weights.allFinite()) return Error{ErrorCode::BadInput, "the edge weights are not all finite"};
  std::vector<Eigen::Triplet<double, int>> ff, fc;
  ff.reserve(std::size_t(m.edges.rows()) * 3);
  for (Eigen::Index e = 0; e < m.edges.rows(); ++e) {
    // Weights at or below minWeight stay in the pattern as zeros, so the analysis is reused.
    const double w = weights(e) > m.options.minWeight ? weights(e) : 0.0;
    const int a = m.freeIndex[std::size_t(m.edges(e, 0))], b = m.freeIndex[std::size_t(m.edges(e, 1))];
    if (a >= 0) ff.emplace_back(a, a, w);
    if (b >= 0) ff.emplace_back(b, b, w);
    if (a >= 0 && b >= 0) {
      ff.emplace_back(std::max(a, b), std::min(a, b), -w);
    } else if (a >= 0) {
      fc.emplace_back(a, -b - 1, -w);
    } else if (b >= 0) {
      fc.emplace_back(b, -a - 1, -w);
    }
  }
  // Every free vertex gets a structural diagonal, so an isolated one fails the factorization.
  for (int i = 0; i < m.freeCount; ++i) ff.emplace_back(i, i, 0.0);
  m.Lff.resize(m.freeCount, m.freeCount);
  m.Lff.setFromTriplets(ff.begin(), ff.end());
  m.Lff.makeCompressed();
  m.Lfc.resize(m.freeCount, Eigen::Index(m.constrained.size()));
  m.Lfc.setFromTriplets(fc.begin(), fc.end());
  m.factorized = false;
  if (m.freeCount == 0) {
    m.factorized = true;
    return {};
  }
  if (auto s = m.chol.compute(m.Lff); !s) {
    return Error{ErrorCode::BadInput, "the harmonic system is singular: some vertices are connected to no constrained "
                                      "vertex through positive-weight edges (or the weights are indefinite)"};
  }
  m.factorized = true;
  return {};
}

Result<HarmonicResult> HarmonicSolver::solve(const Eigen::MatrixXd& values) const {
  const Impl& m = *impl_;
  RECTO_CHECK(m.factorized, "HarmonicSolver::solve before a successful factorize");
  if (values.rows() != Eigen::Index(m.constrained.size())) {
    return Error{ErrorCode::BadInput, "one value row per constrained vertex is needed"};
  }
  if (!values.allFinite()) return Error{ErrorCode::BadInput, "the constrained values are not all finite"};
  const auto start = std::chrono::steady_clock::now();
  HarmonicResult r;
  r.values.resize(m.n, values.cols());
  Eigen::MatrixXd xf;
  if (m.freeCount > 0) {
    const Eigen::MatrixXd rhs = -(m.Lfc * values);
    xf = m.chol.solve(rhs);
    const Eigen::MatrixXd res = m.Lff.selfadjointView<Eigen::Lower>() * xf - rhs;
    const double bn = rhs.norm();
    r.report.residual = bn > 0 ? res.norm() / bn : res.norm();
  }
  for (int v = 0; v < m.n; ++v) {
    const int i = m.freeIndex[std::size_t(v)];
    r.values.row(v) = i >= 0 ? Eigen::RowVectorXd(xf.row(i)) : Eigen::RowVectorXd(values.row(-i - 1));
  }
  r.report.iterations = 1;
  r.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Result<HarmonicResult> harmonicField(int vertexCount, const Eigen::MatrixX2i& edges, const Eigen::VectorXd& weights,
                                     const std::vector<int>& constrained, const Eigen::MatrixXd& values,
                                     const HarmonicOptions& options, const JobContext& context) {
  const auto start = std::chrono::steady_clock::now();
  HarmonicSolver solver(options);
  context.progress(0.0, "harmonic field");
  if (auto s = solver.analyze(vertexCount, edges, constrained); !s) return s.error();
  if (auto s = solver.factorize(weights); !s) return s.error();
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "harmonic field cancelled"};
  auto r = solver.solve(values);
  if (r) r.value().report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  context.progress(1.0, "harmonic field");
  return r;
}

}  // namespace recto::param
