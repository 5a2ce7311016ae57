// The two-domain factorization (src/two_domain_cholesky.h) against exact solutions of systems
// built from known x (b = A x), and through SparseCholesky, which uses it for large systems.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <numeric>
#include <random>

#include "../mesh/grid_mesh.h"
#include "recto/mesh/topology.h"
#include "recto/param/harmonic.h"
#include "sparse_cholesky.h"
#include "two_domain_cholesky.h"

namespace recto::param::detail {
namespace {

using Complex = std::complex<double>;

// The 5-point Laplacian of an n×n grid plus `shift` on the diagonal; with `twist`, each edge
// carries a unit rotation (a connection Laplacian, Hermitian). `pieces` side-by-side grids
// share no entry.
template <typename Scalar>
Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int> gridSystem(int n, double shift, bool twist, int pieces = 1) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  std::vector<Eigen::Triplet<Scalar, int>> t;
  const auto edge = [&](int a, int b) {
    Scalar r(1);
    if constexpr (!std::is_same_v<Scalar, double>) {
      if (twist) r = std::polar(1.0, angle(rng));
    }
    t.emplace_back(a, a, 1.0);
    t.emplace_back(b, b, 1.0);
    // The lower triangle only: (b, a) holds −r, its mirror the conjugate.
    Scalar lower = -r;
    if constexpr (!std::is_same_v<Scalar, double>) {
      if (a > b) lower = std::conj(lower);
    }
    t.emplace_back(std::max(a, b), std::min(a, b), lower);
  };
  for (int p = 0; p < pieces; ++p) {
    const int base = p * n * n;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int v = base + j * n + i;
        t.emplace_back(v, v, shift);
        if (i + 1 < n) edge(v, v + 1);
        if (j + 1 < n) edge(v, v + n);
      }
    }
  }
  const int size = pieces * n * n;
  Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int> A(size, size);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

template <typename Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> knownSolution(Eigen::Index rows, Eigen::Index cols) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> x(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) {
      if constexpr (std::is_same_v<Scalar, double>) {
        x(i, j) = g(rng);
      } else {
        x(i, j) = Scalar(g(rng), g(rng));
      }
    }
  }
  return x;
}

template <typename Scalar>
void expectSolves(const Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>& A, int columns = 2) {
  auto split = TwoDomainCholesky<Scalar>::analyze(A);
  ASSERT_NE(split, nullptr);
  ASSERT_TRUE(split->factorize(A).isOk());
  const auto x = knownSolution<Scalar>(A.rows(), columns);
  const decltype(x) b = A.template selfadjointView<Eigen::Lower>() * x;
  EXPECT_LT((split->solve(b) - x).norm() / x.norm(), 1e-10);
  // The order lists every unknown once.
  std::vector<int> order = split->order();
  ASSERT_EQ(Eigen::Index(order.size()), A.rows());
  std::sort(order.begin(), order.end());
  for (int i = 0; i < int(order.size()); ++i) ASSERT_EQ(order[std::size_t(i)], i);
}

TEST(TwoDomainCholesky, SolvesARealGridSystem) {
  const auto A = gridSystem<double>(120, 1e-3, false);
  expectSolves(A);
  auto split = TwoDomainCholesky<double>::analyze(A);
  // A level set of the grid: about one row or diagonal of it, nowhere near the 14 400 unknowns.
  EXPECT_LE(split->separatorSize(), 2 * 120 + 2);
  EXPECT_GE(split->separatorSize(), 120 / 2);
}

TEST(TwoDomainCholesky, SolvesAComplexHermitianConnectionLaplacian) {
  expectSolves(gridSystem<Complex>(110, 0.0, true), 3);
}

TEST(TwoDomainCholesky, RefactorizesNewValuesOfTheSamePattern) {
  auto A = gridSystem<Complex>(100, 0.1, true);
  auto split = TwoDomainCholesky<Complex>::analyze(A);
  ASSERT_NE(split, nullptr);
  ASSERT_TRUE(split->factorize(A).isOk());
  for (Eigen::Index k = 0; k < A.nonZeros(); ++k) A.valuePtr()[k] *= 2.5;
  ASSERT_TRUE(split->factorize(A).isOk());
  const auto x = knownSolution<Complex>(A.rows(), 1);
  const Eigen::MatrixXcd b = A.selfadjointView<Eigen::Lower>() * x;
  EXPECT_LT((split->solve(b) - x).norm() / x.norm(), 1e-10);
}

TEST(TwoDomainCholesky, PutsHubsInTheSeparator) {
  // A hub coupled to 200 spread unknowns (a constraint's free variable standing for a line):
  // it would join the two domains, so it must be in the separator.
  const int n = 110, size = n * n + 1, hub = n * n;
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> grid = gridSystem<double>(n, 1e-2, false);
  std::vector<Eigen::Triplet<double, int>> t;
  for (int j = 0; j < grid.outerSize(); ++j) {
    for (decltype(grid)::InnerIterator it(grid, j); it; ++it) t.emplace_back(int(it.row()), j, it.value());
  }
  t.emplace_back(hub, hub, 1.0);
  for (int k = 0; k < 200; ++k) {
    const int v = (k * 7919) % (n * n);
    t.emplace_back(hub, hub, 0.5);
    t.emplace_back(v, v, 0.5);
    t.emplace_back(hub, v, -0.5);
  }
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> A(size, size);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  expectSolves(A);
  const auto split = TwoDomainCholesky<double>::analyze(A);
  const std::vector<int> order = split->order();
  const auto at = std::find(order.begin(), order.end(), hub) - order.begin();
  EXPECT_GE(at, Eigen::Index(order.size()) - split->separatorSize());
}

