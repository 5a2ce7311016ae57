#include "sparse_cholesky.h"

#include <algorithm>
#include <cstdlib>
#include <mutex>

#include <SuiteSparse_config.h>
#include <sys/mman.h>

#include "cholmod_decomposition.h"
#include "two_domain_cholesky.h"

namespace recto::param::detail {

// From this many unknowns a system is split in two domains factorized side by side
// (two_domain_cholesky.h); below it the threads and the dense separator do not pay.
constexpr Eigen::Index kSplitFrom = 12000;

// CHOLMOD's large blocks in transparent huge pages. The factor of a 500k-triangle system is
// ~160 MB of fresh memory per factorization; in 4 kB pages each first touch is a page fault,
// and on this project's VMs the faults took a fifth of LSCM's time (bench_param, 500k: 3.3 →
// 2.6 s with huge pages). Blocks from kHugeBlockBytes up are aligned to a huge page and marked
// MADV_HUGEPAGE (Linux's default THP mode honours only marked memory); free() releases them as
// usual. Smaller blocks stay with malloc: they are reused from the heap (memory_tuning.h).
constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;
constexpr std::size_t kHugeBlockBytes = std::size_t(8) << 20;

void* allocateFactorMemory(std::size_t bytes) {
  if (bytes < kHugeBlockBytes) return std::malloc(bytes);
  void* p = nullptr;
  if (posix_memalign(&p, kHugePageBytes, bytes) != 0) return nullptr;
#ifdef MADV_HUGEPAGE
  // Advice only: where THP is off the block is an ordinary one.
  (void)madvise(p, bytes / kHugePageBytes * kHugePageBytes, MADV_HUGEPAGE);
#endif
  return p;
}

void useHugePagesForFactors() {
  static std::once_flag once;
  std::call_once(once, [] { SuiteSparse_config.malloc_func = allocateFactorMemory; });
}

template <typename Scalar>
struct BasicSparseCholesky<Scalar>::Impl {
  CholmodDecomposition<Matrix> chol;
  // Set when the last analysis split the system in two domains (two_domain_cholesky.h).
  std::unique_ptr<TwoDomainCholesky<Scalar>> split;
  explicit Impl(FactorOrdering ordering) {
    useHugePagesForFactors();
    // Meshes give 2D-like fill where, up to kSupernodalAbove unknowns, the simplicial
    // factorization avoids the BLAS calls (and the BLAS's thread pool) that dominate
    // supernodal factorizations of that size: the complex LSCM system of a 50k-triangle sheet
    // factorizes in about half the time simplicially. AMD by default: nested dissection saves a
    // third of the numeric work but costs about seven times AMD's analysis, which one-shot
    // solves pay (factor_ordering.h).
    chol.setMode(Eigen::CholmodSimplicialLLt);
    if (ordering == FactorOrdering::NestedDissection) {
      chol.cholmod().nmethods = 1;
      chol.cholmod().method[0].ordering = CHOLMOD_METIS;
    }
  }
};

template <typename Scalar>
BasicSparseCholesky<Scalar>::BasicSparseCholesky(FactorOrdering ordering) : impl_(std::make_unique<Impl>(ordering)) {}
template <typename Scalar>
BasicSparseCholesky<Scalar>::~BasicSparseCholesky() = default;
template <typename Scalar>
BasicSparseCholesky<Scalar>::BasicSparseCholesky(BasicSparseCholesky&&) noexcept = default;
template <typename Scalar>
BasicSparseCholesky<Scalar>& BasicSparseCholesky<Scalar>::operator=(BasicSparseCholesky&&) noexcept = default;

template <typename Scalar>
void BasicSparseCholesky<Scalar>::analyze(const Matrix& A) {
  analyzeWith(A, [&] {
    if (A.rows() >= kSplitFrom) impl_->split = TwoDomainCholesky<Scalar>::analyze(A);
    if (!impl_->split) impl_->chol.analyzePattern(A);
  });
}

template <typename Scalar>
void BasicSparseCholesky<Scalar>::analyze(const Matrix& A, std::vector<int> order) {
  RECTO_CHECK(Eigen::Index(order.size()) == A.rows(), "SparseCholesky::analyze: the order must list every unknown");
  analyzeWith(A, [&] {
    impl_->chol.analyzePatternInOrder(A, order);
    RECTO_CHECK(impl_->chol.info() == Eigen::Success, "SparseCholesky::analyze: the order is not a permutation");
  });
}

template <typename Scalar>
template <typename Analysis>
void BasicSparseCholesky<Scalar>::analyzeWith(const Matrix& A, Analysis&& analysis) {
  RECTO_CHECK(A.rows() == A.cols() && A.isCompressed(), "SparseCholesky needs a square compressed matrix");
  impl_->split.reset();
  impl_->chol.setModeForSize(A.rows());
  analysis();
  outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
  inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  analyzed_ = true;
  ++analyzeCount_;
}

template <typename Scalar>
std::vector<int> BasicSparseCholesky<Scalar>::ordering() const {
  if (!analyzed_) return {};
  return impl_->split ? impl_->split->order() : impl_->chol.order();
}

template <typename Scalar>
double BasicSparseCholesky<Scalar>::factorNonZeros() const {
  return impl_->split ? impl_->split->factorNonZeros() : impl_->chol.factorNonZeros();
}

template <typename Scalar>
bool BasicSparseCholesky<Scalar>::samePattern(const Matrix& A) const {
  if (!analyzed_ || !A.isCompressed() || A.outerSize() + 1 != Eigen::Index(outer_.size()) ||
      A.nonZeros() != Eigen::Index(inner_.size())) {
    return false;
  }
  return std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) &&
         std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr());
}

template <typename Scalar>
Status BasicSparseCholesky<Scalar>::factorize(const Matrix& A) {
  RECTO_CHECK(analyzed_, "SparseCholesky::factorize before analyze");
  if (impl_->split) return impl_->split->factorize(A);
  impl_->chol.factorize(A);
  if (impl_->chol.info() != Eigen::Success) {
    return Error{ErrorCode::BadInput, "the linear system is singular or not positive definite"};
  }
  return {};
}

template <typename Scalar>
Status BasicSparseCholesky<Scalar>::compute(const Matrix& A) {
  if (!samePattern(A)) analyze(A);
  return factorize(A);
}

template <typename Scalar>
typename BasicSparseCholesky<Scalar>::Vector BasicSparseCholesky<Scalar>::solve(const Vector& b) const {
  if (impl_->split) return impl_->split->solve(b);
  return impl_->chol.solve(b);
}
template <typename Scalar>
typename BasicSparseCholesky<Scalar>::DenseMatrix BasicSparseCholesky<Scalar>::solve(const DenseMatrix& b) const {
  if (impl_->split) return impl_->split->solve(b);
  return impl_->chol.solve(b);
}

template class BasicSparseCholesky<double>;
template class BasicSparseCholesky<std::complex<double>>;

SpMat lowerTriangle(const SpMat& A) {
  SpMat L = A.triangularView<Eigen::Lower>();
  L.makeCompressed();
  return L;
}

}  // namespace recto::param::detail
