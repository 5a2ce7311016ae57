#include "two_domain_cholesky.h"

#include <algorithm>
#include <exception>
#include <numeric>
#include <thread>

#include <camd.h>

#include "cholmod_decomposition.h"

namespace recto::param::detail {

namespace {

// An unknown with more neighbours than this (a constraint hub: one free variable standing for a
// whole text line) would bridge the two domains; it joins the separator instead.
constexpr int kHubDegree = 32;
// The separator's dense Schur complement must stay small beside the sparse work it saves.
constexpr int kMaxSeparator = 2000;
// The two domains are factorized side by side, so the larger one sets the time: the cut takes
// the narrowest level set that leaves at least this share of the work on either side.
constexpr double kMinDomainShare = 0.47;

// Levels of a breadth-first search from `start` over the unknowns that are not hubs; −1 where
// it does not reach. Returns the last unknown reached (the farthest).
int breadthFirstLevels(const std::vector<int>& offsets, const std::vector<int>& neighbours, const std::vector<char>& hub,
                       int start, std::vector<int>& level, std::vector<int>& queue) {
  std::fill(level.begin(), level.end(), -1);
  std::size_t head = 0, tail = 0;
  queue[tail++] = start;
  level[std::size_t(start)] = 0;
  while (head < tail) {
    const int u = queue[head++];
    for (int k = offsets[std::size_t(u)]; k < offsets[std::size_t(u) + 1]; ++k) {
      const int v = neighbours[std::size_t(k)];
      if (level[std::size_t(v)] < 0 && hub[std::size_t(v)] == 0) {
        level[std::size_t(v)] = level[std::size_t(u)] + 1;
        queue[tail++] = v;
      }
    }
  }
  return queue[tail - 1];
}

// Runs work(0) here and work(1) on a second thread where the machine has one; an exception
// on the second thread (a failed check) is rethrown here, after both have finished.
template <typename Work>
void onBothDomains(Work&& work) {
  if (std::thread::hardware_concurrency() > 1) {
    std::exception_ptr failure;
    std::thread second([&] {
      try {
        work(1);
      } catch (...) {
        failure = std::current_exception();
      }
    });
    try {
      work(0);
    } catch (...) {
      second.join();
      throw;
    }
    second.join();
    if (failure) std::rethrow_exception(failure);
  } else {
    work(0);
    work(1);
  }
}

}  // namespace

template <typename Scalar>
struct TwoDomainCholesky<Scalar>::Domain {
  std::vector<int> unknowns;  // factor position → unknown of A: the interior, then the separator
  int interior = 0;
  Matrix M;                      // lower triangle of A restricted to `unknowns`, in factor order
  std::vector<int> source;       // M's k-th value is A's value source[k] ...
  std::vector<char> conjugated;  // ... conjugated where it comes from the other triangle
  CholmodDecomposition<Matrix> chol;
  DenseMatrix separatorFactor;  // the factor's trailing S×S block (lower triangular)
  Status status;

