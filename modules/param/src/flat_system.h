// FlatSystem: what the Poisson and locally injective solvers share — per-triangle frames,
// the exact elimination of the hard constraints per flat axis, and the reduced data
// Laplacian Nᵀ L N per axis, factorized once.
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

#include "constraint_elimination.h"
#include "recto/param/flat_constraints.h"
#include "recto/param/triangle_frames.h"
#include "sparse_cholesky.h"

namespace recto::param::detail {

/// Scatters per-triangle dense blocks into a reduced sparse matrix Nᵀ H N (lower triangle)
/// whose pattern is fixed at build time, so each assembly is a linear pass.
class ReducedAssembler {
 public:
  /// axes: 1 (one flat coordinate, local block 3×3) or 2 (u and v, local block 6×6 ordered
  /// u0 u1 u2 v0 v1 v2). basisRows[a]: rows of axis a's null-space basis; offsets[a]: where
  /// axis a's free variables start in the reduced vector. coupled (with two axes, optional):
  /// the triangles whose blocks couple u and v; the others' u–v entries are left out of the
  /// pattern (and ignored by assemble), which keeps the factor of a mostly uncoupled system
  /// near the fill of two scalar ones.
  void build(const Eigen::MatrixX3i& F, int axes, const std::array<const ConstraintElimination*, 2>& elim,
             const std::vector<char>* coupled = nullptr);
  /// blocks: #F local blocks, (3·axes)² values each, column-major.
  void assemble(const std::vector<double>& blocks, SpMat& out) const;
  /// Nᵀ g for a full-space vector g (size axes·#V, axis-major).
  [[nodiscard]] Eigen::VectorXd reduce(const Eigen::VectorXd& g) const;
  /// N y, without the particular part.
  [[nodiscard]] Eigen::VectorXd expandDirection(const Eigen::VectorXd& y) const;
  [[nodiscard]] int reducedSize() const { return size_; }
  [[nodiscard]] const SpMat& pattern() const { return pattern_; }

 private:
  int axes_ = 1, size_ = 0, nv_ = 0;
  std::array<const ConstraintElimination*, 2> elim_{};
  std::array<int, 2> offset_{};
  SpMat pattern_;
  std::vector<int> triStart_;   // per triangle: range in target_/coef_/local_
  std::vector<int> target_;     // index into pattern_'s values
  std::vector<double> coef_;
  std::vector<int> local_;      // index into the triangle's block
};

class FlatSystem {
 public:
  /// The order of fresh analyses (see InjectiveOptions::ordering); before setMesh.
  void setOrdering(FactorOrdering ordering) { chol_ = {SparseCholesky(ordering), SparseCholesky(ordering)}; }
  /// Checks the mesh (disc) and keeps frames; BadInput with the reason.
  Status setMesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
  /// Eliminates the constraints (plus a gauge vertex per axis when nothing pins translation)
  /// and factorizes the reduced Laplacians; reuses the symbolic analysis when the pattern is
  /// unchanged. BadInput for bad points, Conflict-like BadInput for inconsistent constraints.
  Status setConstraints(const FlatConstraints& constraints);
  /// Whether the last setConstraints() kept the previous elimination and factorizations
  /// (the constraint structure was unchanged: only pin positions moved).
  [[nodiscard]] bool structureReused() const { return structureReused_; }
  /// Nᵀ g for axis a (g: #V), (Nᵀ L N)⁻¹ r, and N y (without the particular part).
  [[nodiscard]] Eigen::VectorXd reduce(int axis, const Eigen::VectorXd& g) const {
    return assembler_[std::size_t(axis)].reduce(g);
  }
  [[nodiscard]] Eigen::VectorXd solveReduced(int axis, const Eigen::VectorXd& r) const {
    return chol_[std::size_t(axis)].solve(r);
  }
  [[nodiscard]] Eigen::VectorXd expandDirection(int axis, const Eigen::VectorXd& y) const {
    return assembler_[std::size_t(axis)].expandDirection(y);
  }
  /// The constraint values: pins from the constraints, gauges from `gaugeUv` (#V×2 or empty
  /// for zero). Checks consistency.
  Status setValues(const FlatConstraints& constraints, const Eigen::MatrixX2d& gaugeUv, double tolerance = 1e-9);

  [[nodiscard]] int vertexCount() const { return nv_; }
  [[nodiscard]] const Eigen::MatrixX3i& faces() const { return F_; }
  [[nodiscard]] const TriangleFrames& frames() const { return frames_; }
  [[nodiscard]] const ConstraintElimination& elimination(int axis) const { return elim_[std::size_t(axis)]; }
  [[nodiscard]] const Eigen::VectorXd& values(int axis) const { return d_[std::size_t(axis)]; }
  [[nodiscard]] int gaugeVertex() const { return gaugeVertex_; }

  /// b_a = Σ_t A_t G_tᵀ T_t(a, :), the linear term of the data energy for axis a.
  [[nodiscard]] Eigen::VectorXd linearTerm(const std::vector<Eigen::Matrix2d>& targets, int axis) const;
  /// L x for the data Laplacian (Σ_t A_t G_tᵀ G_t).
  [[nodiscard]] Eigen::VectorXd applyLaplacian(const Eigen::VectorXd& x) const;
  /// Minimiser of the data energy on the constraint set for the current values (#V×2).
  [[nodiscard]] Eigen::MatrixX2d solveLinear(const std::vector<Eigen::Matrix2d>& targets, double* residual) const;
  /// Σ_t A_t ‖J_t − T_t‖²_F.
  [[nodiscard]] double dataEnergy(const Eigen::MatrixX2d& uv, const std::vector<Eigen::Matrix2d>& targets) const;
  /// Snaps uv onto the constraint set exactly (pivot values recomputed from free values).
  [[nodiscard]] Eigen::MatrixX2d project(const Eigen::MatrixX2d& uv) const;
  [[nodiscard]] int analyzeCount() const { return chol_[0].analyzeCount() + chol_[1].analyzeCount(); }

 private:
  /// Symbolic analysis of reduced_[axis]: the last order (over lastFree's variables) adapted
  /// to the new pattern, or a fresh one.
  void analyzeReduced(int axis, const std::vector<int>& lastFree, const std::vector<int>& lastOrder);

  int nv_ = 0;
  Eigen::MatrixX3i F_;
  TriangleFrames frames_;
  SpMat L_;  // full data Laplacian, both triangles
  std::array<ConstraintElimination, 2> elim_;
  std::array<ReducedAssembler, 2> assembler_;
  std::array<SparseCholesky, 2> chol_;
  // Per axis: the factor fill of the last fresh order (chol_'s ordering), and each vertex's
  // degree in the last reduced pattern (0 for a pivot); see analyzeReduced.
  std::array<double, 2> freshFill_{0, 0};
  std::array<std::vector<int>, 2> vertexDegree_;
  std::array<SpMat, 2> reduced_;
  std::array<Eigen::VectorXd, 2> d_;
  std::array<int, 2> gaugeRow_{-1, -1};
  int gaugeVertex_ = 0;
  std::vector<double> laplacianBlocks_;
  // The structure (points, not pin positions) the current elimination was built for.
  FlatConstraints structure_;
  bool hasStructure_ = false, structureReused_ = false;
};

}  // namespace recto::param::detail
