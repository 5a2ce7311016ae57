// Meshing and clean-up against the synthetic truth: what dense stereo will produce — the true
// sheet sampled densely with noise and outliers, the dark velvet table around it and a
// checker-sized card — meshed and cleaned must give back the sheet alone.
#include "recto/reconstruct/sheet_cleanup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <tuple>
#include <unordered_map>

#include <Eigen/Geometry>

#include "recto/core/child_process.h"
#include "recto/reconstruct/surface_mesher.h"
#include "recto/synth/damage.h"
#include "recto/synth/sheet_mesh.h"
#include "plane_scene.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {

// Distance from points to a triangle mesh through a uniform grid of its triangles' boxes.
class MeshDistance {
 public:
  MeshDistance(const mesh::TriangleMesh& m, double cell) : m_(m), cell_(cell) {
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      Eigen::Vector3d lo = m.V.row(m.F(f, 0)).transpose(), hi = lo;
      for (int k = 1; k < 3; ++k) lo = lo.cwiseMin(m.V.row(m.F(f, k)).transpose()), hi = hi.cwiseMax(m.V.row(m.F(f, k)).transpose());
      const Eigen::Vector3i a = cellOf(lo), b = cellOf(hi);
      for (int x = a.x(); x <= b.x(); ++x)
        for (int y = a.y(); y <= b.y(); ++y)
          for (int z = a.z(); z <= b.z(); ++z) grid_[key({x, y, z})].push_back(int(f));
    }
  }
  // Distance to the nearest triangle within one cell ring (else cell_ is returned).
  double operator()(const Eigen::Vector3d& p) const {
    double best = cell_;
    const Eigen::Vector3i c = cellOf(p);
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z) {
          auto it = grid_.find(key(c + Eigen::Vector3i(x, y, z)));
          if (it == grid_.end()) continue;
          for (int f : it->second) best = std::min(best, triangleDistance(p, f));
        }
    return best;
  }

 private:
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const { return (p / cell_).array().floor().cast<int>(); }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (std::int64_t(c.x() + 100000) * 200000 + (c.y() + 100000)) * 200000 + (c.z() + 100000);
  }
  double triangleDistance(const Eigen::Vector3d& p, int f) const {
    const Eigen::Vector3d a = m_.V.row(m_.F(f, 0)).transpose(), b = m_.V.row(m_.F(f, 1)).transpose(),
                          c = m_.V.row(m_.F(f, 2)).transpose();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.squaredNorm() > 0) {
      const Eigen::Vector3d q = p - n.dot(p - a) / n.squaredNorm() * n;
      const double u = (c - b).cross(q - b).dot(n), v = (a - c).cross(q - c).dot(n), w = (b - a).cross(q - a).dot(n);
      if (u >= 0 && v >= 0 && w >= 0) return (p - q).norm();
    }
    auto seg = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& t) {
      const double l = (t - s).squaredNorm();
      const double h = l > 0 ? std::clamp((p - s).dot(t - s) / l, 0.0, 1.0) : 0.0;
      return (p - (s + h * (t - s))).norm();
    };
    return std::min({seg(a, b), seg(b, c), seg(c, a)});
  }
  const mesh::TriangleMesh& m_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> grid_;
};

// Area-weighted samples of a mesh with their face normals.
void sampleSurface(const mesh::TriangleMesh& m, int n, std::mt19937& rng, std::vector<Eigen::Vector3d>& points,
                   std::vector<Eigen::Vector3d>* normals) {
  const Eigen::VectorXd area = mesh::faceAreas(m.V, m.F);
  const Eigen::MatrixX3d fn = mesh::faceNormals(m.V, m.F);
  std::discrete_distribution<int> face(area.data(), area.data() + area.size());
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    const int f = face(rng);
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    points.push_back(((1 - a - b) * m.V.row(m.F(f, 0)) + a * m.V.row(m.F(f, 1)) + b * m.V.row(m.F(f, 2))).transpose());
    if (normals != nullptr) normals->push_back(fn.row(f).transpose());
  }
}

