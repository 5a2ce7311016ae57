#pragma once
// SparseCholesky: CHOLMOD (through Eigen's CholmodSupport) with the analyse-once /
// refactor-many split. Only the lower triangle of the matrix is read. Real symmetric systems
// (SparseCholesky) and complex Hermitian ones (ComplexSparseCholesky: conformal maps and
// direction fields, whose energies are |Σ c_k z_k|² in complex unknowns z = u + i v). Large
// systems are factorized as two domains side by side (two_domain_cholesky.h).
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "recto/core/result.h"
#include "recto/param/factor_ordering.h"

namespace recto::param::detail {

using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using SpMatC = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;

template <typename Scalar>
class BasicSparseCholesky {
 public:
  using Matrix = Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using DenseMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  explicit BasicSparseCholesky(FactorOrdering ordering = FactorOrdering::MinimumDegree);
  ~BasicSparseCholesky();
  BasicSparseCholesky(BasicSparseCholesky&&) noexcept;
  BasicSparseCholesky& operator=(BasicSparseCholesky&&) noexcept;

  /// Symbolic analysis (fill-reducing ordering, elimination tree) of A's pattern.
  void analyze(const Matrix& A);
  /// Symbolic analysis of A's pattern with a given fill-reducing order (order[k]: the unknown
  /// eliminated k-th), skipping the ordering step: for a pattern that changed a little, the
  /// last order (ordering()) adapted to it is cheaper than a new one.
  void analyze(const Matrix& A, std::vector<int> order);
  /// The fill-reducing order of the last analysis (empty before one).
  [[nodiscard]] std::vector<int> ordering() const;
  /// Nonzeros of the factor of the last analysis.
  [[nodiscard]] double factorNonZeros() const;
  /// Numeric factorization; A must have the analysed pattern. BadInput when A is not
  /// positive definite (a singular or indefinite system).
  Status factorize(const Matrix& A);
  /// analyze() when A's pattern differs from the analysed one, then factorize().
  Status compute(const Matrix& A);
  [[nodiscard]] bool analyzed() const { return analyzed_; }
  /// Whether A has exactly the analysed pattern.
  [[nodiscard]] bool samePattern(const Matrix& A) const;
  /// How many times the symbolic analysis ran (for tests of pattern reuse).
  [[nodiscard]] int analyzeCount() const { return analyzeCount_; }

  [[nodiscard]] Vector solve(const Vector& b) const;
  [[nodiscard]] DenseMatrix solve(const DenseMatrix& b) const;

 private:
  /// Mode by size, `analysis` (one CHOLMOD analysis), then the pattern kept for samePattern.
  template <typename Analysis>
  void analyzeWith(const Matrix& A, Analysis&& analysis);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<int> outer_, inner_;
  bool analyzed_ = false;
  int analyzeCount_ = 0;
};

using SparseCholesky = BasicSparseCholesky<double>;
using ComplexSparseCholesky = BasicSparseCholesky<std::complex<double>>;

extern template class BasicSparseCholesky<double>;
extern template class BasicSparseCholesky<std::complex<double>>;

/// Lower triangle (row ≥ column) of a symmetric matrix.
SpMat lowerTriangle(const SpMat& A);

}  // namespace recto::param::detail
