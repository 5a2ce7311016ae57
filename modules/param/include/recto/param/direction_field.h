#pragma once
/// Smooth tangent direction fields on faces interpolating direction constraints on some faces:
/// the constrained smoothest field of Knöppel, Crane, Pinkall, Schröder 2013 ("Globally optimal
/// direction fields") in the complex representation, with the discrete Levi-Civita connection
/// between neighbouring faces (rotation carrying the shared edge of one face's frame onto the
/// other's). The text orientation field γ of DESIGN.md's restoration is one such field.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/param/factor_ordering.h"
#include "recto/param/solve_report.h"

namespace recto::param {

/// Options of DirectionFieldSolver and directionField.
struct DirectionFieldOptions {
  /// Rotational symmetry n: 1 for directions (text flows left to right), 2 for lines
  /// (a direction and its opposite are the same), 4 for crosses.
  int symmetry = 1;
  /// NestedDissection for a solver whose constrained faces change often (an editor).
  FactorOrdering ordering = FactorOrdering::MinimumDegree;
  /// ℓ in the smoothness energy Σ_e w_e |z_g − r_e z_f|² + ℓ² ‖M⁻¹ᐟ² L z‖² (L: the first
  /// term's connection Laplacian, M: the face areas), in V's units. 0 (default): the first
  /// term alone, the smoothest field of Knöppel et al., which levels off away from its
  /// constraints. ℓ > 0 also penalises the field's change of turning (a tension spline), so
  /// over about ℓ beyond its constraints it keeps turning as it turned at them; faces two rings
  /// apart then couple (a denser system).
  double continuationLength = 0.0;
  [[nodiscard]] Status Check() const;
};

/// The field and solve statistics.
struct DirectionFieldResult {
  Eigen::MatrixX3d directions;  ///< #F×3 unit tangent vectors in V's frame (one representative for n > 1)
  Eigen::VectorXd magnitude;    ///< #F |z| of the smoothest complex field before normalising (≈0 near singularities)
  SolveReport report;
};

/// Checks the mesh and analyses the system's pattern once per mesh (setMesh), factorizes once
/// per constrained-face set (setConstrainedFaces: numeric work only, so an editor's new line
/// costs one refactorization), and solves for any constrained directions.
class DirectionFieldSolver {
 public:
  explicit DirectionFieldSolver(DirectionFieldOptions options = {});
  ~DirectionFieldSolver();
  DirectionFieldSolver(DirectionFieldSolver&&) noexcept;
  DirectionFieldSolver& operator=(DirectionFieldSolver&&) noexcept;

  /// V #V×3, F #F×3 with manifold edges. BadInput for degenerate faces or non-manifold edges.
  Status setMesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
  /// Distinct face indices, at least one per connected piece of the mesh. BadInput for bad
  /// indices or a piece without constraint.
  Status setConstrainedFaces(const std::vector<int>& constrainedFaces);
  /// setMesh + setConstrainedFaces.
  Status analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::vector<int>& constrainedFaces);
  /// directions: #constrained×3 vectors (projected onto their face's plane; need not be unit).
  Result<DirectionFieldResult> solve(const Eigen::MatrixX3d& directions) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot analyze + solve.
Result<DirectionFieldResult> directionField(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                            const std::vector<int>& constrainedFaces,
                                            const Eigen::MatrixX3d& directions,
                                            const DirectionFieldOptions& options = {},
                                            const JobContext& context = JobContext::none());

}  // namespace recto::param
