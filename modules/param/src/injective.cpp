#include <Eigen/Dense>

#include "recto/param/injective.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "flat_system.h"
#include "recto/mesh/topology.h"
#include "recto/param/poisson.h"
#include "recto/param/triangle_frames.h"

namespace recto::param {

namespace detail {
Status checkTargets(const std::vector<Eigen::Matrix2d>& targets, Eigen::Index faces);
double constraintResidual(const FlatSystem& system, const Eigen::MatrixX2d& uv);
}  // namespace detail

Status InjectiveOptions::Check() const {
  if (!(barrierThreshold > 0 && barrierThreshold < 1)) return Error{ErrorCode::BadInput, "barrierThreshold must be in (0, 1)"};
  if (!(barrierWeight > 0)) return Error{ErrorCode::BadInput, "barrierWeight must be positive"};
  if (maxIterations < 1 || maxSubsteps < 1 || newtonPerSubstep < 0) {
    return Error{ErrorCode::BadInput, "iteration limits must be positive"};
  }
  if (!(tolerance > 0) || !(energyTolerance >= 0) || !(minDeterminant > 0)) {
    return Error{ErrorCode::BadInput, "tolerances must be positive"};
  }
  if (zeroedTargetRounds < 0) return Error{ErrorCode::BadInput, "zeroedTargetRounds must not be negative"};
  return {};
}

Result<Eigen::MatrixX2d> tutteEmbedding(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, double radius) {
  const int nv = int(V.rows());
  const auto loops = mesh::boundaryLoops(F, nv);
  if (loops.size() != 1) return Error{ErrorCode::BadInput, "a Tutte embedding needs a disc (one boundary loop)"};
  const auto& loop = loops.front();
  Eigen::MatrixX2d uv = Eigen::MatrixX2d::Zero(nv, 2);
  std::vector<int> index(std::size_t(nv), -1);
  double total = 0;
  std::vector<double> arc(loop.size(), 0.0);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    arc[i] = total;
    total += (V.row(loop[(i + 1) % loop.size()]) - V.row(loop[i])).norm();
  }
  std::vector<char> onBoundary(std::size_t(nv), 0);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const double angle = 2 * std::numbers::pi * arc[i] / total;
    uv.row(loop[i]) << radius * std::cos(angle), radius * std::sin(angle);
    onBoundary[std::size_t(loop[i])] = 1;
  }
  std::vector<char> used(std::size_t(nv), 0);
  for (Eigen::Index i = 0; i < F.size(); ++i) used[std::size_t(F.data()[i])] = 1;
  int n = 0;
  for (int v = 0; v < nv; ++v) {
    if (!onBoundary[std::size_t(v)] && used[std::size_t(v)]) index[std::size_t(v)] = n++;
  }
  if (n == 0) return uv;
  const mesh::EdgeTopology topo = mesh::edgeTopology(F, nv);
  std::vector<Eigen::Triplet<double, int>> trip;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
  for (Eigen::Index e = 0; e < topo.edges.rows(); ++e) {
    const int a = topo.edges(e, 0), b = topo.edges(e, 1);
    const int ia = index[std::size_t(a)], ib = index[std::size_t(b)];
    if (ia >= 0) trip.emplace_back(ia, ia, 1.0);
    if (ib >= 0) trip.emplace_back(ib, ib, 1.0);
    if (ia >= 0 && ib >= 0) {
      trip.emplace_back(std::max(ia, ib), std::min(ia, ib), -1.0);
    } else if (ia >= 0) {
      rhs.row(ia) += uv.row(b);
    } else if (ib >= 0) {
      rhs.row(ib) += uv.row(a);
    }
  }
  detail::SpMat L(n, n);
  L.setFromTriplets(trip.begin(), trip.end());
  L.makeCompressed();
  detail::SparseCholesky chol;
  if (auto s = chol.compute(L); !s) return Error{ErrorCode::BadInput, "the Tutte system is singular"};
  const Eigen::MatrixXd x = chol.solve(Eigen::MatrixXd(rhs));
  for (int v = 0; v < nv; ++v) {
    if (index[std::size_t(v)] >= 0) uv.row(v) = x.row(index[std::size_t(v)]);
  }
  return uv;
}

