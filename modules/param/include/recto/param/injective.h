#pragma once
/// Locally injective Poisson inversion: minimise Σ_t A_t ‖∇(u,v)(t) − T_t‖²_F under the hard
/// constraints of flat_constraints.h with det ∇(u,v)(t) > 0 for every triangle. The energy gets
/// the finite-support barrier of Schüller, Kavan, Panozzo, Sorkine-Hornung 2013 ("Locally
/// injective mappings"), active only where det J_t falls below a fraction of the target's
/// |det T_t|, so flip-free linear solutions are returned unchanged; it is minimised by
/// projected Newton (per-triangle Hessians clamped to positive semidefinite, Teran et al.)
/// with the flip-preventing line search of Smith & Schaefer 2015 (largest step before any
/// det J_t reaches zero, from the per-triangle quadratic in the step length), inside the
/// null space of the constraints. The start is flip-free and on the hard constraints: the
/// linear solution when it does not fold, else (warm) the previous solution moved onto the new
/// constraints, else the linear solve with the unattainable targets zeroed; only when those
/// fold too is a Tutte embedding walked onto the constraints by sub-steps.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/param/factor_ordering.h"
#include "recto/param/flat_constraints.h"
#include "recto/param/solve_report.h"

namespace recto::param {

/// Options of InjectiveSolver.
struct InjectiveOptions {
  /// The barrier acts where det J_t < barrierThreshold · s_t, s_t = max(|det T_t|, 0.01 · median |det T|).
  double barrierThreshold = 0.1;
  double barrierWeight = 1.0;       ///< barrier energy scale relative to the data term
  /// Newton iterations once the start meets the hard constraints, counting the steps that
  /// reuse an earlier iteration's factorization (the walk onto the constraints has its own
  /// budget, maxSubsteps · newtonPerSubstep).
  int maxIterations = 200;
  double tolerance = 1e-9;          ///< stop when the Newton decrement < tolerance · energy
  /// Also stop when two Newton iterations in a row lower the energy by less than this
  /// fraction (barrier-limited steps that no longer change the map).
  double energyTolerance = 1e-7;
  int maxSubsteps = 100;            ///< steps towards the hard constraints before giving up
  int newtonPerSubstep = 3;         ///< Newton iterations between constraint steps
  /// Rounds of growing the zeroed-target region for the cold start (see InjectiveStart).
  int zeroedTargetRounds = 8;
  /// The result is rejected as degenerate when some det J_t ≤ minDeterminant · median |det T|.
  double minDeterminant = 1e-10;
  /// The order of the constrained systems' factorizations. An edit that adds a line reuses
  /// the last order adapted to the new pattern (a fresh one only when that fills too much),
  /// so an editor gains from nested dissection's lower fill without paying its analysis per
  /// edit; one-shot solves keep minimum degree's cheap analysis.
  FactorOrdering ordering = FactorOrdering::MinimumDegree;
  [[nodiscard]] Status Check() const;
};

/// Where a solve started.
enum class InjectiveStart {
  LinearSolution,  ///< the linear (Poisson) solution was flip-free (cold or warm)
  Tutte,           ///< a Tutte embedding walked onto the hard constraints
  Given,           ///< the warm start, projected or walked onto the new hard constraints
  /// The linear solve with zero targets where no orientation-preserving map can follow them
  /// (reflected or near-zero det T_t) and where the linear solve folds, plus a ring: that
  /// region is filled harmonically, the rest keeps its targets and the constraints hold.
  ZeroedTargets,
};

/// A flip-free flat map.
struct InjectiveResult {
  Eigen::MatrixX2d uv;            ///< #V×2 flat positions
  double energy = 0;              ///< data energy Σ_t A_t ‖J_t − T_t‖²_F (barrier excluded)
  double linearEnergy = 0;        ///< the same energy of the unconstrained-by-injectivity linear solution
  int linearFlipped = 0;          ///< triangles the linear solution folds
  double minDeterminant = 0;      ///< min_t det J_t (> 0)
  double constraintResidual = 0;  ///< max |C x − d| over all hard constraint rows
  int substeps = 0;               ///< constraint sub-steps taken
  InjectiveStart start = InjectiveStart::LinearSolution;
  SolveReport report;             ///< residual: final relative Newton decrement
};

/// analyze() per mesh, setConstraints() per constraint set (reusing the symbolic analysis
/// when the pattern is unchanged), solve() cold or solveFrom() warm.
class InjectiveSolver {
 public:
  explicit InjectiveSolver(InjectiveOptions options = {});
  ~InjectiveSolver();
  InjectiveSolver(InjectiveSolver&&) noexcept;
  InjectiveSolver& operator=(InjectiveSolver&&) noexcept;

  /// V #V×3, F #F×3 (a disc), constraints. BadInput for degenerate or non-disc meshes,
  /// invalid points or conflicting constraints.
  Status analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const FlatConstraints& constraints);
  /// New constraints on the analysed mesh (an editor's edit).
  Status setConstraints(const FlatConstraints& constraints);
  /// Cold start: from the linear solution when it is flip-free, else from the zeroed-target
  /// linear solve, else from a Tutte embedding of the disc onto a circle (InjectiveStart).
  /// targets: #F 2×2 in the triangles' frames.
  Result<InjectiveResult> solve(const std::vector<Eigen::Matrix2d>& targets, const JobContext& context = JobContext::none());
  /// Warm start from a flip-free map (#V×2), e.g. the previous solution before an edit. A
  /// flip-free linear solution of the new constraints is taken instead (it minimises the data
  /// term there); otherwise `start` is projected (or walked) onto the new constraints, falling
  /// back to the cold starts when that fails. Results do not depend on earlier solves or
  /// setConstraints() calls, only on the current constraints, targets and `start`.
  /// BadInput when `start` folds a triangle.
  Result<InjectiveResult> solveFrom(const Eigen::MatrixX2d& start, const std::vector<Eigen::Matrix2d>& targets,
                                    const JobContext& context = JobContext::none());
  /// Symbolic analyses run so far (tests check reuse).
  [[nodiscard]] int analyzeCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot analyze + cold solve.
Result<InjectiveResult> injectiveInversion(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                           const std::vector<Eigen::Matrix2d>& targets,
                                           const FlatConstraints& constraints, const InjectiveOptions& options = {},
                                           const JobContext& context = JobContext::none());

/// Tutte embedding (uniform weights) of a disc onto a circle of the given radius, boundary
/// by arc length, counter-clockwise: injective by Tutte's theorem. #V×2.
Result<Eigen::MatrixX2d> tutteEmbedding(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, double radius);

}  // namespace recto::param
