#include "recto/param/lscm.h"

#include <chrono>
#include <cmath>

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

  // Unknowns: (u_i, v_i) interleaved; pinned vertices and vertices used by no face are not unknowns.
  std::vector<int> index(std::size_t(2 * nv), -1);
  std::vector<char> used(std::size_t(nv), 0);
  for (Eigen::Index i = 0; i < F.size(); ++i) used[std::size_t(F.data()[i])] = 1;
  int unknowns = 0;
  for (int v = 0; v < nv; ++v) {
    if (!used[std::size_t(v)] || v == result.pinned[0] || v == result.pinned[1]) continue;
    index[std::size_t(2 * v)] = unknowns++;
    index[std::size_t(2 * v + 1)] = unknowns++;
  }
  Eigen::VectorXd known = Eigen::VectorXd::Zero(2 * nv);
  for (int p = 0; p < 2; ++p) {
    known(2 * result.pinned[std::size_t(p)]) = pinUv(p, 0);
    known(2 * result.pinned[std::size_t(p)] + 1) = pinUv(p, 1);
  }

  const TriangleFrames frames = triangleFrames(V, F);
  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(std::size_t(F.rows()) * 21);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    // Two Cauchy–Riemann residuals, each over (u0, v0, u1, v1, u2, v2), weighted by sqrt(area).
    Eigen::Matrix<double, 2, 6> R;
    for (int k = 0; k < 3; ++k) {
      const double gx = frames.gradient(t, k), gy = frames.gradient(t, 3 + k);
      R(0, 2 * k) = gx;
      R(0, 2 * k + 1) = -gy;
      R(1, 2 * k) = gy;
      R(1, 2 * k + 1) = gx;
    }
    const Eigen::Matrix<double, 6, 6> Q = frames.area(t) * R.transpose() * R;
    int var[6];
    for (int k = 0; k < 3; ++k) {
      var[2 * k] = 2 * F(t, k);
      var[2 * k + 1] = 2 * F(t, k) + 1;
    }
    for (int a = 0; a < 6; ++a) {
      const int ia = index[std::size_t(var[a])];
      if (ia < 0) continue;
      for (int b = 0; b < 6; ++b) {
        const int ib = index[std::size_t(var[b])];
        if (ib < 0) {
          rhs(ia) -= Q(a, b) * known(var[b]);
        } else if (ia >= ib) {
          trip.emplace_back(ia, ib, Q(a, b));
        }
      }
    }
  }
  detail::SpMat A(unknowns, unknowns);
  A.setFromTriplets(trip.begin(), trip.end());
  A.makeCompressed();
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "LSCM cancelled"};
  context.progress(0.3, "LSCM: factorizing");
  detail::SparseCholesky chol;
  if (auto s = chol.compute(A); !s) {
    return Error{ErrorCode::BadInput, "LSCM system is singular: the mesh may have flat-folded or disconnected parts"};
  }
  const Eigen::VectorXd x = chol.solve(rhs);
  if (!x.allFinite()) return Error{ErrorCode::Internal, "LSCM produced non-finite positions"};
  const double bnorm = rhs.norm();
  Eigen::VectorXd Ax = A.selfadjointView<Eigen::Lower>() * x;
  result.report.residual = bnorm > 0 ? (Ax - rhs).norm() / bnorm : 0.0;

  result.uv.setZero(nv, 2);
  for (int v = 0; v < nv; ++v) {
    for (int c = 0; c < 2; ++c) {
      const int i = index[std::size_t(2 * v + c)];
      result.uv(v, c) = i >= 0 ? x(i) : known(2 * v + c);
    }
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