namespace {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;
using Mat46 = Eigen::Matrix<double, 4, 6>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Schüller et al.'s C² barrier on x = det/(threshold·s) ∈ (0, 1): φ = 1/g − 1, g = x³ − 3x² + 3x.
struct Barrier {
  double phi, d1, d2;
};
Barrier barrier(double x) {
  if (x >= 1) return {0, 0, 0};
  const double g = x * x * x - 3 * x * x + 3 * x, g1 = 3 * (x - 1) * (x - 1), g2 = 6 * (x - 1);
  return {1 / g - 1, -g1 / (g * g), (2 * g1 * g1 - g * g2) / (g * g * g)};
}

// Smallest α > 0 with det(J + αK) = 0, or +∞.
double maxStep(const Eigen::Matrix2d& J, const Eigen::Matrix2d& K) {
  const double c = J.determinant();
  const double b = J(0, 0) * K(1, 1) + K(0, 0) * J(1, 1) - J(0, 1) * K(1, 0) - K(0, 1) * J(1, 0);
  const double a = K.determinant();
  const double inf = std::numeric_limits<double>::infinity();
  const double scale = std::abs(a) + std::abs(b) + std::abs(c);
  if (std::abs(a) <= 1e-14 * scale) return b < 0 ? -c / b : inf;
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return inf;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double best = inf;
  for (double r : {q / a, q != 0 ? c / q : inf}) {
    if (r > 0 && r < best) best = r;
  }
  return best;
}

}  // namespace

struct InjectiveSolver::Impl {
  InjectiveOptions options;
  detail::FlatSystem system;
  Eigen::MatrixX3d V;
  FlatConstraints constraints;
  detail::ReducedAssembler assembler;
  detail::SparseCholesky chol;
  detail::SpMat H;
  bool ready = false;
  bool assemblerReady = false;  // the 2-axis Newton assembler, built on the first barrier step
  std::vector<char> coupled;    // triangles whose Hessian blocks couple u and v in its pattern
  std::vector<char> activeNow;  // where the barrier acts at the current iterate

  // coupled ∪ active, plus kCouplingRings rings of triangles around the newly active ones: the
  // barrier front moves a little per Newton step, and each growth costs a new analysis.
  void growCoupledSet(const std::vector<char>& active) {
    constexpr int kCouplingRings = 3;
    std::vector<char> grown(coupled.size(), 0), near(std::size_t(nv()), 0);
    for (std::size_t t = 0; t < active.size(); ++t) grown[t] = active[t] != 0 && coupled[t] == 0;
    for (int ring = 0; ring < kCouplingRings; ++ring) {
      for (Eigen::Index t = 0; t < F().rows(); ++t) {
        if (grown[std::size_t(t)] != 0) {
          for (int k = 0; k < 3; ++k) near[std::size_t(F()(t, k))] = 1;
        }
      }
      for (Eigen::Index t = 0; t < F().rows(); ++t) {
        if (near[std::size_t(F()(t, 0))] != 0 || near[std::size_t(F()(t, 1))] != 0 || near[std::size_t(F()(t, 2))] != 0) {
          grown[std::size_t(t)] = 1;
        }
      }
    }
    for (std::size_t t = 0; t < coupled.size(); ++t) coupled[t] = coupled[t] != 0 || grown[t] != 0 || active[t] != 0;
  }
  // `chol` holds the factorization of a Newton Hessian of this solve, and the last step taken
  // with it went well enough to take the next one with it too (see newtonStep).
  bool factorCurrent = false, reuseFactor = false;
  double lastStepDecrement = 0;  // the previous step's Newton decrement (absolute)
  // Per solve.
  std::vector<Eigen::Matrix2d> T;
  std::vector<double> s;  // barrier scale per triangle
  double detReference = 1;
  std::vector<double> blocks;

  int nv() const { return system.vertexCount(); }
  const Eigen::MatrixX3i& F() const { return system.faces(); }

