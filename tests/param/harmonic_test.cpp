// Harmonic interpolation against discrete analytic solutions on grids.
#include <gtest/gtest.h>

#include "recto/mesh/topology.h"
#include "recto/param/harmonic.h"
#include "sheet_meshes.h"

namespace recto::param {
namespace {

struct GridProblem {
  mesh::TriangleMesh grid;
  mesh::EdgeTopology topo;
  std::vector<int> boundary;
};

GridProblem gridProblem(int n) {
  GridProblem p;
  // Regular diagonals (all quads split a→d) make the cotangent Laplacian the 5-point stencil.
  p.grid = test::planarGrid(n, n, 0.5);
  int f = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      p.grid.F.row(f++) << a, b, d;
      p.grid.F.row(f++) << a, d, c;
    }
  }
  p.topo = mesh::edgeTopology(p.grid.F, int(p.grid.V.rows()));
  for (int v = 0; v < p.grid.V.rows(); ++v) {
    const int i = v % (n + 1), j = v / (n + 1);
    if (i == 0 || j == 0 || i == n || j == n) p.boundary.push_back(v);
  }
  return p;
}

TEST(Harmonic, CotangentWeightsReproduceDiscreteHarmonicPolynomials) {
  const GridProblem p = gridProblem(24);
  auto f = [](const Eigen::RowVector3d& x) { return x(0) * x(0) - x(1) * x(1) + 0.5 * x(0) * x(1) + 2 * x(0) - 1; };
  Eigen::MatrixXd values(Eigen::Index(p.boundary.size()), 1);
  for (std::size_t i = 0; i < p.boundary.size(); ++i) values(Eigen::Index(i), 0) = f(p.grid.V.row(p.boundary[i]));
  const Eigen::VectorXd w = cotangentEdgeWeights(p.grid.V, p.grid.F, p.topo.edges);
  EXPECT_NEAR(w.maxCoeff(), 1.0, 1e-12);  // axis edges: (cot 45° + cot 45°)/2
  EXPECT_NEAR(w.minCoeff(), 0.0, 1e-12);  // diagonals: opposite right angles
  auto r = harmonicField(int(p.grid.V.rows()), p.topo.edges, w, p.boundary, values);
  ASSERT_TRUE(r) << r.error().message;
  double err = 0;
  for (int v = 0; v < p.grid.V.rows(); ++v) err = std::max(err, std::abs(r->values(v, 0) - f(p.grid.V.row(v))));
  EXPECT_LT(err, 1e-10);
  EXPECT_LT(r->report.residual, 1e-12);
}

TEST(Harmonic, RestorationWeightsAreOneOnAPlaneAndDecoupleCreases) {
  GridProblem p = gridProblem(10);
  Eigen::VectorXd w = restorationEdgeWeights(p.grid.V, p.grid.F, p.topo.edges, 4.0);
  EXPECT_NEAR(w.minCoeff(), 1.0, 1e-12);
  // Fold the sheet by 90° along x = 2.5: edges across the crease get ((cos 45° + 1)/2)^4 at most.
  for (int v = 0; v < p.grid.V.rows(); ++v) {
    if (p.grid.V(v, 0) > 2.5) p.grid.V.row(v) << 2.5, p.grid.V(v, 1), p.grid.V(v, 0) - 2.5;
  }
  w = restorationEdgeWeights(p.grid.V, p.grid.F, p.topo.edges, 4.0);
  EXPECT_LT(w.minCoeff(), std::pow((std::cos(M_PI / 4) + 1) / 2, 4) + 1e-9);
  EXPECT_NEAR(w.maxCoeff(), 1.0, 1e-12);
  // Linear functions are harmonic for any symmetric weights on this symmetric stencil only, so
  // check instead that constrained values are kept and the field stays within their range.
  Eigen::MatrixXd values(Eigen::Index(p.boundary.size()), 2);
  for (std::size_t i = 0; i < p.boundary.size(); ++i) values.row(Eigen::Index(i)) << double(i % 7), 3.0;
  auto r = harmonicField(int(p.grid.V.rows()), p.topo.edges, w, p.boundary, values);
  ASSERT_TRUE(r);
  EXPECT_GE(r->values.col(0).minCoeff(), -1e-12);
  EXPECT_LE(r->values.col(0).maxCoeff(), 6 + 1e-12);
  EXPECT_LT((r->values.col(1).array() - 3.0).abs().maxCoeff(), 1e-12);
  for (std::size_t i = 0; i < p.boundary.size(); ++i) EXPECT_EQ(r->values(p.boundary[i], 0), double(i % 7));
}

TEST(Harmonic, UniformWeightsMatchTheGraphSolution) {
  // A path graph 0-1-2-3-4 with weights: the harmonic function is piecewise linear in 1/w.
  Eigen::MatrixX2i edges(4, 2);
  edges << 0, 1, 1, 2, 2, 3, 3, 4;
  Eigen::VectorXd w(4);
  w << 1, 2, 4, 1;
  Eigen::MatrixXd values(2, 1);
  values << 0, 1;
  auto r = harmonicField(5, edges, w, {0, 4}, values);
  ASSERT_TRUE(r);
  // Series resistances 1, 1/2, 1/4, 1: potentials at cumulative resistance / total.
  const double total = 1 + 0.5 + 0.25 + 1;
  EXPECT_NEAR(r->values(1, 0), 1 / total, 1e-14);
  EXPECT_NEAR(r->values(2, 0), 1.5 / total, 1e-14);
  EXPECT_NEAR(r->values(3, 0), 1.75 / total, 1e-14);
}

TEST(Harmonic, RefactorizationReusesTheAnalysis) {
  const GridProblem p = gridProblem(12);
  HarmonicSolver solver;
  ASSERT_TRUE(solver.analyze(int(p.grid.V.rows()), p.topo.edges, p.boundary));
  Eigen::VectorXd w = Eigen::VectorXd::Ones(p.topo.edges.rows());
  ASSERT_TRUE(solver.factorize(w));
  w(3) = 0.0;  // a zero weight stays in the pattern
  w(7) = 5.0;
  ASSERT_TRUE(solver.factorize(w));
  EXPECT_EQ(solver.analyzeCount(), 1);
  auto r = solver.solve(Eigen::MatrixXd::Constant(Eigen::Index(p.boundary.size()), 1, 2.0));
  ASSERT_TRUE(r);
  EXPECT_LT((r->values.array() - 2.0).abs().maxCoeff(), 1e-12);
}

TEST(Harmonic, UndeterminedOrInvalidProblemsAreErrors) {
  Eigen::MatrixX2i edges(3, 2);
  edges << 0, 1, 2, 3, 3, 4;  // {2,3,4} is not connected to the constraint at 0
  Eigen::MatrixXd values(1, 1);
  values << 1;
  auto r = harmonicField(5, edges, Eigen::VectorXd::Ones(3), {0}, values);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("connected to no constrained"), std::string::npos) << r.error().message;
  EXPECT_FALSE(harmonicField(5, edges, Eigen::VectorXd::Ones(3), {}, Eigen::MatrixXd(0, 1)));
  EXPECT_FALSE(harmonicField(5, edges, Eigen::VectorXd::Ones(3), {9}, values));
  EXPECT_FALSE(harmonicField(5, edges, Eigen::VectorXd::Constant(3, std::nan("")), {0}, values));
}

}  // namespace
}  // namespace recto::param
