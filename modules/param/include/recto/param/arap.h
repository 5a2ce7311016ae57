#pragma once
/// As-rigid-as-possible flattening by local/global iterations (Liu, Zhang, Xu, Gotsman,
/// Gortler 2008, "A local/global approach to mesh parameterization"), started from LSCM.
#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/param/solve_report.h"

namespace recto::param {

/// Options of arap().
struct ArapOptions {
  int iterations = 20;          ///< local/global rounds at most
  double tolerance = 1e-6;      ///< stop when the relative energy change is below this
  [[nodiscard]] Status Check() const;
};

/// The flat map and its ARAP energy Σ_t A_t ‖J_t − R_t‖²_F.
struct ArapResult {
  Eigen::MatrixX2d uv;  ///< #V×2 in V's unit
  double energy = 0;
  SolveReport report;   ///< residual: last relative energy change
};

/// ARAP flattening of a disc (V #V×3, F #F×3). The global step's matrix (cotangent Laplacian,
/// one vertex held) is factorized once. BadInput as lscm().
Result<ArapResult> arap(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const ArapOptions& options = {},
                        const JobContext& context = JobContext::none());

/// ARAP flattening with every iterate locally injective: the same local step, but each global
/// step is InjectiveSolver's barrier-protected solve warm-started from the previous map, so
/// no triangle ever folds (where plain ARAP may fold thin or strongly curved regions).
Result<ArapResult> injectiveArap(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const ArapOptions& options = {},
                                 const JobContext& context = JobContext::none());

/// The rotation closest to J in the Frobenius norm (det +1), ARAP's local step.
Eigen::Matrix2d closestRotation(const Eigen::Matrix2d& J);

}  // namespace recto::param