  Eigen::Matrix2d jacobian(const Eigen::MatrixX2d& uv, Eigen::Index t) const {
    const auto& g = system.frames().gradient;
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int v = F()(t, k);
      J(0, 0) += uv(v, 0) * g(t, k);
      J(0, 1) += uv(v, 0) * g(t, 3 + k);
      J(1, 0) += uv(v, 1) * g(t, k);
      J(1, 1) += uv(v, 1) * g(t, 3 + k);
    }
    return J;
  }

  double energy(const Eigen::MatrixX2d& uv, double* data = nullptr) const {
    double e = 0, ed = 0;
    const auto& area = system.frames().area;
    for (Eigen::Index t = 0; t < F().rows(); ++t) {
      const Eigen::Matrix2d J = jacobian(uv, t);
      const double det = J.determinant();
      if (!(det > 0)) return std::numeric_limits<double>::infinity();
      const double dt = area(t) * (J - T[std::size_t(t)]).squaredNorm();
      ed += dt;
      const double st = s[std::size_t(t)];
      e += dt + area(t) * options.barrierWeight * st * barrier(det / (options.barrierThreshold * st)).phi;
    }
    if (data != nullptr) *data = ed;
    return e;
  }

  double maxStepAlong(const Eigen::MatrixX2d& uv, const Eigen::MatrixX2d& dir) const {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index t = 0; t < F().rows(); ++t) best = std::min(best, maxStep(jacobian(uv, t), jacobian(dir, t)));
    return best;
  }


  void prepareTargets(const std::vector<Eigen::Matrix2d>& targets) {
    T = targets;
    s.resize(T.size());
    std::vector<double> dets(T.size());
    for (std::size_t t = 0; t < T.size(); ++t) dets[t] = std::abs(T[t].determinant());
    std::vector<double> sorted = dets;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double median = sorted.empty() ? 1.0 : sorted[sorted.size() / 2];
    detReference = median > 0 ? median : 1.0;
    for (std::size_t t = 0; t < T.size(); ++t) s[t] = std::max(dets[t], 0.01 * detReference);
  }

  // Nᵀ g for both axes (g: 2·#V, axis-major), as [axis 0 free; axis 1 free].
  Eigen::VectorXd reduceBoth(const Eigen::VectorXd& g) const {
    const int n = nv();
    const Eigen::VectorXd r0 = system.reduce(0, g.head(n)), r1 = system.reduce(1, g.tail(n));
    Eigen::VectorXd r(r0.size() + r1.size());
    r << r0, r1;
    return r;
  }

  // Per-triangle gradient (and, with blocks != nullptr, the clamped 6×6 Hessian blocks) of the
  // energy at uv; returns whether any barrier is active, and marks in activeOut (optional) the
  // triangles where one is: only their blocks couple u and v.
  bool localTerms(const Eigen::MatrixX2d& uv, Eigen::VectorXd& g, std::vector<double>* blocksOut,
                  std::vector<char>* activeOut = nullptr) const {
    const auto& fr = system.frames();
    const int n = nv();
    const Eigen::Index nf = F().rows();
    g.setZero(2 * n);
    if (activeOut != nullptr) activeOut->assign(std::size_t(nf), 0);
    bool active = false;
    const double mu = options.barrierWeight, tau = options.barrierThreshold;
    for (Eigen::Index t = 0; t < nf; ++t) {
      const Eigen::Matrix2d J = jacobian(uv, t);
      const double A = fr.area(t), st = s[std::size_t(t)];
      Vec4 gJ;
      gJ << J(0, 0) - T[std::size_t(t)](0, 0), J(0, 1) - T[std::size_t(t)](0, 1), J(1, 0) - T[std::size_t(t)](1, 0),
          J(1, 1) - T[std::size_t(t)](1, 1);
      gJ *= 2 * A;
      Mat4 HJ = 2 * A * Mat4::Identity();
      const double det = J.determinant();
      const Barrier b = barrier(det / (tau * st));
      if (b.d1 != 0 || b.d2 != 0) {
        active = true;
        if (activeOut != nullptr) (*activeOut)[std::size_t(t)] = 1;
        Vec4 cof;
        cof << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
        gJ += A * mu * b.d1 / tau * cof;
        if (blocksOut != nullptr) {
          Mat4 Hdet = Mat4::Zero();
          Hdet(0, 3) = Hdet(3, 0) = 1;
          Hdet(1, 2) = Hdet(2, 1) = -1;
          // Only the barrier's part is clamped to positive semidefinite: then the local Hessian
          // is at least the data term's 2A·I, which the convergence test in newtonStep relies on.
          const Mat4 Hb = A * mu * (b.d2 / (tau * tau * st) * cof * cof.transpose() + b.d1 / tau * Hdet);
          Eigen::SelfAdjointEigenSolver<Mat4> eig(Hb);
          const Vec4 lambda = eig.eigenvalues().cwiseMax(0.0);
          HJ += eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
        }
      }
      Mat46 D = Mat46::Zero();
      for (int k = 0; k < 3; ++k) {
        D(0, k) = fr.gradient(t, k);
        D(1, k) = fr.gradient(t, 3 + k);
        D(2, 3 + k) = fr.gradient(t, k);
        D(3, 3 + k) = fr.gradient(t, 3 + k);
      }
      const Eigen::Matrix<double, 6, 1> gl = D.transpose() * gJ;
      for (int p = 0; p < 6; ++p) g((p / 3) * n + F()(t, p % 3)) += gl(p);
      if (blocksOut != nullptr) {
        const Mat6 Hl = D.transpose() * HJ * D;
        std::copy(Hl.data(), Hl.data() + 36, blocksOut->begin() + std::ptrdiff_t(t) * 36);
      }
    }
    return active;
  }

  // What one Newton step achieved, relative to the energy before it.
  struct Step {
    double decrement = 0;  // the Newton decrement −gᵀd (the model's predicted decrease, doubled)
    double decrease = 0;   // the energy decrease the line search accepted
    bool stale = false;    // taken with an earlier iteration's Hessian: no proof of convergence
  };

  // One projected-Newton step with the flip-preventing line search: the step starts at the
  // largest length before any det J_t reaches zero (times 0.9, at most 1) and halves until the
  // energy decreases enough. A zero Step: converged (no gradient, or no decrease possible).
  Result<Step> newtonStep(Eigen::MatrixX2d& uv, double gradientScale) {
    const int n = nv();
    Eigen::VectorXd g;
    const bool active = localTerms(uv, g, nullptr);
    const Eigen::VectorXd gr = reduceBoth(g);
    if (gr.size() == 0 || gr.lpNorm<Eigen::Infinity>() <= 1e-11 * gradientScale) return Step{};
    const int n0 = system.elimination(0).freeCount(), n1 = system.elimination(1).freeCount();
    Eigen::VectorXd dy;
    bool reused = false;
    const double e0 = energy(uv);
    if (!active) {
      // No barrier anywhere: the Hessian is 2·blockdiag(Nᵀ L N) per axis, already factorized by
      // the flat system; no assembly or factorization.
      dy.resize(n0 + n1);
      if (n0 > 0) dy.head(n0) = -0.5 * system.solveReduced(0, gr.head(n0));
      if (n1 > 0) dy.tail(n1) = -0.5 * system.solveReduced(1, gr.tail(n1));
    } else {
      // The barrier's clamped Hessian is positive semidefinite, so gᵀ(H_data + H_barrier)⁻¹g ≤
      // gᵀH_data⁻¹g: when the decrement through the data Hessian (two back-substitutions with
      // the flat system's factors) is already below the tolerance, so is Newton's, and the
      // factorization is skipped. This is what keeps a warm re-solve from a converged map cheap.
      double bound = 0;
      if (n0 > 0) bound += 0.5 * gr.head(n0).dot(system.solveReduced(0, gr.head(n0)));
      if (n1 > 0) bound += 0.5 * gr.tail(n1).dot(system.solveReduced(1, gr.tail(n1)));
      if (bound <= options.tolerance * e0) return Step{};
      reused = factorCurrent && reuseFactor;
      if (!reused) {
        blocks.resize(std::size_t(F().rows()) * 36);
        localTerms(uv, g, &blocks, &activeNow);
        // The pattern couples u and v only in triangles where the barrier acts (elsewhere the
        // Hessian is two scalar Laplacians); it grows, with rings, when the barrier reaches
        // further, so it is rebuilt and re-analysed a few times per solve at most.
        const bool first = !assemblerReady || coupled.size() != activeNow.size();
        if (coupled.size() != activeNow.size()) coupled.assign(activeNow.size(), 0);
        std::vector<char> needed = activeNow;
        if (first) {
          // Where the targets themselves are within the barrier's reach (reflected or nearly
          // degenerate), the barrier will hold the map: coupled from the start.
          for (std::size_t t = 0; t < T.size(); ++t) {
            if (T[t].determinant() < options.barrierThreshold * s[t]) needed[t] = 1;
          }
        }
        bool grows = first;
        for (std::size_t t = 0; t < needed.size() && !grows; ++t) grows = needed[t] != 0 && coupled[t] == 0;
        if (grows) {
          growCoupledSet(needed);
          assembler.build(F(), 2, {&system.elimination(0), &system.elimination(1)}, &coupled);
          H = detail::SpMat();  // the old values do not fit the new pattern
          assemblerReady = true;
        }
        assembler.assemble(blocks, H);
        if (auto st = chol.compute(H); !st) return Error{ErrorCode::Internal, "the Newton system is not positive definite"};
        factorCurrent = true;
      }
      dy = -chol.solve(gr);
    }
    const double decrement = -gr.dot(dy);
    Eigen::MatrixX2d dx(n, 2);
    dx.col(0) = system.expandDirection(0, dy.head(n0));
    dx.col(1) = system.expandDirection(1, dy.tail(n1));
    double alpha = std::min(1.0, 0.9 * maxStepAlong(uv, dx));
    for (int k = 0; k < 40; ++k, alpha *= 0.5) {
      const Eigen::MatrixX2d trial = uv + alpha * dx;
      const double e = energy(trial);
      if (e <= e0 - 1e-4 * alpha * decrement) {
        uv = trial;
        // The factorization costs far more than a step (about 20 back-substitutions at 50k
        // triangles), so the next step reuses it (a quasi-Newton step with a slightly stale,
        // still positive definite Hessian) while full steps achieve at least half the model's
        // decrease; otherwise the next step refactorizes.
        reuseFactor = active && alpha == 1.0 && e0 - e >= 0.25 * decrement;
        // A stale Hessian converges linearly: once the decrement no longer halves per step,
        // a fresh factorization (quadratic convergence) costs less than the steps it saves.
        if (reused && decrement > 0.5 * lastStepDecrement) reuseFactor = false;
        lastStepDecrement = decrement;
        const double scale = std::max(e0, 1e-300);
        if (reused && decrement <= options.tolerance * scale) reuseFactor = false;  // confirm with a fresh one
        return Step{decrement / scale, (e0 - e) / scale, reused};
      }
    }
    reuseFactor = false;
    if (reused) return newtonStep(uv, gradientScale);  // retry with the current Hessian
    return Step{};  // no decrease possible at machine precision: converged
  }

  std::vector<Eigen::Matrix2d> jacobians(const Eigen::MatrixX2d& uv) const {
    std::vector<Eigen::Matrix2d> J(std::size_t(F().rows()));
    for (Eigen::Index t = 0; t < F().rows(); ++t) J[std::size_t(t)] = jacobian(uv, t);
    return J;
  }

  // Some det J_t inside the barrier's reach (below barrierThreshold · s_t).
  bool barrierActive(const Eigen::MatrixX2d& uv) const {
    for (Eigen::Index t = 0; t < F().rows(); ++t) {
      if (jacobian(uv, t).determinant() < options.barrierThreshold * s[std::size_t(t)]) return true;
    }
    return false;
  }

  // A start for Newton: flip-free, and no det J_t within a thousandth of the barrier's reach.
  // Nearer zero the barrier's curvature (∝ 1/det³) swamps the data term's by so much that the
  // Newton system loses positive definiteness to rounding (a harmonic fill once left a
  // triangle at 4·10⁻¹⁴ of it: curvature 10⁴⁰).
  bool wellInside(const Eigen::MatrixX2d& uv, Eigen::Index t) const {
    return jacobian(uv, t).determinant() >= kStartFloor * options.barrierThreshold * s[std::size_t(t)];
  }
  bool goodStart(const Eigen::MatrixX2d& uv) const {
    if (!uv.allFinite()) return false;
    for (Eigen::Index t = 0; t < F().rows(); ++t) {
      if (!wellInside(uv, t)) return false;
    }
    return true;
  }
  static constexpr double kStartFloor = 1e-3;

  // A flip-free start on the constraint set when the linear solve folds: triangles whose
  // targets no orientation-preserving map follows (reflected, or det T_t below the barrier's
  // floor), the triangles the linear solve folds and a ring around both get a zero target.
  // That region is then filled by the Dirichlet-minimal (harmonic) interpolation of its
  // surroundings, which keeps orientation where the surroundings' image is not folded, while
  // every other triangle keeps its target and the hard constraints hold exactly. Each round
  // grows the region by the triangles still folded (or not well inside, see goodStart) plus a
  // ring and costs one back-substitution with the flat system's factorizations. False when no
  // round gives a good start.
  bool zeroedTargetStart(const std::vector<Eigen::Matrix2d>& targets, const Eigen::MatrixX2d& linear,
                         Eigen::MatrixX2d& out) const {
    const Eigen::Index nf = F().rows();
    std::vector<char> zeroed(std::size_t(nf), 0);
    for (Eigen::Index t = 0; t < nf; ++t) {
      zeroed[std::size_t(t)] = targets[std::size_t(t)].determinant() < 0.01 * detReference ? 1 : 0;
    }
    std::vector<char> touched(std::size_t(nv()), 0);
    std::vector<Eigen::Matrix2d> reduced = targets;
    Eigen::MatrixX2d x = linear;
    for (int round = 0; round < options.zeroedTargetRounds; ++round) {
      for (Eigen::Index t = 0; t < nf; ++t) {
        if (!wellInside(x, t)) zeroed[std::size_t(t)] = 1;
      }
      std::fill(touched.begin(), touched.end(), 0);
      for (Eigen::Index t = 0; t < nf; ++t) {
        if (zeroed[std::size_t(t)] != 0) {
          for (int k = 0; k < 3; ++k) touched[std::size_t(F()(t, k))] = 1;
        }
      }
      for (Eigen::Index t = 0; t < nf; ++t) {
        bool ring = false;
        for (int k = 0; k < 3; ++k) ring = ring || touched[std::size_t(F()(t, k))] != 0;
        if (ring) zeroed[std::size_t(t)] = 1;
        reduced[std::size_t(t)] = zeroed[std::size_t(t)] != 0 ? Eigen::Matrix2d::Zero() : targets[std::size_t(t)];
      }
      x = system.solveLinear(reduced, nullptr);
      if (goodStart(x)) {
        out = std::move(x);
        return true;
      }
    }
    return false;
  }

  // Tutte embedding onto a circle of the targets' total area, rotated and moved onto the
  // linear solution (Procrustes without reflection) so the constraints are nearly met.
  Result<Eigen::MatrixX2d> tutteStart(const Eigen::MatrixX2d& linear) const {
    double targetArea = 0;
    for (Eigen::Index t = 0; t < F().rows(); ++t) targetArea += system.frames().area(t) * s[std::size_t(t)];
    auto tutte = tutteEmbedding(V, F(), std::sqrt(targetArea / std::numbers::pi));
    if (!tutte) return tutte.error();
    Eigen::MatrixX2d uv = std::move(tutte).value();
    const Eigen::RowVector2d cu = uv.colwise().mean(), cl = linear.colwise().mean();
    const Eigen::Matrix2d M = (uv.rowwise() - cu).transpose() * (linear.rowwise() - cl);
    const double angle = std::atan2(M(0, 1) - M(1, 0), M(0, 0) + M(1, 1));
    Eigen::Matrix2d R;
    R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    uv = ((uv.rowwise() - cu) * R.transpose()).rowwise() + cl;
    if (countFlipped(F(), uv) > 0) return Error{ErrorCode::Internal, "the Tutte embedding folds triangles"};
    return uv;
  }

  // Sub-steps from a flip-free map towards the hard constraints: move along the smoothest
  // correction (the linear solve whose targets are the current Jacobians) as far as no
  // triangle degenerates, then let a few Newton iterations (inside the constraints' null
  // space, so the remaining gap is unchanged) relax the barrier before the next step. These
  // iterations have their own budget (maxSubsteps · newtonPerSubstep), so a long walk cannot
  // use up the iterations of the final minimisation.
  Status walkToConstraints(Eigen::MatrixX2d& uv, double gradientScale, int& substeps, const JobContext& context) {
    double valueScale = 1e-300;
    for (int a = 0; a < 2; ++a) {
      if (system.values(a).size() > 0) valueScale = std::max(valueScale, system.values(a).cwiseAbs().maxCoeff());
    }
    valueScale = std::max(valueScale, (uv.colwise().maxCoeff() - uv.colwise().minCoeff()).norm());
    while (detail::constraintResidual(system, uv) > 1e-12 * valueScale) {
      if (context.stopRequested()) return Error{ErrorCode::Cancelled, "injective inversion cancelled"};
      if (substeps >= options.maxSubsteps) {
        return Error{ErrorCode::BadInput, "the hard constraints cannot be met without folding triangles (stopped after " +
                                              std::to_string(substeps) + " sub-steps)"};
      }
      ++substeps;
      const Eigen::MatrixX2d delta = system.solveLinear(jacobians(uv), nullptr) - uv;
      const double alphaMax = maxStepAlong(uv, delta);
      const double beta = alphaMax > 1.0 ? 1.0 : 0.8 * alphaMax;
      if (!(beta > 1e-12)) return Error{ErrorCode::BadInput, "the hard constraints cannot be met without folding triangles"};
      uv += beta * delta;
      if (beta == 1.0) uv = system.project(uv);
      context.progress(0.5 * std::min(1.0, double(substeps) / options.maxSubsteps), "injective inversion: constraints");
      for (int k = 0; k < options.newtonPerSubstep; ++k) {
        auto step = newtonStep(uv, gradientScale);
        if (!step) return step.error();
        if (step->decrement <= options.tolerance) break;
      }
    }
    return {};
  }

  Result<InjectiveResult> run(const Eigen::MatrixX2d* start, const std::vector<Eigen::Matrix2d>& targets,
                              const JobContext& context);
};

