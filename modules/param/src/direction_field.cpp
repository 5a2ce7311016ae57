#include "recto/param/direction_field.h"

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
  return {};
}

struct DirectionFieldSolver::Impl {
  DirectionFieldOptions options;
  TriangleFrames frames;
  std::vector<int> constrained;
  std::vector<int> index;  // face → free index, or -(constrained index) − 1
  int freeCount = 0;
  detail::SpMatC A;        // free square Hermitian energy (complex z = x + i y per face), lower triangle
  detail::SpMatC B;        // free × constrained coupling
  detail::ComplexSparseCholesky chol;
};

DirectionFieldSolver::DirectionFieldSolver(DirectionFieldOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
}
DirectionFieldSolver::~DirectionFieldSolver() = default;
DirectionFieldSolver::DirectionFieldSolver(DirectionFieldSolver&&) noexcept = default;
DirectionFieldSolver& DirectionFieldSolver::operator=(DirectionFieldSolver&&) noexcept = default;

Status DirectionFieldSolver::analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                     const std::vector<int>& constrainedFaces) {
  Impl& m = *impl_;
  if (auto s = m.options.Check(); !s) return s;
  detail::MeshTopologyInfo info;
  if (auto s = detail::validateForParam(V, F, detail::TopologyRequirement::ManifoldEdges, &info); !s) return s;
  if (constrainedFaces.empty()) return Error{ErrorCode::BadInput, "a direction field needs at least one constrained face"};
  const int nf = int(F.rows());
  m.frames = triangleFrames(V, F);
  m.constrained = constrainedFaces;
  m.index.assign(std::size_t(nf), 0);
  for (std::size_t i = 0; i < constrainedFaces.size(); ++i) {
    const int f = constrainedFaces[i];
    if (f < 0 || f >= nf) return Error{ErrorCode::BadInput, "constrained face " + std::to_string(f) + " is out of range"};
    if (m.index[std::size_t(f)] < 0) return Error{ErrorCode::BadInput, "face " + std::to_string(f) + " is constrained twice"};
    m.index[std::size_t(f)] = -int(i) - 1;
  }
  m.freeCount = 0;
  for (int f = 0; f < nf; ++f) {
    if (m.index[std::size_t(f)] >= 0) m.index[std::size_t(f)] = m.freeCount++;
  }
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
  const auto edgeCount = Eigen::Index(info.edgeV0.size());
  // The energy Σ_e w_e |z_g − r_e z_f|² is Hermitian in one complex unknown per face: a
  // #free×#free complex system has the fill of the face graph, a quarter of the nonzeros and
  // half the factorization work of its real 2×2-block form.
  using Complex = std::complex<double>;
  std::vector<Eigen::Triplet<Complex, int>> ta, tb;
  ta.reserve(std::size_t(edgeCount) * 3 + std::size_t(m.freeCount));
  const int n = m.options.symmetry;
  for (std::size_t e = 0; e < std::size_t(edgeCount); ++e) {
    const int f = info.edgeF0[e], g = info.edgeF1[e];
    if (g < 0) continue;
    const Eigen::Vector3d edge = V.row(info.edgeV1[e]) - V.row(info.edgeV0[e]);
    Complex ef(edge.dot(m.frames.e1.row(f)), edge.dot(m.frames.e2.row(f)));
    Complex eg(edge.dot(m.frames.e1.row(g)), edge.dot(m.frames.e2.row(g)));
    ef /= std::abs(ef);
    eg /= std::abs(eg);
    // z_g = r z_f carries a vector of f's frame to g's keeping its angle with the shared edge.
    const Complex r = std::pow(eg * std::conj(ef), n);
    const double w = edge.squaredNorm() / (m.frames.area(f) + m.frames.area(g));
    const int i = m.index[std::size_t(f)], j = m.index[std::size_t(g)];
    // H(f,f) += w, H(g,g) += w, H(g,f) = −w r, H(f,g) = −w r̄.
    if (i >= 0) ta.emplace_back(i, i, Complex(w, 0));
    if (j >= 0) ta.emplace_back(j, j, Complex(w, 0));
    const Complex gf = -w * r;
    if (i >= 0 && j >= 0) {
      if (j > i) ta.emplace_back(j, i, gf); else ta.emplace_back(i, j, std::conj(gf));
    } else if (j >= 0) {
      tb.emplace_back(j, -i - 1, gf);
    } else if (i >= 0) {
      tb.emplace_back(i, -j - 1, std::conj(gf));
    }
  }
  for (int k = 0; k < m.freeCount; ++k) ta.emplace_back(k, k, Complex(0, 0));
  m.A.resize(m.freeCount, m.freeCount);
  m.A.setFromTriplets(ta.begin(), ta.end());
  m.A.makeCompressed();
  m.B.resize(m.freeCount, Eigen::Index(constrainedFaces.size()));
  m.B.setFromTriplets(tb.begin(), tb.end());
  if (m.freeCount > 0) {
    if (auto s = m.chol.compute(m.A); !s) {
      return Error{ErrorCode::BadInput, "the direction field is undetermined: some connected piece of the mesh has "
                                        "no constrained face"};
    }
  }
  return {};
}

Result<DirectionFieldResult> DirectionFieldSolver::solve(const Eigen::MatrixX3d& directions) const {
  const Impl& m = *impl_;
  RECTO_CHECK(!m.index.empty(), "DirectionFieldSolver::solve before analyze");
  if (directions.rows() != Eigen::Index(m.constrained.size())) {
    return Error{ErrorCode::BadInput, "one direction per constrained face is needed"};
  }
  const auto start = std::chrono::steady_clock::now();
  const int n = m.options.symmetry;
  Eigen::VectorXcd c(Eigen::Index(m.constrained.size()));
  for (std::size_t i = 0; i < m.constrained.size(); ++i) {
    const int f = m.constrained[i];
    const Eigen::Vector3d d = directions.row(Eigen::Index(i));
    std::complex<double> z(d.dot(m.frames.e1.row(f)), d.dot(m.frames.e2.row(f)));
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()) || std::abs(z) <= 1e-12 * std::max(d.norm(), 1e-300)) {
      return Error{ErrorCode::BadInput, "the direction on face " + std::to_string(f) +
                                            " is not finite or not tangent to the face"};
    }
    c(Eigen::Index(i)) = std::pow(z / std::abs(z), n);
  }
  Eigen::VectorXcd x;
  DirectionFieldResult r;
  if (m.freeCount > 0) {
    const Eigen::VectorXcd rhs = -(m.B * c);
    x = m.chol.solve(rhs);
    const double bn = rhs.norm();
    const Eigen::VectorXcd res = m.A.selfadjointView<Eigen::Lower>() * x - rhs;
    r.report.residual = bn > 0 ? res.norm() / bn : res.norm();
  }
  const int nf = int(m.index.size());
  r.directions.resize(nf, 3);
  r.magnitude.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const int i = m.index[std::size_t(f)];
    const std::complex<double> z = i >= 0 ? x(i) : c(-i - 1);
    r.magnitude(f) = std::abs(z);
    const double angle = std::arg(z) / n;
    r.directions.row(f) = std::cos(angle) * m.frames.e1.row(f) + std::sin(angle) * m.frames.e2.row(f);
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
