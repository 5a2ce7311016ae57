// bench_param: medians of several runs of recto_param's solvers, next to CGAL 5.5's
// LSCM_parameterizer_3 and ARAP_parameterizer_3 on the same generated crumpled sheets.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "recto/core/memory_tuning.h"
#include "recto/mesh/topology.h"
#include "recto/param/arap.h"
#include "recto/param/direction_field.h"
#include "recto/param/harmonic.h"
#include "recto/param/injective.h"
#include "recto/param/lscm.h"
#include "recto/param/patch.h"
#include "recto/param/triangle_frames.h"
#include "sheet_meshes.h"

#ifdef RECTO_BENCH_HAS_CGAL
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#endif

namespace {

using namespace recto;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Median seconds of `runs` calls of fn (fn returns false on failure: the run aborts).
double timeIt(int runs, const std::function<bool()>& fn) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    if (!fn()) {
      std::fprintf(stderr, "bench_param: a run failed\n");
      std::exit(1);
    }
    t.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  return median(t);
}

// A crumpled sheet of about `triangles` triangles, 1 mm spacing: a developable wave plus a
// smooth non-developable bump field (so nothing is trivially isometric).
mesh::TriangleMesh sheet(int triangles) {
  const int m = int(std::sqrt(triangles / 2.0 / 1.6));
  const int n = triangles / 2 / m;
  return param::test::crumpledSheet(n, m, 1.0, 0.8, n / 5.0, 0.02 * m);
}

#ifdef RECTO_BENCH_HAS_CGAL
using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = SurfaceMesh::Vertex_index;
namespace SMP = CGAL::Surface_mesh_parameterization;

SurfaceMesh toCgal(const mesh::TriangleMesh& m) {
  SurfaceMesh sm;
  std::vector<VertexIndex> v;
  v.reserve(std::size_t(m.V.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) v.push_back(sm.add_vertex({m.V(i, 0), m.V(i, 1), m.V(i, 2)}));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) sm.add_face(v[std::size_t(m.F(f, 0))], v[std::size_t(m.F(f, 1))], v[std::size_t(m.F(f, 2))]);
  return sm;
}

template <typename Parameterizer>
bool cgalParameterize(const SurfaceMesh& input) {
  SurfaceMesh sm = input;  // CGAL writes into the mesh's property maps
  auto bhd = CGAL::Polygon_mesh_processing::longest_border(sm).first;
  auto uv = sm.add_property_map<VertexIndex, Kernel::Point_2>("v:uv").first;
  return SMP::parameterize(sm, Parameterizer(), bhd, uv) == SMP::OK;
}
#endif

void row(const char* what, int faces, double ours, double cgal, const char* target) {
  if (cgal > 0) {
    std::printf("| %-34s | %8d | %10.4f | %10.4f | %7.1fx | %-22s |\n", what, faces, ours, cgal, cgal / ours, target);
  } else {
    std::printf("| %-34s | %8d | %10.4f | %10s | %8s | %-22s |\n", what, faces, ours, "-", "-", target);
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();  // as the product's mains do: timings match the tools
  int runs = 3;
  bool cgal = true, large = true;
  std::string only;  // run only the groups whose key contains this (lscm, arap, patch, fields, injective)
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (std::strcmp(argv[i], "--no-cgal") == 0) cgal = false;
    else if (std::strcmp(argv[i], "--no-large") == 0) large = false;
    else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) only = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_param [--runs N] [--no-cgal] [--no-large] [--only lscm|arap|patch|fields|injective]\n");
      return 2;
    }
  }
#ifndef RECTO_BENCH_HAS_CGAL
  cgal = false;
  (void)cgal;
