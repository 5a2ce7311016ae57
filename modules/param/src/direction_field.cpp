#include "recto/param/direction_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <string>

#include "mesh_checks.h"
#include "recto/mesh/topology.h"
#include "recto/param/triangle_frames.h"
#include "sparse_cholesky.h"

namespace recto::param {

Status DirectionFieldOptions::Check() const {
  if (symmetry < 1 || symmetry > 6) return Error{ErrorCode::BadInput, "direction field symmetry must be 1..6"};
  if (!(continuationLength >= 0) || !std::isfinite(continuationLength)) {
    return Error{ErrorCode::BadInput, "direction field continuation length must be finite and not negative"};
  }
  return {};
}

namespace {
using Complex = std::complex<double>;
}  // namespace

struct DirectionFieldSolver::Impl {
  DirectionFieldOptions options;
  TriangleFrames frames;
  // The smoothness energy Σ_e w_e |z_g − r_e z_f|² over interior edges (f, g), one complex
  // unknown z = x + i y per face: a #F×#F Hermitian system with the face graph's fill.
  std::vector<int> diagonal;  // index of (f, f) in A's values
  // Every face is an unknown; a constrained face's row and column become the identity (its
  // couplings move to the right-hand side), so the pattern — and its symbolic analysis — does
  // not depend on which faces are constrained.
  detail::SpMatC K;  // the constraint-free system's lower triangle: L, or L + ℓ² L M⁻¹ L with continuationLength ℓ
  detail::SpMatC A;  // K's lower triangle with the constrained faces' rows and columns made the identity
  detail::ComplexSparseCholesky chol;
  bool meshReady = false, factorReady = false;
  std::vector<int> constrained;
  std::vector<int> slot;  // face → constrained index, or −1
  struct Coupling {
    int free, constrainedIndex;
    Complex coefficient;  // H(free, constrained)
  };
  std::vector<Coupling> couplings;
};

DirectionFieldSolver::DirectionFieldSolver(DirectionFieldOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->chol = detail::ComplexSparseCholesky(options.ordering);
}
DirectionFieldSolver::~DirectionFieldSolver() = default;
DirectionFieldSolver::DirectionFieldSolver(DirectionFieldSolver&&) noexcept = default;
DirectionFieldSolver& DirectionFieldSolver::operator=(DirectionFieldSolver&&) noexcept = default;

Status DirectionFieldSolver::setMesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  Impl& m = *impl_;
  m.meshReady = m.factorReady = false;
  if (auto s = m.options.Check(); !s) return s;
  detail::MeshTopologyInfo info;
  if (auto s = detail::validateForParam(V, F, detail::TopologyRequirement::ManifoldEdges, &info); !s) return s;
  const int nf = int(F.rows());
  m.frames = triangleFrames(V, F);
  if (!info.valid) {
    // Unoriented or bow-tie meshes (edge-manifold still): take recto::mesh's edge structure.
    const mesh::EdgeTopology topo = mesh::edgeTopology(F, int(V.rows()));
    const auto ne = std::size_t(topo.edges.rows());
    info.edgeV0.resize(ne);
    info.edgeV1.resize(ne);
    info.edgeF0.resize(ne);
    info.edgeF1.resize(ne);
    for (std::size_t e = 0; e < ne; ++e) {
      info.edgeV0[e] = topo.edges(Eigen::Index(e), 0);
      info.edgeV1[e] = topo.edges(Eigen::Index(e), 1);
      info.edgeF0[e] = topo.edgeFaces(Eigen::Index(e), 0);
      info.edgeF1[e] = topo.edgeFaces(Eigen::Index(e), 1);
    }
  }
  const int n = m.options.symmetry;
  // L, the first term's Hessian (Hermitian: L(f,f) = Σ w, L(g,f) = −w r, L(f,g) = −w r̄),
  // where z_g = r z_f carries a vector of f's frame to g's keeping its angle with the edge.
  // Assembled straight into its lower triangle, column by column: a face has at most three
  // neighbours, so each column is its diagonal and a few rows below it.
  struct Coupling {
    int row, col;
    Complex value;
  };
  std::vector<Coupling> below;
  below.reserve(info.edgeV0.size());
  std::vector<double> diagonalSum(std::size_t(nf), 0.0);
  for (std::size_t e = 0; e < info.edgeV0.size(); ++e) {
    const int f = info.edgeF0[e], g = info.edgeF1[e];
    if (g < 0) continue;
    const Eigen::Vector3d edge = V.row(info.edgeV1[e]) - V.row(info.edgeV0[e]);
    Complex ef(edge.dot(m.frames.e1.row(f)), edge.dot(m.frames.e2.row(f)));
    Complex eg(edge.dot(m.frames.e1.row(g)), edge.dot(m.frames.e2.row(g)));
    ef /= std::sqrt(std::norm(ef));  // std::abs goes through hypot, several times slower
    eg /= std::sqrt(std::norm(eg));
    const Complex step = eg * std::conj(ef);
    Complex r = step;
    for (int k = 1; k < n; ++k) r *= step;  // integer power: std::pow goes through exp and log
    const double w = edge.squaredNorm() / (m.frames.area(f) + m.frames.area(g));
    diagonalSum[std::size_t(f)] += w;
    diagonalSum[std::size_t(g)] += w;
    below.push_back(g > f ? Coupling{g, f, -w * r} : Coupling{f, g, -w * std::conj(r)});
  }
  std::sort(below.begin(), below.end(), [](const Coupling& a, const Coupling& b) {
    return a.col != b.col ? a.col < b.col : a.row < b.row;
  });
  detail::SpMatC lower(nf, nf);
  lower.resizeNonZeros(Eigen::Index(below.size()) + nf);
  int k = 0;
  std::size_t next = 0;
  for (int f = 0; f < nf; ++f) {
    lower.outerIndexPtr()[f] = k;
    lower.innerIndexPtr()[k] = f;  // every face keeps its diagonal, an isolated one too
    lower.valuePtr()[k++] = diagonalSum[std::size_t(f)];
    for (; next < below.size() && below[next].col == f; ++next) {
      if (lower.innerIndexPtr()[k - 1] == below[next].row) {  // two faces sharing two edges
        lower.valuePtr()[k - 1] += below[next].value;
        continue;
      }
      lower.innerIndexPtr()[k] = below[next].row;
      lower.valuePtr()[k++] = below[next].value;
    }
  }
  lower.outerIndexPtr()[nf] = k;
  lower.resizeNonZeros(k);
  m.K = std::move(lower);
  if (m.options.continuationLength > 0) {
    const detail::SpMatC L = m.K.selfadjointView<Eigen::Lower>();
    const double l2 = m.options.continuationLength * m.options.continuationLength;
    Eigen::VectorXcd scaledInverseArea(nf);
    for (int f = 0; f < nf; ++f) scaledInverseArea(f) = l2 / m.frames.area(f);
    const detail::SpMatC product = L * scaledInverseArea.asDiagonal() * L + L;
    // Hermitian to the last bit (the product's rounding is not), and sorted columns for the
    // lookups below: CHOLMOD reads only one triangle and refuses a complex diagonal.
    m.K = detail::SpMatC(0.5 * (product + detail::SpMatC(product.adjoint()))).triangularView<Eigen::Lower>();
    for (int f = 0; f < nf; ++f) m.K.coeffRef(f, f) = m.K.coeff(f, f).real();
  }
  m.K.makeCompressed();
  m.A = m.K;
  const auto entry = [&](int row, int col) {
    const int* begin = m.A.innerIndexPtr() + m.A.outerIndexPtr()[col];
    const int* end = m.A.innerIndexPtr() + m.A.outerIndexPtr()[col + 1];
    return int(std::lower_bound(begin, end, row) - m.A.innerIndexPtr());
  };
  m.diagonal.resize(std::size_t(nf));
  for (int f = 0; f < nf; ++f) m.diagonal[std::size_t(f)] = entry(f, f);
  m.chol.analyze(m.A);
  m.meshReady = true;
  return {};
}

