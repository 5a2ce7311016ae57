#pragma once
// Exact elimination of sparse linear equalities C x = d (few rows, short rows) by sparse
// Gauss–Jordan with partial pivoting: x = N y + P(d), where y are the free variables. The
// map d → pivot values is stored, so new right-hand sides need no new elimination.
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "recto/core/result.h"
#include "recto/param/flat_constraints.h"

namespace recto::param::detail {

struct SparseRow {
  std::vector<std::pair<int, double>> terms;  // (variable, coefficient)
};

class ConstraintElimination {
 public:
  /// Eliminates `rows` over `n` variables. Redundant rows are kept to check each rhs later.
  void build(int n, const std::vector<SparseRow>& rows);

  [[nodiscard]] int variables() const { return n_; }
  [[nodiscard]] int freeCount() const { return int(freeVars_.size()); }
  [[nodiscard]] int rowCount() const { return rowCount_; }
  /// n × freeCount basis of the null space of C (identity on free variables).
  [[nodiscard]] const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& basis() const { return N_; }
  /// Free index → variable.
  [[nodiscard]] const std::vector<int>& freeVariables() const { return freeVars_; }
  /// Variable → free index, or −1 for a pivot.
  [[nodiscard]] const std::vector<int>& freeIndices() const { return freeIndex_; }
  /// Rows of N as (free index, coefficient) lists, for fast assembly.
  [[nodiscard]] const std::vector<std::vector<std::pair<int, double>>>& basisRows() const { return nRows_; }

  /// Conflict when the rows are inconsistent for `d` (a redundant row with nonzero rhs).
  [[nodiscard]] Status consistent(const Eigen::VectorXd& d, double tolerance) const;
  /// x with the free variables `y` and the constraints met exactly for `d`.
  [[nodiscard]] Eigen::VectorXd expand(const Eigen::VectorXd& y, const Eigen::VectorXd& d) const;
  /// The free variables of x.
  [[nodiscard]] Eigen::VectorXd restrictToFree(const Eigen::VectorXd& x) const;
  /// x with zero free variables meeting the constraints for `d` (a particular solution).
  [[nodiscard]] Eigen::VectorXd particular(const Eigen::VectorXd& d) const;
  /// C x, the original rows applied to x.
  [[nodiscard]] Eigen::VectorXd apply(const Eigen::VectorXd& x) const;

 private:
  int n_ = 0, rowCount_ = 0;
  std::vector<SparseRow> original_;
  std::vector<int> freeVars_;                 // free index → variable
  std::vector<int> freeIndex_;                // variable → free index or -1
  std::vector<int> pivotVars_;                // pivot variables
  std::vector<std::vector<std::pair<int, double>>> pivotRhs_;  // pivot → combination of original rows
  std::vector<std::vector<std::pair<int, double>>> redundant_; // combinations that must vanish
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> N_;
  std::vector<std::vector<std::pair<int, double>>> nRows_;
};

/// Which flat coordinate a set of rows constrains.
enum class FlatAxis { U = 0, V = 1 };

/// Rows over vertex values of one coordinate from `constraints`: sameU/sameV chains (point i
/// minus point 0 = 0, rhs 0) and pins (rhs = the pinned coordinate). `rhs` gets the values.
/// BadInput for a face index out of range, non-finite or non-normalised barycentrics, sets
/// with fewer than two points.
Status constraintRows(const FlatConstraints& constraints, const Eigen::MatrixX3i& F, FlatAxis axis,
                      std::vector<SparseRow>& rows, std::vector<double>& rhs);

}  // namespace recto::param::detail