struct Scene {
  mesh::TriangleMesh truth;
  mesh::TriangleMesh cloud;
  Eigen::Vector3d checkerCentre;
};

// The true sheet of `preset`, sampled at about `spacing` mm with 0.1 mm noise and 0.3 %
// outliers, the table at 1 mm around it and a 118 × 82 × 0.8 mm card beside it; points within
// `gapRadius` of the sheet's centre are left out (a gap in the data).
Scene makeScene(synth::Preset preset, int holes, std::uint64_t seed, double gapRadius) {
  synth::DamageOptions d;
  d.preset = preset;
  d.holes = holes;
  const synth::DamageModel damage(d, seed);
  synth::SheetMeshOptions so;
  so.targetTriangles = 20000;
  so.threads = 2;
  Scene s;
  s.truth = synth::makeSheetMesh(damage, so, seed).value();
  std::mt19937 rng{static_cast<std::uint32_t>(seed)};
  std::normal_distribution<double> noise(0.0, 0.1);
  std::uniform_real_distribution<double> u(0, 1);
  const double area = mesh::faceAreas(s.truth.V, s.truth.F).sum();
  const double spacing = 0.55;
  std::vector<Eigen::Vector3d> P, N;
  std::vector<Eigen::Vector3i> C;
  std::vector<Eigen::Vector3d> sp, sn;
  sampleSurface(s.truth, int(area / (spacing * spacing)), rng, sp, &sn);
  const Eigen::Vector3d lo = s.truth.V.colwise().minCoeff().transpose(), hi = s.truth.V.colwise().maxCoeff().transpose();
  const Eigen::Vector3d mid = (lo + hi) / 2;
  for (std::size_t i = 0; i < sp.size(); ++i) {
    if ((sp[i] - mid).head<2>().norm() < gapRadius) continue;
    Eigen::Vector3d p = sp[i] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (u(rng) < 0.003) p += sn[i] * (2 + 6 * u(rng));  // outliers off the surface
    P.push_back(p), N.push_back(sn[i]), C.emplace_back(190, 170, 140);
  }
  // Occupancy of the sheet seen from above, 2 mm cells: no table points under it.
  std::unordered_map<std::int64_t, char> under;
  auto cell2 = [](double x, double y) { return std::int64_t(std::floor(x / 2) + 5000) * 10000 + std::int64_t(std::floor(y / 2) + 5000); };
  for (const auto& p : sp) under[cell2(p.x(), p.y())] = 1;
  s.checkerCentre = Eigen::Vector3d(hi.x() + 30 + 41, mid.y(), 0.8);
  auto onChecker = [&](double x, double y) {
    return std::abs(x - s.checkerCentre.x()) < 41 && std::abs(y - s.checkerCentre.y()) < 59;
  };
  for (double x = lo.x() - 40; x < hi.x() + 140; x += 1.0) {
    for (double y = lo.y() - 40; y < hi.y() + 40; y += 1.0) {
      const double jx = x + 0.5 * u(rng), jy = y + 0.5 * u(rng);
      if (under.count(cell2(jx, jy)) != 0 || onChecker(jx, jy)) continue;
      P.emplace_back(jx, jy, noise(rng)), N.emplace_back(0, 0, 1), C.emplace_back(8, 7, 9);
    }
  }
  // The card: its top face in patch colours (on a black border), 0.55 mm spacing.
  for (double x = -41; x < 41; x += spacing) {
    for (double y = -59; y < 59; y += spacing) {
      P.push_back(s.checkerCentre + Eigen::Vector3d(x, y, noise(rng)));
      N.emplace_back(0, 0, 1);
      const int patch = int((x + 41) / 20) * 7 + int((y + 59) / 20);
      C.emplace_back(60 + (patch * 53) % 190, 60 + (patch * 97) % 190, 60 + (patch * 31) % 190);
    }
  }
  s.cloud.V.resize(Eigen::Index(P.size()), 3);
  s.cloud.N.resize(Eigen::Index(P.size()), 3);
  s.cloud.C.resize(Eigen::Index(P.size()), 3);
  for (std::size_t i = 0; i < P.size(); ++i) {
    s.cloud.V.row(Eigen::Index(i)) = P[i].transpose();
    s.cloud.N.row(Eigen::Index(i)) = N[i].transpose();
    s.cloud.C.row(Eigen::Index(i)) = C[i].cast<std::uint8_t>().transpose();
  }
  return s;
}