InjectiveSolver::InjectiveSolver(InjectiveOptions options) : impl_(std::make_unique<Impl>()) { impl_->options = options; }
InjectiveSolver::~InjectiveSolver() = default;
InjectiveSolver::InjectiveSolver(InjectiveSolver&&) noexcept = default;
InjectiveSolver& InjectiveSolver::operator=(InjectiveSolver&&) noexcept = default;
int InjectiveSolver::analyzeCount() const { return impl_->chol.analyzeCount(); }

Status InjectiveSolver::analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const FlatConstraints& constraints) {
  impl_->ready = false;
  if (auto s = impl_->options.Check(); !s) return s;
  impl_->system.setOrdering(impl_->options.ordering);
  if (auto s = impl_->system.setMesh(V, F); !s) return s;
  impl_->V = V;
  return setConstraints(constraints);
}

Status InjectiveSolver::setConstraints(const FlatConstraints& constraints) {
  RECTO_CHECK(impl_->system.vertexCount() > 0, "InjectiveSolver::setConstraints before analyze");
  impl_->ready = false;
  if (auto s = impl_->system.setConstraints(constraints); !s) return s;
  impl_->constraints = constraints;
  if (!impl_->system.structureReused()) impl_->assemblerReady = false;
  impl_->ready = true;
  return {};
}

