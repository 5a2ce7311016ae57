#include "recto/param/lscm.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>

#include "mesh_checks.h"
#include "recto/mesh/topology.h"
#include "recto/param/triangle_frames.h"
#include "sparse_cholesky.h"

namespace recto::param {

Status LscmOptions::Check() const {
  if (boundary == LscmBoundary::Pinned) {
    if (pinnedVertices[0] < 0 || pinnedVertices[1] < 0 || pinnedVertices[0] == pinnedVertices[1]) {
      return Error{ErrorCode::BadInput, "LSCM with pins needs two distinct pinned vertices"};
    }
    if (!pinnedUv.allFinite() || (pinnedUv.row(0) - pinnedUv.row(1)).norm() == 0.0) {
      return Error{ErrorCode::BadInput, "LSCM pins need two distinct finite flat positions"};
    }
  }
  return {};
}

namespace {

// The lower triangle of the unknowns' graph over F, values zero: each column holds its
// diagonal first, then the later unknowns that share a face with it, in order. Assembling into
// it directly avoids the triplet list, which at 500k triangles is 72 MB of fresh memory per solve.
detail::SpMatC lowerPatternOfFaces(const Eigen::MatrixX3i& F, const std::vector<int>& index, int unknowns) {
  std::vector<int> offsets(std::size_t(unknowns) + 1, 0);
  const auto forEachPair = [&](auto&& visit) {
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
      for (int a = 0; a < 3; ++a) {
        const int i = index[std::size_t(F(t, a))], j = index[std::size_t(F(t, (a + 1) % 3))];
        if (i >= 0 && j >= 0 && i != j) visit(std::max(i, j), std::min(i, j));
      }
    }
  };
  forEachPair([&](int, int col) { ++offsets[std::size_t(col) + 1]; });
  for (int c = 0; c < unknowns; ++c) offsets[std::size_t(c) + 1] += offsets[std::size_t(c)] + 1;  // + the diagonal
  std::vector<int> rows(std::size_t(offsets.back())), fill(offsets.begin(), offsets.end() - 1);
  for (int c = 0; c < unknowns; ++c) rows[std::size_t(fill[std::size_t(c)]++)] = c;
  forEachPair([&](int row, int col) { rows[std::size_t(fill[std::size_t(col)]++)] = row; });
  detail::SpMatC A(unknowns, unknowns);
  A.resizeNonZeros(Eigen::Index(rows.size()));
  int k = 0;
  for (int c = 0; c < unknowns; ++c) {
    A.outerIndexPtr()[c] = k;
    const auto begin = rows.begin() + offsets[std::size_t(c)], end = rows.begin() + offsets[std::size_t(c) + 1];
    std::sort(begin, end);  // the diagonal first (every other row is later); an interior edge twice
    for (auto it = begin; it != end; ++it) {
      if (it == begin || *it != *(it - 1)) A.innerIndexPtr()[k++] = *it;
    }
  }
  A.outerIndexPtr()[unknowns] = k;
  A.resizeNonZeros(k);
  A.coeffs().setZero();
  return A;
}

// Two boundary vertices roughly a diameter apart (two farthest-point sweeps over the boundary).
std::array<int, 2> farBoundaryPair(const Eigen::MatrixX3d& V, const std::vector<int>& loop) {
  auto farthestFrom = [&](int from) {
    int best = loop.front();
    double bestD = -1;
    for (int v : loop) {
      const double d = (V.row(v) - V.row(from)).squaredNorm();
      if (d > bestD) bestD = d, best = v;
    }
    return best;
  };
  const int a = farthestFrom(loop.front());
  const int b = farthestFrom(a);
  return {a, b};
}

}  // namespace