  void build(const Matrix& A, const std::vector<int>& interiorUnknowns, const std::vector<int>& separator);
  void factorize(const Matrix& A);
};

template <typename Scalar>
void TwoDomainCholesky<Scalar>::Domain::build(const Matrix& A, const std::vector<int>& interiorUnknowns,
                                              const std::vector<int>& separator) {
  const int n = int(interiorUnknowns.size() + separator.size());
  interior = int(interiorUnknowns.size());
  std::vector<int> local(std::size_t(A.rows()), -1);  // unknown → index in interior, then separator
  for (int i = 0; i < interior; ++i) local[std::size_t(interiorUnknowns[std::size_t(i)])] = i;
  for (std::size_t i = 0; i < separator.size(); ++i) local[std::size_t(separator[i])] = interior + int(i);

  // The domain's graph, both triangles, for CAMD's constrained minimum degree (interior first).
  std::vector<int> offsets(std::size_t(n) + 1, 0);
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const auto forEachEntry = [&](auto&& visit) {
    for (int j = 0; j < A.outerSize(); ++j) {
      const int lj = local[std::size_t(j)];
      if (lj < 0) continue;
      for (int k = outer[j]; k < outer[j + 1]; ++k) {
        const int li = local[std::size_t(inner[k])];
        if (li >= 0) visit(li, lj, k);
      }
    }
  };
  forEachEntry([&](int li, int lj, int) {
    if (li != lj) ++offsets[std::size_t(li) + 1], ++offsets[std::size_t(lj) + 1];
  });
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<int> graph(std::size_t(offsets.back())), fill(offsets.begin(), offsets.end() - 1);
  forEachEntry([&](int li, int lj, int) {
    if (li == lj) return;
    graph[std::size_t(fill[std::size_t(li)]++)] = lj;
    graph[std::size_t(fill[std::size_t(lj)]++)] = li;
  });
  std::vector<int> constraintSet(std::size_t(n), 0), camdOrder(static_cast<std::size_t>(n));
  std::fill(constraintSet.begin() + interior, constraintSet.end(), 1);
  double control[CAMD_CONTROL], info[CAMD_INFO];
  camd_defaults(control);
  const int camdStatus = camd_order(n, offsets.data(), graph.data(), camdOrder.data(), control, info, constraintSet.data());
  RECTO_CHECK(camdStatus >= 0, "CAMD failed to order a domain");
  // The interior in CAMD's order; the separator in the order both domains share.
  std::vector<int> position(static_cast<std::size_t>(n));
  int p = 0;
  for (const int l : camdOrder) {
    if (l < interior) position[std::size_t(l)] = p++;
  }
  for (int l = interior; l < n; ++l) position[std::size_t(l)] = l;
  unknowns.assign(std::size_t(n), 0);
  for (int l = 0; l < n; ++l) {
    unknowns[std::size_t(position[std::size_t(l)])] = l < interior ? interiorUnknowns[std::size_t(l)] : separator[std::size_t(l - interior)];
  }

  // M's pattern in factor order, each value's source in A.
  struct Entry {
    int row, col, source;
    bool conj;
  };
  std::vector<Entry> entries;
  entries.reserve(std::size_t(A.nonZeros()));
  std::vector<int> columnCount(std::size_t(n) + 1, 0);
  forEachEntry([&](int li, int lj, int k) {
    int r = position[std::size_t(li)], c = position[std::size_t(lj)];
    const bool conj = r < c;
    if (conj) std::swap(r, c);
    entries.push_back({r, c, k, conj});
    ++columnCount[std::size_t(c) + 1];
  });
  std::partial_sum(columnCount.begin(), columnCount.end(), columnCount.begin());
  std::vector<Entry> sorted(entries.size());
  std::vector<int> next(columnCount.begin(), columnCount.end() - 1);
  for (const Entry& e : entries) sorted[std::size_t(next[std::size_t(e.col)]++)] = e;
  M.resize(n, n);
  M.resizeNonZeros(Eigen::Index(sorted.size()));
  source.resize(sorted.size());
  conjugated.resize(sorted.size());
  for (int c = 0; c < n; ++c) {
    std::sort(sorted.begin() + columnCount[std::size_t(c)], sorted.begin() + columnCount[std::size_t(c) + 1],
              [](const Entry& a, const Entry& b) { return a.row < b.row; });
    M.outerIndexPtr()[c] = columnCount[std::size_t(c)];
  }
  M.outerIndexPtr()[n] = columnCount[std::size_t(n)];
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    M.innerIndexPtr()[k] = sorted[k].row;
    M.valuePtr()[k] = Scalar(0);
    source[k] = sorted[k].source;
    conjugated[k] = sorted[k].conj ? 1 : 0;
  }

  chol.setModeForSize(n);
  std::vector<int> identity(static_cast<std::size_t>(n));
  std::iota(identity.begin(), identity.end(), 0);
  // Without a postorder the separator stays last, where its block is read.
  chol.analyzePatternInOrder(M, identity, false);
  RECTO_CHECK(chol.info() == Eigen::Success, "CHOLMOD could not analyse a domain");
}

template <typename Scalar>
void TwoDomainCholesky<Scalar>::Domain::factorize(const Matrix& A) {
  status = {};
  const Scalar* values = A.valuePtr();
  Scalar* m = M.valuePtr();
  for (std::size_t k = 0; k < source.size(); ++k) {
    m[k] = conjugated[k] != 0 ? Eigen::numext::conj(values[source[k]]) : values[source[k]];
  }
  chol.factorize(M);
  if (chol.info() != Eigen::Success) {
    status = Error{ErrorCode::BadInput, "the linear system is singular or not positive definite"};
    return;
  }
  // The trailing block: positions interior … n−1 of the factor.
  const cholmod_factor* L = chol.factor();
  const int n = int(unknowns.size()), k = n - interior;
  separatorFactor = DenseMatrix::Zero(k, k);
  const Scalar* x = static_cast<const Scalar*>(L->x);
  if (L->is_super != 0) {
    const int* super = static_cast<const int*>(L->super);
    const int* pi = static_cast<const int*>(L->pi);
    const int* px = static_cast<const int*>(L->px);
    const int* s = static_cast<const int*>(L->s);
    for (std::size_t q = 0; q < L->nsuper; ++q) {
      const int first = super[q], end = super[q + 1];
      if (end <= interior) continue;
      const int rows = pi[q + 1] - pi[q];
      for (int j = std::max(first, interior); j < end; ++j) {
        for (int r = j - first; r < rows; ++r) {
          const int row = s[pi[q] + r];
          if (row >= interior) separatorFactor(row - interior, j - interior) = x[px[q] + (j - first) * rows + r];
        }
      }
    }
  } else {
    RECTO_CHECK(L->is_ll != 0, "a domain's simplicial factor must be LLᴴ");
    const int* p = static_cast<const int*>(L->p);
    const int* i = static_cast<const int*>(L->i);
    const int* nz = static_cast<const int*>(L->nz);
    for (int j = interior; j < n; ++j) {
      for (int q = p[j]; q < p[j] + nz[j]; ++q) separatorFactor(i[q] - interior, j - interior) = x[q];
    }
  }
}