#endif
  std::printf("median of %d runs, seconds\n\n", runs);
  std::printf("| %-34s | %8s | %10s | %10s | %8s | %-22s |\n", "solve", "faces", "recto", "CGAL 5.5", "ratio", "target");
  std::printf("|%s|%s|%s|%s|%s|%s|\n", std::string(36, '-').c_str(), std::string(10, '-').c_str(),
              std::string(12, '-').c_str(), std::string(12, '-').c_str(), std::string(10, '-').c_str(),
              std::string(24, '-').c_str());
  std::vector<std::string> notes;  // printed under the table
  auto want = [&](const char* key) { return only.empty() || std::string(key).find(only) != std::string::npos; };
  std::vector<int> sizes{50000};
  if (large) sizes.push_back(500000);
  for (int size : want("lscm") ? sizes : std::vector<int>{}) {
    const mesh::TriangleMesh m = sheet(size);
    const int faces = int(m.F.rows());
    const double ours = timeIt(runs, [&] { return bool(param::lscm(m.V, m.F)); });
    double theirs = 0;
#ifdef RECTO_BENCH_HAS_CGAL
    if (cgal) {
      const SurfaceMesh sm = toCgal(m);
      using Lscm = SMP::LSCM_parameterizer_3<SurfaceMesh, SMP::Two_vertices_parameterizer_3<SurfaceMesh>>;
      theirs = timeIt(runs, [&] { return cgalParameterize<Lscm>(sm); });
    }
#endif
    row("LSCM (free boundary)", faces, ours, theirs, size < 100000 ? ">= 5x CGAL" : ">= 7x CGAL");
  }

  const mesh::TriangleMesh m = sheet(50000);
  const int faces = int(m.F.rows());
  if (want("arap")) {
    const double ours = timeIt(runs, [&] { return bool(param::arap(m.V, m.F)); });
    double theirs = 0;
#ifdef RECTO_BENCH_HAS_CGAL
    if (cgal) {
      const SurfaceMesh sm = toCgal(m);
      theirs = timeIt(std::min(runs, 3), [&] { return cgalParameterize<SMP::ARAP_parameterizer_3<SurfaceMesh>>(sm); });
    }
#endif
    row("ARAP (20 local/global, from LSCM)", faces, ours, theirs, "(CGAL ~11 s)");
    row("injective ARAP (never folds)", faces, timeIt(runs, [&] { return bool(param::injectiveArap(m.V, m.F)); }), 0,
        "-");
  }
  if (want("patch")) {
    // Local flattening: the patch of ~3k triangles around the middle, extraction + LSCM.
    param::PatchExtractor extractor(m.V, m.F);
    param::PatchOptions po;
    po.radius = 24.0;
    const param::SurfacePoint centre{faces / 2 + 2 * int(std::sqrt(faces)) , Eigen::Vector3d(0.3, 0.3, 0.4)};
    int patchFaces = 0;
    const double t = timeIt(std::max(runs, 20), [&] {
      auto p = extractor.extract(centre, po);
      if (!p) return false;
      patchFaces = int(p->F.rows());
      param::LscmOptions options;
      options.topology = param::LscmTopology::ConnectedWithBoundary;
      return bool(param::lscm(p->V, p->F, options));
    });
    row("local flattening (patch + LSCM)", patchFaces, t, 0, "<= 0.010");
  }
  if (want("fields")) {
    const mesh::EdgeTopology topo = mesh::edgeTopology(m.F, int(m.V.rows()));
    std::vector<int> constrained;
    for (int v = 0; v < m.V.rows(); v += int(m.V.rows()) / 100) constrained.push_back(v);
    Eigen::MatrixXd values = Eigen::MatrixXd::Random(Eigen::Index(constrained.size()), 2);
    const double t = timeIt(std::max(runs, 5), [&] {
      const Eigen::VectorXd w = param::restorationEdgeWeights(m.V, m.F, topo.edges, 4.0);
      return bool(param::harmonicField(int(m.V.rows()), topo.edges, w, constrained, values));
    });
    row("harmonic field (alpha, beta; weights)", faces, t, 0, "<= 0.050");
    std::vector<int> cf;
    for (int f = 0; f < faces; f += faces / 30) cf.push_back(f);
    Eigen::MatrixX3d dirs(Eigen::Index(cf.size()), 3);
    for (std::size_t i = 0; i < cf.size(); ++i) dirs.row(Eigen::Index(i)) << 1, 0.1, 0;
    row("direction field", faces,
        timeIt(std::max(runs, 5), [&] { return bool(param::directionField(m.V, m.F, cf, dirs)); }), 0, "<= 0.050");
    // An edit: one constrained face moves to its neighbour row, so the pattern and its
    // analysis stay and only the numeric factorization and the solve run again (nested
    // dissection, as a solver refactorized on every edit is built: factor_ordering.h).
    param::DirectionFieldOptions editing;
    editing.ordering = param::FactorOrdering::NestedDissection;
    param::DirectionFieldSolver solver(editing);
    if (!solver.analyze(m.V, m.F, cf)) return 1;
    int edit = 0;
    const double warm = timeIt(std::max(runs, 5), [&] {
      std::vector<int> moved = cf;
      moved[std::size_t(edit % int(cf.size()))] += 1 + edit % 2;  // alternate, so each run is a change
      ++edit;
      return solver.setConstrainedFaces(moved) && bool(solver.solve(dirs));
    });
    row("direction field, one constraint moved", faces, warm, 0, "(edit; refactor + solve)");
  }
  if (want("injective")) {
    // Restoration-like inversion: smooth anisotropic letter scales, 20 text lines of 25
    // points and one pin; cold start, then the pin moves and the solve is warm-started.
    const int n = int(std::lround(std::sqrt(faces * 1.6 / 2)));  // columns of the grid
    const Eigen::MatrixX3d flat = param::test::planarGrid(n, faces / 2 / n, 1.0).V;
    const param::TriangleFrames fr = param::triangleFrames(m.V, m.F);
    Eigen::MatrixX2d truth(flat.rows(), 2);
    for (Eigen::Index v = 0; v < flat.rows(); ++v) {
      truth.row(v) << 1.05 * flat(v, 0) + 2 * std::sin(flat(v, 1) / 30), 0.95 * flat(v, 1) + 2 * std::sin(flat(v, 0) / 40);
    }
    const std::vector<Eigen::Matrix2d> targets = param::mapJacobians(fr, m.F, truth);
    param::FlatConstraints c;
    const int rows = faces / 2 / n;
    for (int line = 0; line < 20; ++line) {
      c.sameV.emplace_back();
      const int r = 2 + line * (rows - 4) / 20;
      for (int i = 0; i < 25; ++i) c.sameV.back().push_back({2 * (r * n + 2 + i * (n - 4) / 25), Eigen::Vector3d(0.3, 0.3, 0.4)});
    }
    c.pinned.push_back({{2 * ((rows / 2) * n + n / 2), Eigen::Vector3d(0.3, 0.3, 0.4)}, Eigen::Vector2d(n / 2.0, rows / 2.0)});
    // Two target sets: the smooth one above (the linear solve is flip-free, the barrier stays
    // inactive), and the same with a reflected disc (u mirrored about the disc's centre line,
    // a fifth of the sheet's height across) so that the linear solve folds that region and the
    // barrier path (flip-free start, barrier Newton, line search) does the work.
    std::vector<Eigen::Matrix2d> reflected = targets;
    const Eigen::Matrix2d mirror = Eigen::Vector2d(-1, 1).asDiagonal();
    const Eigen::RowVector2d disc(n / 3.0, rows / 2.0);
    for (int t = 0; t < faces; ++t) {
      const Eigen::RowVector2d centroid =
          (flat.row(m.F(t, 0)) + flat.row(m.F(t, 1)) + flat.row(m.F(t, 2))).leftCols<2>() / 3.0;
      if ((centroid - disc).norm() < rows / 10.0) reflected[std::size_t(t)] = mirror * targets[std::size_t(t)];
    }
    struct Case {
      const char* cold;
      const char* warm;
      const std::vector<Eigen::Matrix2d>* targets;
    };
    for (const Case& k : {Case{"injective inversion, cold", "injective re-solve, pin moved (warm)", &targets},
                          Case{"injective, reflected disc, cold", "injective, reflected disc, warm", &reflected}}) {
      std::vector<double> cold, warm, coldCpu, warmCpu;  // wall and process CPU seconds
      auto cpuSeconds = [] { return double(std::clock()) / CLOCKS_PER_SEC; };
      int iterations = 0, warmIterations = 0, flipped = 0, substeps = 0;
      std::string failure;
      for (int run = 0; run < runs; ++run) {
        param::InjectiveSolver solver;
        double cpu = cpuSeconds();
        auto start = Clock::now();
        if (!solver.analyze(m.V, m.F, c)) return 1;
        auto r = solver.solve(*k.targets);
        if (!r) {
          // A refusal is the solver's documented answer (never a folded map): report it and
          // how long it took, and go on with the table.
          cold.push_back(std::chrono::duration<double>(Clock::now() - start).count());
          failure = r.error().message;
          break;
        }
        cold.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        coldCpu.push_back(cpuSeconds() - cpu);
        iterations = r->report.iterations;
        flipped = r->linearFlipped;
        substeps = r->substeps;
        param::FlatConstraints moved = c;
        moved.pinned[0].uv += Eigen::Vector2d(0.7, 0.4);
        cpu = cpuSeconds();
        start = Clock::now();
        if (!solver.setConstraints(moved)) return 1;
        auto w = solver.solveFrom(r->uv, *k.targets);
        if (!w) {
          std::fprintf(stderr, "bench_param: injective warm failed: %s\n", w.error().message.c_str());
          return 1;
        }
        warm.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        warmCpu.push_back(cpuSeconds() - cpu);
        warmIterations = w->report.iterations;
      }
      if (!failure.empty()) {
        row(k.cold, faces, median(cold), 0, "FAILED (see notes)");
        notes.push_back(std::string(k.cold) + ": the solver refused: " + failure);
        continue;
      }
      row(k.cold, faces, median(cold), 0, "<= 0.5");
      row(k.warm, faces, median(warm), 0, "<= 0.050");
      notes.push_back(std::string(k.cold) + ": " + std::to_string(iterations) + " Newton iterations, " +
                      std::to_string(substeps) + " constraint sub-steps, the linear solve folded " +
                      std::to_string(flipped) + " triangles; warm: " + std::to_string(warmIterations) +
                      " Newton iterations; CPU medians: cold " + std::to_string(median(coldCpu)) + " s, warm " +
                      std::to_string(median(warmCpu)) + " s");
    }
  }
  std::printf("\n");
  for (const std::string& note : notes) std::printf("(%s)\n", note.c_str());
  return 0;
}