Result<LscmResult> lscm(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const LscmOptions& options,
                        const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  detail::MeshTopologyInfo topology;
  if (auto s = detail::validateForParam(V, F,
                                        options.topology == LscmTopology::Disc
                                            ? detail::TopologyRequirement::Disc
                                            : detail::TopologyRequirement::ConnectedWithBoundary,
                                        &topology);
      !s) {
    return s.error();
  }
  const auto start = std::chrono::steady_clock::now();
  const int nv = int(V.rows());
  LscmResult result;
  Eigen::Matrix2d pinUv;
  if (options.boundary == LscmBoundary::Pinned) {
    if (options.pinnedVertices[0] >= nv || options.pinnedVertices[1] >= nv) {
      return Error{ErrorCode::BadInput, "an LSCM pin refers to a vertex the mesh does not have"};
    }
    result.pinned = options.pinnedVertices;
    pinUv = options.pinnedUv;
  } else {
    const auto loops = topology.valid ? std::move(topology.loops) : mesh::boundaryLoops(F, nv);
    RECTO_CHECK(!loops.empty(), "validated mesh without boundary");
    result.pinned = farBoundaryPair(V, loops.front());
    pinUv << 0, 0, (V.row(result.pinned[0]) - V.row(result.pinned[1])).norm(), 0;
  }
  context.progress(0.0, "LSCM: assembling");

  // Complex unknowns z_i = u_i + i v_i; pinned vertices and vertices used by no face are not
  // unknowns. Both Cauchy–Riemann residuals of a triangle are the real and imaginary parts of
  // Σ_k (g_x,k + i g_y,k) z_k, so the energy is zᴴ M z with M Hermitian #V×#V: half the size
  // of the real 2#V system and half its factorization work.
  std::vector<int> index(std::size_t(nv), -1);
  std::vector<char> used(std::size_t(nv), 0);
  for (Eigen::Index i = 0; i < F.size(); ++i) used[std::size_t(F.data()[i])] = 1;
  int unknowns = 0;
  for (int v = 0; v < nv; ++v) {
    if (!used[std::size_t(v)] || v == result.pinned[0] || v == result.pinned[1]) continue;
    index[std::size_t(v)] = unknowns++;
  }
  using Complex = std::complex<double>;
  std::vector<Complex> known(std::size_t(nv), Complex(0, 0));
  for (int p = 0; p < 2; ++p) known[std::size_t(result.pinned[std::size_t(p)])] = Complex(pinUv(p, 0), pinUv(p, 1));

  const TriangleFrames frames = triangleFrames(V, F);
  detail::SpMatC A = lowerPatternOfFaces(F, index, unknowns);
  Complex* values = A.valuePtr();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(unknowns);
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    Complex w[3];
    int var[3];
    for (int k = 0; k < 3; ++k) {
      w[k] = Complex(frames.gradient(t, k), frames.gradient(t, 3 + k));
      var[k] = index[std::size_t(F(t, k))];
    }
    const double area = frames.area(t);
    for (int a = 0; a < 3; ++a) {
      if (var[a] < 0) continue;
      for (int b = 0; b < 3; ++b) {
        const Complex q = area * std::conj(w[a]) * w[b];  // M(a, b)
        if (var[b] < 0) {
          rhs(var[a]) -= q * known[std::size_t(F(t, b))];
        } else if (var[a] > var[b]) {
          int k = outer[var[b]];  // a column holds a vertex's few later neighbours
          while (inner[k] != var[a]) ++k;
          values[k] += q;
        } else if (var[a] == var[b]) {
          values[outer[var[a]]] += Complex(area * std::norm(w[a]), 0.0);  // exactly real; first in its column
        }
      }
    }
  }
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "LSCM cancelled"};
  context.progress(0.3, "LSCM: factorizing");
  detail::ComplexSparseCholesky chol;
  if (auto s = chol.compute(A); !s) {
    return Error{ErrorCode::BadInput, "LSCM system is singular: the mesh may have flat-folded or disconnected parts"};
  }
  const Eigen::VectorXcd x = chol.solve(rhs);
  if (!x.allFinite()) return Error{ErrorCode::Internal, "LSCM produced non-finite positions"};
  const double bnorm = rhs.norm();
  const Eigen::VectorXcd Ax = A.selfadjointView<Eigen::Lower>() * x;
  result.report.residual = bnorm > 0 ? (Ax - rhs).norm() / bnorm : 0.0;

  result.uv.setZero(nv, 2);
  for (int v = 0; v < nv; ++v) {
    const int i = index[std::size_t(v)];
    const Complex z = i >= 0 ? x(i) : known[std::size_t(v)];
    result.uv(v, 0) = z.real();
    result.uv(v, 1) = z.imag();
  }
  if (options.boundary == LscmBoundary::Free) {
    // Natural boundary: the pins only fixed the similarity; restore the surface's scale.
    double flatArea = 0, surfaceArea = frames.area.sum();
    for (Eigen::Index t = 0; t < F.rows(); ++t) {
      const Eigen::Vector2d a = result.uv.row(F(t, 0)), b = result.uv.row(F(t, 1)), c = result.uv.row(F(t, 2));
      flatArea += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    }
    if (!(flatArea > 0)) return Error{ErrorCode::BadInput, "LSCM collapsed the mesh (zero flat area)"};
    const Eigen::RowVector2d origin = result.uv.row(result.pinned[0]);
    result.uv = ((result.uv.rowwise() - origin) * std::sqrt(surfaceArea / flatArea)).rowwise() + origin;
  }
  result.report.iterations = 1;
  result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  context.progress(1.0, "LSCM: done");
  return result;
}

}  // namespace recto::param