template <typename Scalar>
TwoDomainCholesky<Scalar>::TwoDomainCholesky() = default;
template <typename Scalar>
TwoDomainCholesky<Scalar>::~TwoDomainCholesky() = default;

template <typename Scalar>
std::unique_ptr<TwoDomainCholesky<Scalar>> TwoDomainCholesky<Scalar>::analyze(const Matrix& A) {
  RECTO_CHECK(A.rows() == A.cols() && A.isCompressed(), "TwoDomainCholesky needs a square compressed matrix");
  const int n = int(A.rows());
  if (n < 4) return nullptr;
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  std::vector<int> offsets(std::size_t(n) + 1, 0);
  for (int j = 0; j < n; ++j) {
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      if (inner[k] != j) ++offsets[std::size_t(inner[k]) + 1], ++offsets[std::size_t(j) + 1];
    }
  }
  std::vector<char> hub(std::size_t(n), 0);
  for (int u = 0; u < n; ++u) hub[std::size_t(u)] = offsets[std::size_t(u) + 1] > kHubDegree ? 1 : 0;
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<int> neighbours(std::size_t(offsets.back())), fill(offsets.begin(), offsets.end() - 1);
  for (int j = 0; j < n; ++j) {
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      if (i == j) continue;
      neighbours[std::size_t(fill[std::size_t(i)]++)] = j;
      neighbours[std::size_t(fill[std::size_t(j)]++)] = i;
    }
  }

  // Levels from a pseudo-peripheral unknown (the far end of two sweeps), so that the level sets
  // cut across the sheet's long way.
  const auto firstNonHub = std::find(hub.begin(), hub.end(), 0);
  if (firstNonHub == hub.end()) return nullptr;
  std::vector<int> level(static_cast<std::size_t>(n)), queue(static_cast<std::size_t>(n));
  int start = int(firstNonHub - hub.begin());
  for (int sweep = 0; sweep < 2; ++sweep) start = breadthFirstLevels(offsets, neighbours, hub, start, level, queue);
  breadthFirstLevels(offsets, neighbours, hub, start, level, queue);
  const int deepest = *std::max_element(level.begin(), level.end());
  // Per level: its unknowns (the separator's size if cut there) and their work; the last slot
  // holds hubs and the pieces the search did not reach.
  std::vector<int> count(std::size_t(deepest) + 2, 0);
  std::vector<double> work(count.size(), 0.0);
  double total = 0;
  for (int u = 0; u < n; ++u) {
    if (hub[std::size_t(u)] != 0) continue;
    const std::size_t l = level[std::size_t(u)] >= 0 ? std::size_t(level[std::size_t(u)]) : count.size() - 1;
    // An unknown's work grows about as the cube of its entries here (measured on the injective
    // bench, whose u–v coupled disc has twice the entries: with the cube the domains took 33 and
    // 34 ms, with the count 52 and 23 ms).
    const double degree = 1.0 + offsets[std::size_t(u) + 1] - offsets[std::size_t(u)];
    const double w = degree * degree * degree;
    ++count[l];
    work[l] += w;
    total += w;
  }
  int cut = -1;
  double before = 0;
  for (int l = 0; l <= deepest; ++l) {
    const double after = total - before - work[std::size_t(l)];
    if (before >= kMinDomainShare * total && after >= kMinDomainShare * total &&
        (cut < 0 || count[std::size_t(l)] < count[std::size_t(cut)])) {
      cut = l;
    }
    before += work[std::size_t(l)];
  }
  if (cut < 0) return nullptr;
  std::vector<int> first, second, separator;
  for (int u = 0; u < n; ++u) {
    const int l = level[std::size_t(u)];
    if (hub[std::size_t(u)] != 0 || l == cut) {
      separator.push_back(u);
    } else if (l >= 0 && l < cut) {
      first.push_back(u);
    } else {
      second.push_back(u);  // beyond the cut, or a piece the search did not reach
    }
  }
  if (separator.empty() || int(separator.size()) > kMaxSeparator || first.empty() || second.empty()) return nullptr;

  std::unique_ptr<TwoDomainCholesky> split(new TwoDomainCholesky());
  split->separator_ = separator;
  std::vector<int> slot(std::size_t(n), -1);
  for (std::size_t i = 0; i < separator.size(); ++i) slot[separator[i]] = int(i);
  for (int j : separator) {
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      if (slot[std::size_t(inner[k])] >= 0) split->separatorEntries_.push_back({slot[std::size_t(inner[k])], slot[std::size_t(j)], k});
    }
  }
  const std::array<const std::vector<int>*, 2> interiors{&first, &second};
  for (auto& d : split->domains_) d = std::make_unique<Domain>();
  onBothDomains([&](int d) { split->domains_[std::size_t(d)]->build(A, *interiors[std::size_t(d)], separator); });
  return split;
}

