#pragma once
// SparseCholesky: CHOLMOD (through Eigen's CholmodSupport) with the analyse-once /
// refactor-many split. Only the lower triangle of the matrix is read.
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "recto/core/result.h"

namespace recto::param::detail {

using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  /// Symbolic analysis (fill-reducing ordering, elimination tree) of A's pattern.
  void analyze(const SpMat& A);
  /// Numeric factorization; A must have the analysed pattern. BadInput when A is not
  /// positive definite (a singular or indefinite system).
  Status factorize(const SpMat& A);
  /// analyze() when A's pattern differs from the analysed one, then factorize().
  Status compute(const SpMat& A);
  [[nodiscard]] bool analyzed() const { return analyzed_; }
  /// Whether A has exactly the analysed pattern.
  [[nodiscard]] bool samePattern(const SpMat& A) const;
  /// How many times the symbolic analysis ran (for tests of pattern reuse).
  [[nodiscard]] int analyzeCount() const { return analyzeCount_; }

  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  [[nodiscard]] Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<int> outer_, inner_;
  bool analyzed_ = false;
  int analyzeCount_ = 0;
};

/// Lower triangle (row ≥ column) of a symmetric matrix.
SpMat lowerTriangle(const SpMat& A);

}  // namespace recto::param::detail