Result<InjectiveResult> InjectiveSolver::solve(const std::vector<Eigen::Matrix2d>& targets, const JobContext& context) {
  return impl_->run(nullptr, targets, context);
}

Result<InjectiveResult> InjectiveSolver::solveFrom(const Eigen::MatrixX2d& start, const std::vector<Eigen::Matrix2d>& targets,
                                                   const JobContext& context) {
  return impl_->run(&start, targets, context);
}

Result<InjectiveResult> InjectiveSolver::Impl::run(const Eigen::MatrixX2d* start,
                                                   const std::vector<Eigen::Matrix2d>& targets,
                                                   const JobContext& context) {
  RECTO_CHECK(ready, "InjectiveSolver::solve before a successful analyze");
  if (auto st = detail::checkTargets(targets, F().rows()); !st) return st.error();
  const auto t0 = std::chrono::steady_clock::now();
  const int n = nv();
  if (start != nullptr && (start->rows() != n || !start->allFinite())) {
    return Error{ErrorCode::BadInput, "the warm start must have one finite (u, v) per vertex"};
  }
  if (start != nullptr && countFlipped(F(), *start) > 0) {
    return Error{ErrorCode::BadInput, "the warm start folds triangles; start from a flip-free map"};
  }
  if (auto st = system.setValues(constraints, start != nullptr ? *start : Eigen::MatrixX2d()); !st) return st.error();
  prepareTargets(targets);
  factorCurrent = reuseFactor = false;
  lastStepDecrement = 0;
  InjectiveResult r;
  context.progress(0.0, "injective inversion: linear solve");
  const Eigen::MatrixX2d linear = system.solveLinear(targets, nullptr);
  r.linearEnergy = system.dataEnergy(linear, targets);
  r.linearFlipped = countFlipped(F(), linear);
  Eigen::VectorXd bFull(2 * n);
  bFull << system.linearTerm(targets, 0), system.linearTerm(targets, 1);
  const double gradientScale = std::max(reduceBoth(bFull).lpNorm<Eigen::Infinity>(), 1e-300);

  // The start, best first. A flip-free linear solution minimises the data term on the
  // constraint set, so it is taken for warm solves too (the previous map is then irrelevant).
  // Otherwise a warm start is moved onto the new constraints (projected in one step when that
  // does not fold, else walked), and a cold one (or a warm one whose walk fails) starts from
  // the linear solve with the unattainable targets zeroed, or, failing that, from a Tutte
  // embedding walked onto the constraints.
  Eigen::MatrixX2d uv;
  bool placed = false;
  Error walkError{ErrorCode::BadInput, "the hard constraints cannot be met without folding triangles"};
  if (r.linearFlipped == 0 && goodStart(linear)) {
    uv = linear;
    r.start = InjectiveStart::LinearSolution;
    placed = true;
  }
  if (!placed && start != nullptr) {
    r.start = InjectiveStart::Given;
    Eigen::MatrixX2d projected = system.solveLinear(jacobians(*start), nullptr);
    if (goodStart(projected)) {
      uv = std::move(projected);
      placed = true;
    } else {
      uv = *start;
      auto walked = walkToConstraints(uv, gradientScale, r.substeps, context);
      if (!walked && walked.error().code == ErrorCode::Cancelled) return walked.error();
      placed = walked.isOk();
      if (!walked) walkError = walked.error();
    }
  }
  if (!placed && zeroedTargetStart(targets, linear, uv)) {
    r.start = InjectiveStart::ZeroedTargets;
    placed = true;
  }
  if (!placed) {
    auto tutte = tutteStart(linear);
    if (!tutte) return tutte.error();
    uv = std::move(tutte).value();
    r.start = InjectiveStart::Tutte;
    int substeps = 0;
    auto walked = walkToConstraints(uv, gradientScale, substeps, context);
    r.substeps += substeps;
    if (!walked) return walked.error().code == ErrorCode::Cancelled ? walked.error() : walkError;
  }

  int iterations = 0, slow = 0;
  double lastDecrement = 0;
  // The linear solution minimises the data term on the constraint set; where no triangle is
  // within the barrier's reach the barrier is zero and flat there, so it is the optimum and
  // a Newton step would only confirm it (at the cost of two back-substitutions).
  const bool optimal = r.start == InjectiveStart::LinearSolution && !barrierActive(uv);
  for (; !optimal && iterations < options.maxIterations; ++iterations) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "injective inversion cancelled"};
    auto step = newtonStep(uv, gradientScale);
    if (!step) return step.error();
    lastDecrement = step->decrement;
    context.progress(0.5 + 0.5 * double(iterations) / options.maxIterations, "injective inversion: Newton");
    if (step->stale) continue;  // convergence is judged on fresh Hessians only
    if (lastDecrement <= options.tolerance) break;
    // Barrier-limited Newton can crawl with decrements far above the tolerance: stop when the
    // energy itself has stopped moving for two iterations in a row.
    slow = step->decrease < options.energyTolerance ? slow + 1 : 0;
    if (slow >= 2) break;
  }
  uv = system.project(uv);
  r.uv = uv;
  r.minDeterminant = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < F().rows(); ++t) r.minDeterminant = std::min(r.minDeterminant, jacobian(uv, t).determinant());
  if (!uv.allFinite()) return Error{ErrorCode::Internal, "the injective solve produced non-finite positions"};
  if (!(r.minDeterminant > options.minDeterminant * detReference)) {
    return Error{ErrorCode::BadInput, "no flip-free map found: a triangle degenerates (min det " +
                                          std::to_string(r.minDeterminant) + ")"};
  }
  r.energy = system.dataEnergy(uv, targets);
  r.constraintResidual = detail::constraintResidual(system, uv);
  r.report.iterations = iterations;
  r.report.residual = lastDecrement;
  r.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  context.progress(1.0, "injective inversion");
  return r;
}
Result<InjectiveResult> injectiveInversion(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                           const std::vector<Eigen::Matrix2d>& targets,
                                           const FlatConstraints& constraints, const InjectiveOptions& options,
                                           const JobContext& context) {
  InjectiveSolver solver(options);
  if (auto s = solver.analyze(V, F, constraints); !s) return s.error();
  return solver.solve(targets, context);
}

}  // namespace recto::param
