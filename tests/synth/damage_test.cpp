// The damage presets: isometric where they should be, non-conformal where fire shrank the sheet,
// injective, reproducible from the seed; and the sheet mesh built from them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "recto/mesh/topology.h"
#include "recto/synth/camera.h"
#include "recto/synth/damage.h"
#include "recto/synth/sheet_mesh.h"

namespace recto::synth {
namespace {

mesh::TriangleMesh sheetFor(Preset preset, std::uint64_t seed, int triangles = 4000) {
  DamageOptions o;
  o.preset = preset;
  const DamageModel damage(o, seed);
  SheetMeshOptions m;
  m.targetTriangles = triangles;
  m.threads = 2;
  auto sheet = makeSheetMesh(damage, m, seed);
  RECTO_CHECK(sheet.isOk(), "makeSheetMesh failed");
  return *sheet;
}

double nonConformalFraction(const mesh::TriangleMesh& s, double ratio) {
  const Eigen::VectorXd& a = s.faceScalars.at(kStretchMax);
  const Eigen::VectorXd& b = s.faceScalars.at(kStretchMin);
  int n = 0;
  for (Eigen::Index f = 0; f < a.size(); ++f) n += a(f) > ratio * b(f) ? 1 : 0;
  return double(n) / double(a.size());
}

TEST(Damage, PresetNamesRoundTrip) {
  for (Preset p : {Preset::Flat, Preset::Curled, Preset::Shrunk, Preset::Crumpled}) EXPECT_EQ(parsePreset(presetName(p)), p);
  EXPECT_FALSE(parsePreset("burnt").has_value());
  DamageOptions bad;
  bad.minShrink = 0.05;
  EXPECT_FALSE(bad.Check().isOk());
}

TEST(Damage, FlatAndCurledAreIsometric) {
  for (Preset p : {Preset::Flat, Preset::Curled}) {
    const mesh::TriangleMesh s = sheetFor(p, 11);
    EXPECT_NEAR(s.faceScalars.at(kStretchMax).maxCoeff(), 1.0, 0.01) << presetName(p);
    EXPECT_NEAR(s.faceScalars.at(kStretchMin).minCoeff(), 1.0, 0.01) << presetName(p);
    EXPECT_EQ(nonConformalFraction(s, 1.02), 0.0);
    EXPECT_EQ(mesh::checkDisc(s.F, int(s.V.rows())).isOk(), true) << "an intact page is a disc";
  }
  const mesh::TriangleMesh curled = sheetFor(Preset::Curled, 11);
  EXPECT_GT(curled.V.col(2).maxCoeff() - curled.V.col(2).minCoeff(), 20.0) << "the curled sheet must bend";
}

TEST(Damage, ShrunkAndCrumpledAreNotConformal) {
  for (Preset p : {Preset::Shrunk, Preset::Crumpled}) {
    const mesh::TriangleMesh s = sheetFor(p, 5);
    EXPECT_GT(nonConformalFraction(s, 1.1), 0.2) << presetName(p);
    EXPECT_GT(nonConformalFraction(s, 1.3), 0.02) << presetName(p);
    EXPECT_GT(s.faceScalars.at(kStretchMin).minCoeff(), 0.3) << presetName(p);
    // Lengths shrink: the sheet covers clearly less area than the page.
    const double area = mesh::faceAreas(s.V, s.F).sum();
    EXPECT_LT(area, 0.9 * 300 * 390) << presetName(p);
  }
  const mesh::TriangleMesh shrunk = sheetFor(Preset::Shrunk, 5);
  EXPECT_LT(shrunk.V.col(2).maxCoeff() - shrunk.V.col(2).minCoeff(), 15.0) << "shrunk is nearly flat";
  // The shrink map is injective: every face keeps its orientation in the table plane.
  const Eigen::MatrixX3d n = mesh::faceNormals(shrunk.V, shrunk.F);
  EXPECT_GT(n.col(2).minCoeff(), 0.0);
}

TEST(Damage, SameSeedSameDamageOtherSeedOther) {
  DamageOptions o;
  const DamageModel a(o, 42), b(o, 42), c(o, 43);
  const Eigen::Vector2d p(40, 300);
  EXPECT_EQ(a.deform(p), b.deform(p));
  EXPECT_GT((a.deform(p) - c.deform(p)).norm(), 1e-3);
  const mesh::TriangleMesh s1 = sheetFor(Preset::Crumpled, 42, 2000), s2 = sheetFor(Preset::Crumpled, 42, 2000);
  EXPECT_EQ(s1.V, s2.V);
  EXPECT_EQ(s1.F, s2.F);
}

TEST(Damage, HolesAndNotchesRemoveMaterial) {
  DamageOptions o;
  o.preset = Preset::Shrunk;
  const DamageModel d(o, 3);
  int missing = 0, total = 0;
  for (double y = 1; y < 390; y += 2) {
    for (double x = 1; x < 300; x += 2) {
      ++total;
      missing += d.hasMaterial({x, y}) ? 0 : 1;
    }
  }
  EXPECT_GT(missing, total / 100);
  EXPECT_LT(missing, total / 4);
  const mesh::TriangleMesh s = sheetFor(Preset::Shrunk, 3);
  const mesh::TopologySummary t = mesh::describeTopology(s.F, int(s.V.rows()));
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.nonManifoldVertices, 0);
  EXPECT_EQ(t.genus, 0);
}

TEST(Camera, ProjectionJacobianMatchesFiniteDifferences) {
  Camera c;
  c.width = 1600;
  c.height = 1067;
  c.f = 2000;
  c.cx = 805;
  c.cy = 530;
  c.k1 = -0.04;
  c.k2 = 0.01;
  c.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  c.t = Eigen::Vector3d(10, -20, 600);
  const Eigen::Vector3d X(30, 40, 5);
  const Eigen::Matrix<double, 2, 3> J = c.projectionJacobian(X);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d h = Eigen::Vector3d::Unit(k) * 1e-4;
    const Eigen::Vector2d fd = (*c.project(X + h) - *c.project(X - h)) / 2e-4;
    EXPECT_NEAR((fd - J.col(k)).norm(), 0.0, 1e-4);
  }
  const Eigen::Vector2d u(0.31, -0.22);
  EXPECT_NEAR((c.undistort(c.distort(u)) - u).norm(), 0.0, 1e-12);
  const Eigen::Vector2d px = *c.project(X);
  EXPECT_NEAR(c.rayDirection(px).dot((X - c.centre()).normalized()), 1.0, 1e-12);
}

}  // namespace
}  // namespace recto::synth
