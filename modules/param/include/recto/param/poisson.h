#pragma once
/// Constrained Poisson inversion: flat positions (u, v) per vertex minimising
/// Σ_t A_t ‖∇(u,v)(t) − T_t‖²_F under hard linear equalities (points sharing v, points sharing
/// u, pinned points). T_t is a 2×2 target Jacobian in triangle t's frame (triangle_frames.h);
/// DESIGN.md's restoration uses T_t = J_f⁻¹(t). The map may fold where the targets disagree;
/// injective.h solves the same problem with det ∇(u,v) > 0 guaranteed.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/param/flat_constraints.h"
#include "recto/param/solve_report.h"

namespace recto::param {

/// Options of PoissonSolver.
struct PoissonOptions {
  /// Relative tolerance below which a redundant constraint's residual counts as consistent.
  double conflictTolerance = 1e-9;
  [[nodiscard]] Status Check() const;
};

/// A flat map from the Poisson inversion.
struct PoissonResult {
  Eigen::MatrixX2d uv;        ///< #V×2 in the unit of the targets × V's unit (mm for mm meshes and J⁻¹ targets)
  double energy = 0;          ///< Σ_t A_t ‖J_t − T_t‖²_F at uv
  double constraintResidual = 0;  ///< max |C x − d| over all constraint rows (exactness check)
  int flipped = 0;            ///< triangles with det J_t ≤ 0 (the linear solve does not prevent folds)
  SolveReport report;
};

/// analyze() once per mesh and constraint set (elimination + factorization), solve() for any
/// targets and pin positions with the same constraint structure.
class PoissonSolver {
 public:
  explicit PoissonSolver(PoissonOptions options = {});
  ~PoissonSolver();
  PoissonSolver(PoissonSolver&&) noexcept;
  PoissonSolver& operator=(PoissonSolver&&) noexcept;

  /// V #V×3, F #F×3 (a disc). Without pins, translation is fixed by holding vertex F(0,0) at
  /// the origin. BadInput for degenerate or non-disc meshes, invalid points, conflicting constraints.
  Status analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const FlatConstraints& constraints);
  /// targets: #F 2×2 matrices. `constraints` must have the analysed structure (same points);
  /// pin positions may differ. BadInput for wrong sizes, non-finite targets, conflicts.
  Result<PoissonResult> solve(const std::vector<Eigen::Matrix2d>& targets, const FlatConstraints& constraints,
                              const JobContext& context = JobContext::none());

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot analyze + solve.
Result<PoissonResult> poissonInversion(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                       const std::vector<Eigen::Matrix2d>& targets,
                                       const FlatConstraints& constraints, const PoissonOptions& options = {},
                                       const JobContext& context = JobContext::none());

/// Counts triangles of `uv` with det J_t ≤ 0 in the orientation of F (a folded or
/// degenerate flat triangle).
int countFlipped(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv);

}  // namespace recto::param