Status DirectionFieldSolver::setConstrainedFaces(const std::vector<int>& constrainedFaces) {
  Impl& m = *impl_;
  RECTO_CHECK(m.meshReady, "DirectionFieldSolver::setConstrainedFaces before setMesh");
  m.factorReady = false;
  if (constrainedFaces.empty()) return Error{ErrorCode::BadInput, "a direction field needs at least one constrained face"};
  const int nf = int(m.A.rows());
  m.slot.assign(std::size_t(nf), -1);
  for (std::size_t i = 0; i < constrainedFaces.size(); ++i) {
    const int f = constrainedFaces[i];
    if (f < 0 || f >= nf) return Error{ErrorCode::BadInput, "constrained face " + std::to_string(f) + " is out of range"};
    if (m.slot[std::size_t(f)] >= 0) return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " is constrained twice"};
    m.slot[std::size_t(f)] = int(i);
  }
  m.constrained = constrainedFaces;
  Complex* values = m.A.valuePtr();
  m.couplings.clear();
  // K and A share their pattern, column by column in the same order (every value of A is written).
  for (int j = 0; j < nf; ++j) {
    int k = m.A.outerIndexPtr()[j];
    for (detail::SpMatC::InnerIterator it(m.K, j); it; ++it) {
      const int i = int(it.row());
      const bool freeI = m.slot[std::size_t(i)] < 0, freeJ = m.slot[std::size_t(j)] < 0;
      Complex v(0, 0);
      if (freeI && freeJ) {
        v = it.value();
      } else if (freeI) {
        m.couplings.push_back({i, m.slot[std::size_t(j)], it.value()});
      } else if (freeJ) {
        m.couplings.push_back({j, m.slot[std::size_t(i)], std::conj(it.value())});
      }
      values[k++] = v;
    }
    RECTO_CHECK(k == m.A.outerIndexPtr()[j + 1], "direction field: K and A disagree on column " + std::to_string(j));
  }
  for (int f : constrainedFaces) values[m.diagonal[std::size_t(f)]] = 1.0;
  if (auto s = m.chol.factorize(m.A); !s) {
    return Error{ErrorCode::BadInput, "the direction field is undetermined: some connected piece of the mesh has "
                                      "no constrained face"};
  }
  m.factorReady = true;
  return {};
}

