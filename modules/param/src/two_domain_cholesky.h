#pragma once
// TwoDomainCholesky: a sparse positive definite system split by a separator S of its graph into
// two domains that share no entry (one level of nested dissection). Each domain with S, ordered
// last, is factorized by CHOLMOD on a thread of its own; the trailing S×S blocks of the two
// factors give S's Schur complement, which is factorized densely. On a two-core machine this
// halves the numeric factorization of a mesh system, and the split fills less than AMD of the
// whole (a 50k-face direction field: factor 915k → 862k nonzeros, 67 → 36 ms).
#include <array>
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "recto/core/result.h"

namespace recto::param::detail {

template <typename Scalar>
class TwoDomainCholesky {
 public:
  using Matrix = Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>;
  using DenseMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// Splits the unknowns of A (lower triangle of a Hermitian matrix, compressed) at the narrowest
  /// level set of a breadth-first search near the middle, with the unknowns of many neighbours
  /// (constraint hubs) in the separator too, and analyses both domains. Null when A's graph has
  /// no balanced separator that is small enough to pay for its dense Schur complement.
  [[nodiscard]] static std::unique_ptr<TwoDomainCholesky> analyze(const Matrix& A);
  ~TwoDomainCholesky();

  /// Numeric factorization of A, which has the analysed pattern. BadInput when A is not positive definite.
  Status factorize(const Matrix& A);
  /// A⁻¹ b for every column of b.
  [[nodiscard]] DenseMatrix solve(const DenseMatrix& b) const;
  /// The elimination order: the first domain's, the second's, then the separator.
  [[nodiscard]] std::vector<int> order() const;
  /// Nonzeros of both domains' factors, the shared separator block counted once.
  [[nodiscard]] double factorNonZeros() const;
  /// Unknowns in the separator.
  [[nodiscard]] int separatorSize() const { return int(separator_.size()); }

 private:
  struct Domain;
  TwoDomainCholesky();

  std::array<std::unique_ptr<Domain>, 2> domains_;
  std::vector<int> separator_;  // unknowns, in their order in both domains' factors
  struct SeparatorEntry {
    int row, col, source;  // row ≥ col in the separator's order; source: index into A's values
  };
  std::vector<SeparatorEntry> separatorEntries_;
  Eigen::LLT<DenseMatrix> schur_;
};

extern template class TwoDomainCholesky<double>;
extern template class TwoDomainCholesky<std::complex<double>>;

}  // namespace recto::param::detail
