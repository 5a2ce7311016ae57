#include "sparse_cholesky.h"

#include <Eigen/CholmodSupport>

namespace recto::param::detail {

struct SparseCholesky::Impl {
  Eigen::CholmodDecomposition<SpMat, Eigen::Lower> chol;
  Impl() {
    // Failures come back as Status; CHOLMOD must not print to the user's terminal.
    chol.cholmod().print = 0;
    chol.cholmod().error_handler = nullptr;
    // Meshes give 2D-like fill where the simplicial factorization avoids the BLAS calls (and
    // the BLAS's thread pool) that dominate supernodal factorizations of this size here.
    chol.setMode(Eigen::CholmodSimplicialLLt);
  }
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::analyze(const SpMat& A) {
  RECTO_CHECK(A.rows() == A.cols() && A.isCompressed(), "SparseCholesky needs a square compressed matrix");
  impl_->chol.analyzePattern(A);
  outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
  inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  analyzed_ = true;
  ++analyzeCount_;
}

bool SparseCholesky::samePattern(const SpMat& A) const {
  if (!analyzed_ || !A.isCompressed() || A.outerSize() + 1 != Eigen::Index(outer_.size()) ||
      A.nonZeros() != Eigen::Index(inner_.size())) {
    return false;
  }
  return std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) &&
         std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr());
}

Status SparseCholesky::factorize(const SpMat& A) {
  RECTO_CHECK(analyzed_, "SparseCholesky::factorize before analyze");
  impl_->chol.factorize(A);
  if (impl_->chol.info() != Eigen::Success) {
    return Error{ErrorCode::BadInput, "the linear system is singular or not positive definite"};
  }
  return {};
}

Status SparseCholesky::compute(const SpMat& A) {
  if (!samePattern(A)) analyze(A);
  return factorize(A);
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const { return impl_->chol.solve(b); }
Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& b) const { return impl_->chol.solve(b); }

SpMat lowerTriangle(const SpMat& A) {
  SpMat L = A.triangularView<Eigen::Lower>();
  L.makeCompressed();
  return L;
}

}  // namespace recto::param::detail
