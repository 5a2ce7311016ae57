#pragma once
// CholmodDecomposition: Eigen's CHOLMOD wrapper (lower triangle read), quiet, with what
// Recto's factorizations need beyond it: the symbolic analysis for a given order, the order
// and fill of an analysis, the factor itself, and solves with L or Lᴴ alone.
#include <vector>

#include <Eigen/CholmodSupport>

#include "recto/core/check.h"

namespace recto::param::detail {

// Above this many unknowns the supernodal factorization wins: its dense BLAS blocks grow with
// the fill. Measured here on sheet meshes (AMD, Debian's ATLAS): at 25k complex unknowns
// simplicial takes half the time, at 100k they tie, at 250k supernodal takes half (LSCM of a
// 500k-triangle sheet: 5.1 → 3.8 s).
inline constexpr Eigen::Index kSupernodalAbove = 100000;

template <typename Matrix>
class CholmodDecomposition : public Eigen::CholmodDecomposition<Matrix, Eigen::Lower> {
 public:
  using Scalar = typename Matrix::Scalar;
  using DenseMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  CholmodDecomposition() {
    // Failures come back as Status; CHOLMOD must not print to the user's terminal.
    this->cholmod().print = 0;
    this->cholmod().error_handler = nullptr;
  }

  /// Supernodal above kSupernodalAbove unknowns, simplicial LLᴴ below.
  void setModeForSize(Eigen::Index unknowns) {
    this->setMode(unknowns > kSupernodalAbove ? Eigen::CholmodSupernodalLLt : Eigen::CholmodSimplicialLLt);
  }

  /// Symbolic analysis of A's pattern eliminating in `order` (order[k]: the unknown eliminated
  /// k-th). Without `postorder` the factor keeps exactly that order.
  void analyzePatternInOrder(const Matrix& A, std::vector<int>& order, bool postorder = true) {
    if (this->m_cholmodFactor != nullptr) {
      cholmod_free_factor(&this->m_cholmodFactor, &this->cholmod());
      this->m_cholmodFactor = nullptr;
    }
    cholmod_common& c = this->cholmod();
    const int methods = c.nmethods, method = c.method[0].ordering, post = c.postorder;
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_GIVEN;
    c.postorder = postorder ? 1 : 0;
    cholmod_sparse view = Eigen::viewAsCholmod(A.template selfadjointView<Eigen::Lower>());
    this->m_cholmodFactor = cholmod_analyze_p(&view, order.data(), nullptr, 0, &c);
    c.nmethods = methods;
    c.method[0].ordering = method;
    c.postorder = post;
    this->m_isInitialized = true;
    this->m_info = this->m_cholmodFactor != nullptr ? Eigen::Success : Eigen::InvalidInput;
    this->m_analysisIsOk = this->m_cholmodFactor != nullptr;
    this->m_factorizationIsOk = false;
  }

  /// The elimination order of the last analysis (empty before one).
  [[nodiscard]] std::vector<int> order() const {
    if (this->m_cholmodFactor == nullptr) return {};
    const int* perm = static_cast<const int*>(this->m_cholmodFactor->Perm);
    return std::vector<int>(perm, perm + this->m_cholmodFactor->n);
  }
  /// Nonzeros of the factor of the last analysis.
  [[nodiscard]] double factorNonZeros() const { return const_cast<CholmodDecomposition*>(this)->cholmod().lnz; }
  /// The factor (LLᴴ, in the analysis' order), or null before an analysis.
  [[nodiscard]] const cholmod_factor* factor() const { return this->m_cholmodFactor; }

  /// L⁻¹ b (sys CHOLMOD_L) or L⁻ᴴ b (CHOLMOD_Lt) in the factor's order, without its permutation.
  [[nodiscard]] DenseMatrix triangularSolve(int sys, DenseMatrix b) const {
    auto& self = const_cast<CholmodDecomposition&>(*this);
    cholmod_dense view = Eigen::viewAsCholmod(b);
    cholmod_dense* x = cholmod_solve(sys, self.m_cholmodFactor, &view, &self.cholmod());
    RECTO_CHECK(x != nullptr, "CHOLMOD could not solve with its factor");
    DenseMatrix out = Eigen::Map<const DenseMatrix>(static_cast<const Scalar*>(x->x), b.rows(), b.cols());
    cholmod_free_dense(&x, &self.cholmod());
    return out;
  }
};

}  // namespace recto::param::detail
