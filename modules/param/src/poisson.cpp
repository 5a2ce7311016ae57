#include "recto/param/poisson.h"

#include <chrono>
#include <cmath>

#include "flat_system.h"

namespace recto::param {

Status PoissonOptions::Check() const {
  if (!(conflictTolerance > 0)) return Error{ErrorCode::BadInput, "conflictTolerance must be positive"};
  return {};
}

int countFlipped(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv) {
  int flipped = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector2d a = uv.row(F(t, 0)), b = uv.row(F(t, 1)), c = uv.row(F(t, 2));
    const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (!(det > 0)) ++flipped;
  }
  return flipped;
}

namespace detail {

Status checkTargets(const std::vector<Eigen::Matrix2d>& targets, Eigen::Index faces) {
  if (Eigen::Index(targets.size()) != faces) {
    return Error{ErrorCode::BadInput, "one target Jacobian per triangle is needed (" + std::to_string(targets.size()) +
                                          " for " + std::to_string(faces) + " triangles)"};
  }
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (!targets[t].allFinite()) return Error{ErrorCode::BadInput, "the target of triangle " + std::to_string(t) + " is not finite"};
  }
  return {};
}

double constraintResidual(const FlatSystem& system, const Eigen::MatrixX2d& uv) {
  double r = 0;
  for (int a = 0; a < 2; ++a) {
    const Eigen::VectorXd c = system.elimination(a).apply(uv.col(a)) - system.values(a);
    if (c.size() > 0) r = std::max(r, c.cwiseAbs().maxCoeff());
  }
  return r;
}

}  // namespace detail

struct PoissonSolver::Impl {
  PoissonOptions options;
  detail::FlatSystem system;
  bool ready = false;
};

PoissonSolver::PoissonSolver(PoissonOptions options) : impl_(std::make_unique<Impl>()) { impl_->options = options; }
PoissonSolver::~PoissonSolver() = default;
PoissonSolver::PoissonSolver(PoissonSolver&&) noexcept = default;
PoissonSolver& PoissonSolver::operator=(PoissonSolver&&) noexcept = default;

Status PoissonSolver::analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const FlatConstraints& constraints) {
  impl_->ready = false;
  if (auto s = impl_->options.Check(); !s) return s;
  if (auto s = impl_->system.setMesh(V, F); !s) return s;
  if (auto s = impl_->system.setConstraints(constraints); !s) return s;
  impl_->ready = true;
  return {};
}

Result<PoissonResult> PoissonSolver::solve(const std::vector<Eigen::Matrix2d>& targets, const FlatConstraints& constraints,
                                           const JobContext& context) {
  RECTO_CHECK(impl_->ready, "PoissonSolver::solve before a successful analyze");
  detail::FlatSystem& system = impl_->system;
  if (auto s = detail::checkTargets(targets, system.faces().rows()); !s) return s.error();
  const auto start = std::chrono::steady_clock::now();
  if (auto s = system.setValues(constraints, {}, impl_->options.conflictTolerance); !s) return s.error();
  context.progress(0.0, "Poisson inversion");
  PoissonResult r;
  r.uv = system.solveLinear(targets, &r.report.residual);
  if (!r.uv.allFinite()) return Error{ErrorCode::Internal, "the Poisson solve produced non-finite positions"};
  r.energy = system.dataEnergy(r.uv, targets);
  r.constraintResidual = detail::constraintResidual(system, r.uv);
  r.flipped = countFlipped(system.faces(), r.uv);
  r.report.iterations = 1;
  r.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  context.progress(1.0, "Poisson inversion");
  return r;
}

Result<PoissonResult> poissonInversion(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                       const std::vector<Eigen::Matrix2d>& targets,
                                       const FlatConstraints& constraints, const PoissonOptions& options,
                                       const JobContext& context) {
  PoissonSolver solver(options);
  if (auto s = solver.analyze(V, F, constraints); !s) return s.error();
  return solver.solve(targets, constraints, context);
}

}  // namespace recto::param
