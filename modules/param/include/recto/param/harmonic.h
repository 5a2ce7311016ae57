#pragma once
/// Harmonic interpolation of scalar fields on mesh vertices with Dirichlet values at
/// constrained vertices and caller-supplied edge weights: minimise Σ_e w_e (f_i − f_j)².
/// DESIGN.md interpolates the letter scales α, β this way with restorationEdgeWeights.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/param/solve_report.h"

namespace recto::param {

/// Cotangent weights w_ij = (cot α_ij + cot β_ij)/2 of the edges (#E×2, as in
/// mesh::EdgeTopology::edges). Dimensionless; negative for obtuse configurations.
Eigen::VectorXd cotangentEdgeWeights(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                     const Eigen::MatrixX2i& edges);

/// DESIGN.md's restoration weights w_ij = ((n_i·n_j + 1)/2)^λ with area-weighted unit vertex
/// normals n (so creases, where the normals disagree, decouple the field). In [0, 1].
Eigen::VectorXd restorationEdgeWeights(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                       const Eigen::MatrixX2i& edges, double lambda = 4.0);

/// Options of HarmonicSolver and harmonicField.
struct HarmonicOptions {
  /// Weights at or below this are treated as missing edges (a fully decoupled vertex set
  /// without any constrained vertex is an error).
  double minWeight = 0.0;
  [[nodiscard]] Status Check() const;
};

/// Interpolated values and solve statistics.
struct HarmonicResult {
  Eigen::MatrixXd values;  ///< #V×k: one column per field, constrained rows equal their values
  SolveReport report;
};

/// Harmonic interpolation with the factorize-once split: analyze() fixes the edges and the
/// constrained vertices, factorize() the weights, solve() any number of value sets.
class HarmonicSolver {
 public:
  explicit HarmonicSolver(HarmonicOptions options = {});
  ~HarmonicSolver();
  HarmonicSolver(HarmonicSolver&&) noexcept;
  HarmonicSolver& operator=(HarmonicSolver&&) noexcept;

  /// vertexCount vertices, edges #E×2 (any order, no duplicates), constrained vertex indices
  /// (distinct). BadInput for indices out of range or no constrained vertex.
  Status analyze(int vertexCount, const Eigen::MatrixX2i& edges, const std::vector<int>& constrained);
  /// Numeric factorization for `weights` (#E, finite). Reuses the symbolic analysis when the
  /// set of positive-weight edges is unchanged. BadInput when some connected set of vertices
  /// has no constrained vertex (the field would be undetermined there).
  Status factorize(const Eigen::VectorXd& weights);
  /// values: #constrained×k, row i for constrained[i]. Precondition: factorize() succeeded.
  Result<HarmonicResult> solve(const Eigen::MatrixXd& values) const;
  /// How many symbolic analyses ran so far (tests check reuse).
  [[nodiscard]] int analyzeCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot harmonic interpolation (analyze, factorize, solve).
Result<HarmonicResult> harmonicField(int vertexCount, const Eigen::MatrixX2i& edges, const Eigen::VectorXd& weights,
                                     const std::vector<int>& constrained, const Eigen::MatrixXd& values,
                                     const HarmonicOptions& options = {},
                                     const JobContext& context = JobContext::none());

}  // namespace recto::param
