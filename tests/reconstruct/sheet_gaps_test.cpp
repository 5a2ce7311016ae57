// Data gaps against the synthetic truth: a gap cut into a synthetic folio's true sheet, seen
// by its true cameras in its own photographs, must be closed close to the surface that was cut
// away, while the holes burnt into the sheet (the table shows through them) stay open.
#include "recto/reconstruct/sheet_gaps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "dense_truth.h"
#include "recto/mesh/mesh_io.h"
#include "recto/mesh/topology.h"
#include "recto/reconstruct/colmap_model.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {
namespace fs = std::filesystem;

TEST(DataGaps, AGapCutIntoTheTrueSheetIsClosedAndTheBurntHolesStay) {
  const recto::test::TempDir dir;
  const fs::path set = dir.path() / "folio";
  auto synth = recto::test::runProcess(recto::test::rectoCli(), {"synth", "--preset", "crumpled", "--seed", "5", "--out", set.string(),
                                                   "--images", "12", "--width", "800", "--triangles", "20000"});
  ASSERT_EQ(synth.exitCode, 0) << synth.err;
  auto truth = mesh::readPly(set / "truth" / "mesh.ply");
  ASSERT_TRUE(truth) << truth.error().message;
  auto model = readColmapModel(set / "truth");
  ASSERT_TRUE(model) << model.error().message;
  const int burnt = int(mesh::boundaryLoops(truth->F, int(truth->V.rows())).size()) - 1;
  ASSERT_GE(burnt, 1) << "the crumpled preset burns holes into the sheet";

  // The gap: the faces within 6 mm of the vertex farthest from every boundary of the sheet.
  std::vector<int> boundary;
  for (const auto& loop : mesh::boundaryLoops(truth->F, int(truth->V.rows()))) boundary.insert(boundary.end(), loop.begin(), loop.end());
  Eigen::Index centre = 0;
  double farthest = 0;
  for (Eigen::Index v = 0; v < truth->V.rows(); v += 7) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int b : boundary) nearest = std::min(nearest, (truth->V.row(v) - truth->V.row(b)).norm());
    if (nearest > farthest) {
      farthest = nearest;
      centre = v;
    }
  }
  mesh::TriangleMesh cut = *truth;
  std::vector<Eigen::RowVector3i> kept;
  for (Eigen::Index f = 0; f < truth->F.rows(); ++f) {
    const Eigen::RowVector3d c = (truth->V.row(truth->F(f, 0)) + truth->V.row(truth->F(f, 1)) + truth->V.row(truth->F(f, 2))) / 3;
    if ((c - truth->V.row(centre)).norm() > 6.0) kept.push_back(truth->F.row(f));
  }
  cut.F.resize(Eigen::Index(kept.size()), 3);
  for (std::size_t k = 0; k < kept.size(); ++k) cut.F.row(Eigen::Index(k)) = kept[k];
  ASSERT_EQ(int(mesh::boundaryLoops(cut.F, int(cut.V.rows())).size()), burnt + 2);
  // What a flat fill would miss by: the centroid of the gap's outline, against the truth.
  const test::MeshDistance toTruth(truth->V, truth->F, 5.0);
  double flatMiss = 0;
  for (const auto& loop : mesh::boundaryLoops(cut.F, int(cut.V.rows()))) {
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int v : loop) c += cut.V.row(v) / double(loop.size());
    if ((c - truth->V.row(centre)).norm() < 6.0) flatMiss = toTruth.distance(c.transpose());
  }

  auto report = closeDataGaps(cut, model->cameras, set / "images", DataGapOptions{}, JobContext::none());
  ASSERT_TRUE(report) << report.error().message;
  std::cout << "holes " << report->holes << ": closed " << report->closed << ", see-through " << report->seeThrough
            << ", unseen " << report->unseen << ", folded " << report->folded << ", " << report->addedFaces
            << " faces added\n";
  EXPECT_EQ(report->holes, burnt + 1);
  EXPECT_EQ(report->closed, 1);
  EXPECT_EQ(report->seeThrough, burnt);
  EXPECT_EQ(report->folded, 0);
  EXPECT_EQ(int(mesh::boundaryLoops(cut.F, int(cut.V.rows())).size()), burnt + 1);
  // The patch lies on the surface that was cut away, nearer than a flat fill and within the
  // issue's 1 mm.
  double worst = 0, sum = 0;
  int samples = 0;
  for (Eigen::Index f = Eigen::Index(kept.size()); f < cut.F.rows(); ++f) {
    for (const Eigen::Vector3d& w : {Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3), Eigen::Vector3d(0.6, 0.2, 0.2),
                                     Eigen::Vector3d(0.2, 0.6, 0.2), Eigen::Vector3d(0.2, 0.2, 0.6)}) {
      const Eigen::Vector3d p = w(0) * cut.V.row(cut.F(f, 0)) + w(1) * cut.V.row(cut.F(f, 1)) + w(2) * cut.V.row(cut.F(f, 2));
      const double d = toTruth.distance(p);
      worst = std::max(worst, d);
      sum += d;
      ++samples;
    }
  }
  std::cout << "patch: " << cut.F.rows() - Eigen::Index(kept.size()) << " faces, " << cut.V.rows() - truth->V.rows()
            << " new vertices; its surface from the truth: mean " << sum / samples << " mm, farthest " << worst
            << " mm (a flat fill's centre: " << flatMiss << " mm)\n";
  EXPECT_GT(cut.V.rows(), truth->V.rows());
  EXPECT_LT(worst, 1.0);
  EXPECT_LT(sum / samples, 0.3);
  EXPECT_EQ(cut.N.rows(), cut.V.rows());

  // A photograph that cannot be read is a clear error, and the sheet stays as it was.
  mesh::TriangleMesh again = *truth;
  again.F = cut.F.topRows(Eigen::Index(kept.size()));
  auto missing = closeDataGaps(again, model->cameras, dir.path() / "nowhere", DataGapOptions{}, JobContext::none());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::BadInput);
  EXPECT_NE(missing.error().message.find("cannot read photograph"), std::string::npos) << missing.error().message;
  EXPECT_EQ(again.F.rows(), Eigen::Index(kept.size()));
}

}  // namespace
}  // namespace recto::reconstruct