struct Comparison {
  double rms = 0, worst = 0, covered = 0;
};

Comparison compare(const mesh::TriangleMesh& result, const mesh::TriangleMesh& truth) {
  Comparison c;
  const MeshDistance toTruth(truth, 5.0), toResult(result, 5.0);
  std::mt19937 rng(5);
  std::vector<Eigen::Vector3d> onResult, onTruth;
  sampleSurface(result, 30000, rng, onResult, nullptr);
  sampleSurface(truth, 30000, rng, onTruth, nullptr);
  double sq = 0;
  for (const auto& p : onResult) {
    const double d = toTruth(p);
    sq += d * d;
    c.worst = std::max(c.worst, d);
  }
  c.rms = std::sqrt(sq / double(onResult.size()));
  int within = 0;
  for (const auto& p : onTruth) within += toResult(p) <= 1.0;
  c.covered = double(within) / double(onTruth.size());
  return c;
}

class SheetChain : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!programAvailable("colmap")) GTEST_SKIP() << "colmap is not installed";
  }
  Result<SheetCleanupResult> meshAndClean(const Scene& s, int target, bool giveCheckerCorners = false) {
    SurfaceMeshOptions mo;
    mo.threads = 2;
    auto surface = meshPointCloud(s.cloud, dir_.path(), mo);
    if (!surface) return surface.error();
    SheetCleanupOptions co;
    co.targetTriangles = target;
    if (giveCheckerCorners) {
      for (const auto& [dx, dy] : {std::pair{-41.0, -59.0}, {41.0, -59.0}, {41.0, 59.0}, {-41.0, 59.0}}) {
        co.checkerCorners.push_back(s.checkerCentre + Eigen::Vector3d(dx, dy, 0));
      }
    }
    return cleanUpSheet(surface->mesh, co);
  }
  recto::test::TempDir dir_;
};

TEST_F(SheetChain, FlatSheetWithAGapBecomesOneDiscOnTheTruth) {
  const Scene s = makeScene(synth::Preset::Shrunk, 0, 4, 0.8);
  auto result = meshAndClean(s, 30000);
  ASSERT_TRUE(result.isOk()) << result.error().message;
  const auto& sheet = result->sheet;
  const auto& report = result->report;
  const Comparison c = compare(sheet, s.truth);
  std::cout << "shrunk, no holes: " << sheet.F.rows() << " triangles, RMS " << c.rms << " mm, worst " << c.worst
            << " mm, covered " << 100 * c.covered << " %; table faces " << report.tableFaces << ", stray components "
            << report.strayComponents << ", holes filled " << report.holesFilled << "\n";
  EXPECT_TRUE(mesh::checkDisc(sheet.F, int(sheet.V.rows())).isOk())
      << mesh::checkDisc(sheet.F, int(sheet.V.rows())).error().message;
  EXPECT_TRUE(report.disc);
  EXPECT_LT(c.rms, 0.2);
  EXPECT_GT(c.covered, 0.95);
  EXPECT_LT(c.worst, 2.0);  // no table, no card
  EXPECT_NEAR(double(sheet.F.rows()), 30000.0, 3000.0);
  EXPECT_GT(report.tableFaces, 0);
  EXPECT_GE(report.strayComponents, 1);  // the card
  EXPECT_NEAR(report.table.normal.z(), 1.0, 1e-3);
  EXPECT_NEAR(report.table.offset, 0.0, 0.1);
}