Status DirectionFieldSolver::analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                     const std::vector<int>& constrainedFaces) {
  if (auto s = setMesh(V, F); !s) return s;
  return setConstrainedFaces(constrainedFaces);
}

Result<DirectionFieldResult> DirectionFieldSolver::solve(const Eigen::MatrixX3d& directions) const {
  const Impl& m = *impl_;
  RECTO_CHECK(m.factorReady, "DirectionFieldSolver::solve before a successful analyze");
  if (directions.rows() != Eigen::Index(m.constrained.size())) {
    return Error{ErrorCode::BadInput, "one direction per constrained face is needed"};
  }
  const auto start = std::chrono::steady_clock::now();
  const int n = m.options.symmetry;
  const int nf = int(m.A.rows());
  Eigen::VectorXcd c(Eigen::Index(m.constrained.size()));
  for (std::size_t i = 0; i < m.constrained.size(); ++i) {
    const int f = m.constrained[i];
    const Eigen::Vector3d d = directions.row(Eigen::Index(i));
    Complex z(d.dot(m.frames.e1.row(f)), d.dot(m.frames.e2.row(f)));
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()) || std::abs(z) <= 1e-12 * std::max(d.norm(), 1e-300)) {
      return Error{ErrorCode::BadInput, "the direction on face " + std::to_string(f) +
                                            " is not finite or not tangent to the face"};
    }
    c(Eigen::Index(i)) = std::pow(z / std::abs(z), n);
  }
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nf);
  for (std::size_t i = 0; i < m.constrained.size(); ++i) rhs(m.constrained[i]) = c(Eigen::Index(i));
  for (const auto& k : m.couplings) rhs(k.free) -= k.coefficient * c(k.constrainedIndex);
  const Eigen::VectorXcd x = m.chol.solve(rhs);
  DirectionFieldResult r;
  const double bn = rhs.norm();
  const Eigen::VectorXcd res = m.A.selfadjointView<Eigen::Lower>() * x - rhs;
  r.report.residual = bn > 0 ? res.norm() / bn : res.norm();
  r.directions.resize(nf, 3);
  r.magnitude.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const Complex z = m.slot[std::size_t(f)] >= 0 ? c(m.slot[std::size_t(f)]) : x(f);
    r.magnitude(f) = std::abs(z);
    Complex w = r.magnitude(f) > 0 ? z / r.magnitude(f) : Complex(1, 0);
    if (n > 1) w = std::polar(1.0, std::arg(z) / n);  // a representative n-th root
    r.directions.row(f) = w.real() * m.frames.e1.row(f) + w.imag() * m.frames.e2.row(f);
  }
  r.report.iterations = 1;
  r.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Result<DirectionFieldResult> directionField(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                            const std::vector<int>& constrainedFaces,
                                            const Eigen::MatrixX3d& directions, const DirectionFieldOptions& options,
                                            const JobContext& context) {
  const auto start = std::chrono::steady_clock::now();
  context.progress(0.0, "direction field");
  DirectionFieldSolver solver(options);
  if (auto s = solver.analyze(V, F, constrainedFaces); !s) return s.error();
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "direction field cancelled"};
  auto r = solver.solve(directions);
  if (r) r.value().report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  context.progress(1.0, "direction field");
  return r;
}

}  // namespace recto::param