template <typename Scalar>
Status TwoDomainCholesky<Scalar>::factorize(const Matrix& A) {
  const int k = int(separator_.size());
  std::array<DenseMatrix, 2> products;
  onBothDomains([&](int d) {
    Domain& domain = *domains_[std::size_t(d)];
    domain.factorize(A);
    if (domain.status) {
      // Lₛ Lₛᴴ, its lower triangle (all that the dense factorization reads).
      products[std::size_t(d)] = DenseMatrix::Zero(k, k);
      products[std::size_t(d)].template selfadjointView<Eigen::Lower>().rankUpdate(domain.separatorFactor);
    }
  });
  for (const auto& d : domains_) {
    if (!d->status) return d->status;
  }
  // Schur complement of the whole onto S: each domain's trailing block is A_SS minus that
  // domain's part, so the two parts together are T₁ + T₂ − A_SS.
  DenseMatrix schur = products[0] + products[1];
  const Scalar* values = A.valuePtr();
  for (const SeparatorEntry& e : separatorEntries_) schur(e.row, e.col) -= values[e.source];
  schur_.compute(schur);
  if (schur_.info() != Eigen::Success) {
    return Error{ErrorCode::BadInput, "the linear system is singular or not positive definite"};
  }
  return {};
}

template <typename Scalar>
typename TwoDomainCholesky<Scalar>::DenseMatrix TwoDomainCholesky<Scalar>::solve(const DenseMatrix& b) const {
  // With each domain's factor [L 0; X Lₛ]: the forward solve of [b_I; 0] gives y and z with
  // X y = −Lₛ z, which is A_SI A_II⁻¹ b_I; the backward solve of [y; Lₛᴴ x_S] gives x_I.
  const int k = int(separator_.size()), m = int(b.cols());
  std::array<DenseMatrix, 2> forward;
  onBothDomains([&](int d) {
    const Domain& domain = *domains_[std::size_t(d)];
    DenseMatrix rhs = DenseMatrix::Zero(Eigen::Index(domain.unknowns.size()), m);
    for (int p = 0; p < domain.interior; ++p) rhs.row(p) = b.row(domain.unknowns[std::size_t(p)]);
    forward[std::size_t(d)] = domain.chol.triangularSolve(CHOLMOD_L, std::move(rhs));
  });
  DenseMatrix separatorRhs(k, m);
  for (int i = 0; i < k; ++i) separatorRhs.row(i) = b.row(separator_[std::size_t(i)]);
  for (int d = 0; d < 2; ++d) {
    const Domain& domain = *domains_[std::size_t(d)];
    separatorRhs += domain.separatorFactor.template triangularView<Eigen::Lower>() * forward[std::size_t(d)].bottomRows(k);
  }
  const DenseMatrix xs = schur_.solve(separatorRhs);
  DenseMatrix x(b.rows(), m);
  onBothDomains([&](int d) {
    const Domain& domain = *domains_[std::size_t(d)];
    DenseMatrix rhs = std::move(forward[std::size_t(d)]);
    rhs.bottomRows(k) = domain.separatorFactor.adjoint().template triangularView<Eigen::Upper>() * xs;
    const DenseMatrix xd = domain.chol.triangularSolve(CHOLMOD_Lt, std::move(rhs));
    for (int p = 0; p < domain.interior; ++p) x.row(domain.unknowns[std::size_t(p)]) = xd.row(p);
  });
  for (int i = 0; i < k; ++i) x.row(separator_[std::size_t(i)]) = xs.row(i);
  return x;
}

template <typename Scalar>
std::vector<int> TwoDomainCholesky<Scalar>::order() const {
  std::vector<int> order;
  for (const auto& d : domains_) order.insert(order.end(), d->unknowns.begin(), d->unknowns.begin() + d->interior);
  order.insert(order.end(), separator_.begin(), separator_.end());
  return order;
}

template <typename Scalar>
double TwoDomainCholesky<Scalar>::factorNonZeros() const {
  const double k = double(separator_.size());
  return domains_[0]->chol.factorNonZeros() + domains_[1]->chol.factorNonZeros() - k * (k + 1) / 2;
}

template class TwoDomainCholesky<double>;
template class TwoDomainCholesky<std::complex<double>>;

}  // namespace recto::param::detail