TEST_F(SheetChain, RealHolesStayHoles) {
  const Scene s = makeScene(synth::Preset::Shrunk, 2, 4, 0.0);
  const auto truthLoops = mesh::boundaryLoops(s.truth.F, int(s.truth.V.rows())).size();
  ASSERT_EQ(truthLoops, 3u);
  auto result = meshAndClean(s, 20000, true);
  ASSERT_TRUE(result.isOk()) << result.error().message;
  const auto& sheet = result->sheet;
  const auto& t = result->report.topology;
  EXPECT_GT(result->report.checkerFaces, 0);  // removed over the given card, not as a stray piece
  std::cout << "shrunk, 2 holes: boundary loops " << t.boundaryLoops << ", genus " << t.genus << ", kept "
            << result->report.holesKept << ", filled " << result->report.holesFilled << "\n";
  EXPECT_EQ(t.boundaryLoops, 3);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(result->report.holesKept, 2);
  const Comparison c = compare(sheet, s.truth);
  EXPECT_LT(c.rms, 0.2);
  EXPECT_GT(c.covered, 0.95);
}

TEST(SheetCleanup, SplitsBowTiesAndCutsAHandle) {
  // Two triangles sharing only vertex 0: a bow tie.
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 3, 4;
  const SplitMesh split = splitAlongEdges(F, 5, {});
  EXPECT_EQ(split.source.size(), 6u);
  EXPECT_TRUE(mesh::nonManifoldVertices(split.F, 6).empty());
  // A torus grid (genus 1) with a square hole: one cut must leave genus 0.
  const int n = 8;
  mesh::TriangleMesh torus;
  torus.V.resize(n * n, 3);
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / n;
      torus.V.row(i * n + j) << (3 + std::cos(b)) * std::cos(a), (3 + std::cos(b)) * std::sin(a), std::sin(b);
      if (i == 0 && j == 0) continue;  // the hole
      const int v00 = i * n + j, v10 = ((i + 1) % n) * n + j, v01 = i * n + (j + 1) % n,
                v11 = ((i + 1) % n) * n + (j + 1) % n;
      faces.emplace_back(v00, v10, v11);
      faces.emplace_back(v00, v11, v01);
    }
  }
  torus.F.resize(Eigen::Index(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) torus.F.row(Eigen::Index(i)) = faces[i].transpose();
  ASSERT_EQ(mesh::describeTopology(torus.F, int(torus.V.rows())).genus, 1);
  // Bright, so that no part of it is taken for the dark table.
  torus.C.setConstant(torus.V.rows(), 3, std::uint8_t(200));
  SheetCleanupOptions o;
  o.targetTriangles = 0;
  o.maxFilledHolePerimeterEdges = 0;  // keep the hole
  auto r = cleanUpSheet(torus, o);
  ASSERT_TRUE(r.isOk()) << r.error().message;
  EXPECT_EQ(r->report.handlesCut, 1);
  EXPECT_EQ(r->report.topology.genus, 0);
  EXPECT_EQ(r->report.topology.components, 1);
  o.cutHandles = false;
  EXPECT_FALSE(cleanUpSheet(torus, o).isOk());
}

// Appends `piece`'s vertices and faces to `all` (colours and normals are the caller's).
void appendMesh(mesh::TriangleMesh& all, const mesh::TriangleMesh& piece) {
  const auto offset = int(all.V.rows());
  all.V.conservativeResize(all.V.rows() + piece.V.rows(), 3);
  all.V.bottomRows(piece.V.rows()) = piece.V;
  all.F.conservativeResize(all.F.rows() + piece.F.rows(), 3);
  all.F.bottomRows(piece.F.rows()) = piece.F.array() + offset;
}

