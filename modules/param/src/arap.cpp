#include "recto/param/arap.h"

#include <Eigen/SVD>

#include <chrono>
#include <cmath>
#include <limits>

#include "recto/param/lscm.h"
#include "recto/param/injective.h"
#include "recto/param/poisson.h"
#include "recto/param/triangle_frames.h"

namespace recto::param {

Status ArapOptions::Check() const {
  if (iterations < 0) return Error{ErrorCode::BadInput, "ARAP iterations must be ≥ 0"};
  if (!(tolerance >= 0)) return Error{ErrorCode::BadInput, "ARAP tolerance must be ≥ 0"};
  return {};
}

Eigen::Matrix2d closestRotation(const Eigen::Matrix2d& J) {
  // For 2×2, the closest rotation has angle atan2(J10 − J01, J00 + J11).
  const double angle = std::atan2(J(1, 0) - J(0, 1), J(0, 0) + J(1, 1));
  Eigen::Matrix2d R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}

Result<ArapResult> arap(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const ArapOptions& options,
                        const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  const auto start = std::chrono::steady_clock::now();
  auto init = lscm(V, F, {}, context);
  if (!init) return init.error();
  context.progress(0.1, "ARAP");
  const TriangleFrames frames = triangleFrames(V, F);
  PoissonSolver global;
  FlatConstraints none;
  if (auto s = global.analyze(V, F, none); !s) return s.error();
  ArapResult r;
  r.uv = init->uv;
  const Eigen::RowVector2d anchor = r.uv.row(F(0, 0));
  std::vector<Eigen::Matrix2d> rotations(std::size_t(F.rows()));
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < options.iterations; ++it) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "ARAP cancelled"};
    const auto J = mapJacobians(frames, F, r.uv);
    double e = 0;
    for (std::size_t t = 0; t < J.size(); ++t) {
      rotations[t] = closestRotation(J[t]);
      e += frames.area(Eigen::Index(t)) * (J[t] - rotations[t]).squaredNorm();
    }
    r.energy = e;
    r.report.iterations = it;
    if (std::isfinite(previous) && std::abs(previous - e) <= options.tolerance * std::max(previous, 1e-300)) {
      r.report.residual = std::abs(previous - e) / std::max(previous, 1e-300);
      break;
    }
    if (std::isfinite(previous)) r.report.residual = std::abs(previous - e) / std::max(previous, 1e-300);
    previous = e;
    auto solved = global.solve(rotations, none);
    if (!solved) return solved.error();
    r.uv = solved->uv.rowwise() + anchor;
    context.progress(0.1 + 0.9 * double(it + 1) / std::max(options.iterations, 1), "ARAP");
  }
  const auto J = mapJacobians(frames, F, r.uv);
  r.energy = 0;
  for (std::size_t t = 0; t < J.size(); ++t) {
    r.energy += frames.area(Eigen::Index(t)) * (J[t] - closestRotation(J[t])).squaredNorm();
  }
  r.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

Result<ArapResult> injectiveArap(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const ArapOptions& options,
                                 const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  const auto start = std::chrono::steady_clock::now();
  auto init = lscm(V, F, {}, context);
  if (!init) return init.error();
  const TriangleFrames frames = triangleFrames(V, F);
  InjectiveSolver solver;
  if (auto s = solver.analyze(V, F, {}); !s) return s.error();
  ArapResult r;
  r.uv = init->uv;
  std::vector<Eigen::Matrix2d> rotations(std::size_t(F.rows()));
  double previous = std::numeric_limits<double>::infinity();
  bool first = true;
  for (int it = 0; it <= options.iterations; ++it) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "ARAP cancelled"};
    const auto J = mapJacobians(frames, F, r.uv);
    double e = 0;
    for (std::size_t t = 0; t < J.size(); ++t) {
      rotations[t] = closestRotation(J[t]);
      e += frames.area(Eigen::Index(t)) * (J[t] - rotations[t]).squaredNorm();
    }
    r.energy = e;
    r.report.iterations = it;
    if (std::isfinite(previous)) r.report.residual = std::abs(previous - e) / std::max(previous, 1e-300);
    if (it == options.iterations || (std::isfinite(previous) && r.report.residual <= options.tolerance)) break;
    previous = e;
    // LSCM can fold a few triangles on hard inputs; then the first solve starts cold.
    const bool flipFree = countFlipped(F, r.uv) == 0;
    auto solved = first && !flipFree ? solver.solve(rotations, context) : solver.solveFrom(r.uv, rotations, context);
    if (!solved) return solved.error();
    first = false;
    r.uv = solved->uv;
    context.progress(double(it + 1) / std::max(options.iterations, 1), "injective ARAP");
  }
  r.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace recto::param