TEST(TwoDomainCholesky, SolvesDisconnectedPieces) {
  // A large piece and a small one: the search cuts the large one; the small one, which it
  // never reaches, goes to a domain whole.
  const auto large = gridSystem<double>(110, 1e-2, false), small = gridSystem<double>(20, 1e-2, false);
  std::vector<Eigen::Triplet<double, int>> t;
  for (const auto* piece : {&large, &small}) {
    const int base = piece == &large ? 0 : int(large.rows());
    for (int j = 0; j < piece->outerSize(); ++j) {
      for (Eigen::SparseMatrix<double, Eigen::ColMajor, int>::InnerIterator it(*piece, j); it; ++it) {
        t.emplace_back(base + int(it.row()), base + j, it.value());
      }
    }
  }
  const int size = int(large.rows() + small.rows());
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> A(size, size);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  expectSolves(A);
  // Three equal pieces have no balanced cut through one of them: the whole is factorized as one.
  const auto three = gridSystem<double>(80, 1e-2, false, 3);
  EXPECT_EQ(TwoDomainCholesky<double>::analyze(three), nullptr);
  SparseCholesky chol;
  ASSERT_TRUE(chol.compute(three).isOk());
  const Eigen::VectorXd x = knownSolution<double>(three.rows(), 1).col(0);
  const Eigen::VectorXd b = three.selfadjointView<Eigen::Lower>() * x;
  EXPECT_LT((chol.solve(b) - x).norm() / x.norm(), 1e-10);
}

TEST(TwoDomainCholesky, ReportsAnIndefiniteSystem) {
  // Negative definite in one place: shifting the whole Laplacian down by more than its
  // smallest eigenvalue makes it indefinite, which one of the three factorizations must see.
  const auto A = gridSystem<double>(100, -0.5, false);
  auto split = TwoDomainCholesky<double>::analyze(A);
  ASSERT_NE(split, nullptr);
  const Status s = split->factorize(A);
  ASSERT_FALSE(s.isOk());
  EXPECT_EQ(s.error().code, ErrorCode::BadInput);
}

TEST(TwoDomainCholesky, DeclinesGraphsWithoutASmallBalancedSeparator) {
  // Every unknown a hub (a dense matrix): nothing to split.
  const int n = 60;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Constant(n, n, -0.01);
  dense.diagonal().setConstant(2.0);
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> full = dense.sparseView();
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> A = full.triangularView<Eigen::Lower>();
  A.makeCompressed();
  EXPECT_EQ(TwoDomainCholesky<double>::analyze(A), nullptr);
  // One unknown: too small to split.
  EXPECT_EQ(TwoDomainCholesky<double>::analyze(gridSystem<double>(1, 1.0, false)), nullptr);
}

TEST(TwoDomainCholesky, SparseCholeskyUsesItAndItsOrderForLargeSystems) {
  const auto A = gridSystem<Complex>(120, 0.01, true);
  ComplexSparseCholesky chol;
  ASSERT_TRUE(chol.compute(A).isOk());
  const auto x = knownSolution<Complex>(A.rows(), 1);
  const Eigen::VectorXcd b = A.selfadjointView<Eigen::Lower>() * x.col(0);
  EXPECT_LT((chol.solve(b) - x.col(0)).norm() / x.norm(), 1e-10);
  // The split's order, given back, is a good order for one factorization of the whole.
  const double splitFill = chol.factorNonZeros();
  ComplexSparseCholesky whole;
  whole.analyze(A, chol.ordering());
  ASSERT_TRUE(whole.factorize(A).isOk());
  EXPECT_LT((whole.solve(b) - x.col(0)).norm() / x.norm(), 1e-10);
  EXPECT_NEAR(whole.factorNonZeros(), splitFill, 0.05 * splitFill);
}

TEST(TwoDomainCholesky, HarmonicInterpolationOfALargeGridStaysExact) {
  // x² − y² is discrete harmonic for the 5-point stencil, which the cotangent weights of a grid
  // with regular diagonals are: the interior must match it to rounding, split or not.
  const int n = 130;
  const mesh::TriangleMesh grid = mesh::test::gridMesh(n, n, 0.5);
  std::vector<int> boundary;
  for (int v = 0; v < grid.V.rows(); ++v) {
    const int i = v % (n + 1), j = v / (n + 1);
    if (i == 0 || j == 0 || i == n || j == n) boundary.push_back(v);
  }
  auto truth = [](const Eigen::RowVector3d& p) { return p(0) * p(0) - p(1) * p(1) + 0.3 * p(0); };
  Eigen::MatrixXd values(Eigen::Index(boundary.size()), 1);
  for (std::size_t k = 0; k < boundary.size(); ++k) values(Eigen::Index(k), 0) = truth(grid.V.row(boundary[k]));
  const mesh::EdgeTopology topo = mesh::edgeTopology(grid.F, int(grid.V.rows()));
  auto r = harmonicField(int(grid.V.rows()), topo.edges, cotangentEdgeWeights(grid.V, grid.F, topo.edges), boundary, values);
  ASSERT_TRUE(r) << r.error().message;
  double worst = 0;
  for (int v = 0; v < grid.V.rows(); ++v) worst = std::max(worst, std::abs(r->values(v, 0) - truth(grid.V.row(v))));
  EXPECT_LT(worst, 1e-8);
}

}  // namespace
}  // namespace recto::param::detail