TEST(SheetCleanup, ReportsTheAreaOfTheLargestPieceItDrops) {
  // A 40 × 40 mm sheet, a 20 × 20 mm flap not joined to it (10 mm above, off to the side) and a
  // 10 × 10 mm scrap, all bright: the sheet stays, and the report gives both areas exactly.
  mesh::TriangleMesh all = test::planeGrid(20, 40.0);
  for (const auto& [size, z, x0] : {std::tuple{10.0, 0.0, -20.0}, std::tuple{20.0, 10.0, 50.0}}) {
    appendMesh(all, test::planeGrid(10, size, z, x0));
  }
  all.N = mesh::vertexNormals(all.V, all.F);
  all.C.setConstant(all.V.rows(), 3, std::uint8_t(200));
  SheetCleanupOptions o;
  o.targetTriangles = 0;
  auto r = cleanUpSheet(all, o);
  ASSERT_TRUE(r.isOk()) << r.error().message;
  EXPECT_EQ(r->report.strayComponents, 2);
  EXPECT_NEAR(r->report.sheetArea, 1600.0, 1e-9);
  EXPECT_NEAR(r->report.largestStrayArea, 400.0, 1e-9);
  EXPECT_NEAR(mesh::faceAreas(r->sheet.V, r->sheet.F).sum(), 1600.0, 1e-9);
  // 25 % of the sheet: a notice, which without a table and checker corners may be either.
  const std::string notice = strayPieceNotice(r->report, o, "mm");
  EXPECT_NE(notice.find("400 mm² (25.0 % of the sheet)"), std::string::npos) << notice;
  EXPECT_NE(notice.find("colour checker"), std::string::npos) << notice;
  // With both found, the piece is parchment: the notice says which photographs would join it.
  // (A flap's visible side is its back; the bend's outside meets the table, not the sheet.)
  SheetCleanupReport found = r->report;
  found.table.inliers = 1000;
  SheetCleanupOptions withCorners = o;
  withCorners.checkerCorners = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0),
                                Eigen::Vector3d(0, 1, 0)};
  EXPECT_NE(strayPieceNotice(found, withCorners, "mm").find("look in there"), std::string::npos);
  // Under the share, nothing to say.
  withCorners.noticeStrayShare = 0.3;
  EXPECT_EQ(strayPieceNotice(found, withCorners, "mm"), "");
}

TEST(SheetCleanup, TheTableIsThePlaneUnderTheSheetNotItsDarkMargin) {
  // Velvet with few points: a dark 100 × 100 mm table (2401 vertices, a quarter of the dark
  // ones) at z = 0, and over it a sheet at z = 5 whose burnt margin, a dark ring 13 mm wide, is
  // flat and holds almost three times as many dark vertices; inside the margin the sheet sags
  // to z = 2. The plane with most dark vertices is the margin's, but the table lies under it:
  // the table is the plane at z = 0, and the whole sheet stays.
  mesh::TriangleMesh all = test::planeGrid(120, 100.0, 5.0);
  const auto sheetVertices = all.V.rows();
  all.C.setConstant(sheetVertices, 3, std::uint8_t(200));
  int dark = 0;
  for (Eigen::Index v = 0; v < sheetVertices; ++v) {
    const double x = all.V(v, 0), y = all.V(v, 1);
    const double inset = std::min({x, y, 100 - x, 100 - y});
    if (inset < 13) {
      all.C.row(v).setConstant(std::uint8_t(30));
      ++dark;
    } else {
      all.V(v, 2) = 5 - 3 * std::sin(M_PI * (x - 13) / 74) * std::sin(M_PI * (y - 13) / 74);
    }
  }
  const mesh::TriangleMesh table = test::planeGrid(48, 100.0, 0.0);
  ASSERT_GT(dark, 2.5 * double(table.V.rows()));
  const auto sheetFaces = all.F.rows();
  appendMesh(all, table);
  all.C.conservativeResize(all.V.rows(), 3);
  all.C.bottomRows(table.V.rows()).setConstant(std::uint8_t(20));
  all.N = mesh::vertexNormals(all.V, all.F);

  const double h = 100.0 / 120;
  auto plane = fitTablePlane(all, h, {});
  ASSERT_TRUE(plane.isOk()) << plane.error().message;
  EXPECT_GT(plane->normal.z(), 0.999);
  EXPECT_NEAR(plane->offset, 0.0, 0.05);
  SheetCleanupOptions o;
  o.targetTriangles = 0;
  auto r = cleanUpSheet(all, o);
  ASSERT_TRUE(r.isOk()) << r.error().message;
  EXPECT_EQ(r->report.tableFaces, table.F.rows());
  EXPECT_EQ(r->sheet.F.rows(), sheetFaces);
  // Without the rule, the margin's plane was taken: the sheet lost its margin and its sag.
  TablePlaneOptions anyPlane;
  anyPlane.maxUnderShare = 1e9;
  auto margin = fitTablePlane(all, h, anyPlane);
  ASSERT_TRUE(margin.isOk()) << margin.error().message;
  EXPECT_NEAR(std::abs(margin->offset), 5.0, 0.05);
}

TEST(SheetCleanup, WhenNoPlaneCarriesEverythingTheTableIsThePlaneWithMostInliers) {
  // Two dark planes: 3721 vertices at z = 0 and 729 at z = −10 (16 % of the dark vertices,
  // under the 20 % a table must hold). The upper plane has almost a fifth of its inliers' count
  // under it, nearly twice the 10 % the rule allows, and the lower one is too small to be the
  // table: no plane passes, and the fit falls back to the plane with most inliers instead of
  // finding none.
  mesh::TriangleMesh all = test::planeGrid(60, 100.0, 0.0);
  const mesh::TriangleMesh lower = test::planeGrid(26, 100.0, -10.0);
  appendMesh(all, lower);
  all.C.setConstant(all.V.rows(), 3, std::uint8_t(20));
  all.N = mesh::vertexNormals(all.V, all.F);
  const TablePlaneOptions options;
  ASSERT_GT(double(lower.V.rows()), 1.5 * options.maxUnderShare * double(all.V.rows() - lower.V.rows()));
  ASSERT_LT(double(lower.V.rows()), options.minInlierFraction * double(all.V.rows()));
  auto plane = fitTablePlane(all, 100.0 / 60, options);
  ASSERT_TRUE(plane.isOk()) << plane.error().message;
  EXPECT_GT(plane->normal.z(), 0.999);
  EXPECT_NEAR(plane->offset, 0.0, 0.05);
  EXPECT_EQ(plane->inliers, all.V.rows() - lower.V.rows());
}

TEST(SheetCleanup, BadInputIsAClearError) {
  mesh::TriangleMesh empty;
  EXPECT_EQ(cleanUpSheet(empty, {}).error().code, ErrorCode::BadInput);
  mesh::TriangleMesh broken;
  broken.V = Eigen::MatrixX3d::Zero(3, 3);
  broken.F.resize(1, 3);
  broken.F << 0, 1, 7;
  EXPECT_EQ(cleanUpSheet(broken, {}).error().code, ErrorCode::BadInput);
  // A dark plane only: nothing but the table.
  mesh::TriangleMesh plane;
  const int n = 30;
  plane.V.resize(n * n, 3);
  plane.C.resize(n * n, 3);
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      plane.V.row(i * n + j) << i, j, 0;
      plane.C.row(i * n + j) << 5, 5, 5;
      if (i + 1 < n && j + 1 < n) {
        faces.emplace_back(i * n + j, (i + 1) * n + j, (i + 1) * n + j + 1);
        faces.emplace_back(i * n + j, (i + 1) * n + j + 1, i * n + j + 1);
      }
    }
  }
  plane.F.resize(Eigen::Index(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) plane.F.row(Eigen::Index(i)) = faces[i].transpose();
  auto r = cleanUpSheet(plane, {});
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.error().message.find("table"), std::string::npos);
}

}  // namespace
}  // namespace recto::reconstruct
