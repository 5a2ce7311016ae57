// recto-cli quality on an analytic scene: a 200 mm square sheet under a frontal camera.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "plane_scene.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/colmap_model.h"
#include "test_support.h"

namespace recto::quality {
namespace {
namespace fs = std::filesystem;

TEST(QualityCli, WritesPerVertexDpiThatMatchesTheAnalyticValue) {
  test::TempDir dir;
  mesh::TriangleMesh sheet = reconstruct::test::planeGrid(40, 200.0);
  sheet.N.resize(0, 3);
  ASSERT_TRUE(mesh::writePly(dir / "sheet.ply", sheet).isOk());
  reconstruct::SparseModel model;
  // f = 6000 px at 500 mm: 12 px/mm = 304.8 DPI on the axis, less towards the corners.
  model.cameras.push_back(reconstruct::test::lookAt({100, 100, 500}, {100, 100, 0}, 6000, 6000, 6000));
  ASSERT_TRUE(reconstruct::writeColmapModelText(dir / "model", model).isOk());

  auto r = test::runProcess(test::rectoCli(), {"quality", "--mesh", (dir / "sheet.ply").string(), "--cameras",
                                               (dir / "model").string(), "--out", (dir / "q").string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto maps = mesh::readPly(dir / "q" / "quality.ply");
  ASSERT_TRUE(maps.isOk()) << maps.error().message;
  ASSERT_EQ(maps->V.rows(), sheet.V.rows());
  EXPECT_LT((maps->V - sheet.V).cwiseAbs().maxCoeff(), 1e-4) << "same vertices in the same order";
  const Eigen::VectorXd& dpi = maps->vertexScalars.at("dpi");
  const Eigen::VectorXd& anisotropy = maps->vertexScalars.at("anisotropy");
  for (Eigen::Index v = 0; v < sheet.V.rows(); ++v) {
    const Eigen::Vector3d p = sheet.V.row(v);
    if (std::isnan(dpi(v))) continue;  // the eroded border ring
    // A pinhole over a plane: x = f·X/Z, so the density is f/Z everywhere on a frontal plane.
    EXPECT_NEAR(dpi(v), 304.8, 304.8 * 1e-4) << p.transpose();
    EXPECT_NEAR(anisotropy(v), 1.0, 1e-4);
  }
  const auto report = nlohmann::json::parse(test::readFile(dir / "q" / "quality.json"));
  const auto& weighted = report["most_weighted_camera"];
  EXPECT_EQ(weighted["verdict"], "pass");
  EXPECT_NEAR(weighted["median_dpi"].get<double>(), 304.8, 0.1);
  EXPECT_NEAR(weighted["area_mm2"].get<double>() + weighted["unseen_area_mm2"].get<double>(), 40000.0, 1e-3);

  EXPECT_TRUE(fs::exists(dir / "q" / "dpi.png"));
  EXPECT_TRUE(fs::exists(dir / "q" / "anisotropy.png"));

  // Raising the minimum above what the camera gives fails the side.
  auto strict = test::runProcess(test::rectoCli(), {"quality", "--mesh", (dir / "sheet.ply").string(), "--cameras",
                                                    (dir / "model").string(), "--out", (dir / "q2").string(),
                                                    "--minimum-dpi", "400", "--ideal-dpi", "600", "--json"});
  ASSERT_EQ(strict.exitCode, 0) << strict.err;
  EXPECT_EQ(nlohmann::json::parse(strict.out)["most_weighted_camera"]["verdict"], "fail");
}

TEST(QualityCli, ObliqueViewFallsOffAwayFromTheCamera) {
  // A camera low over one edge: the far edge is sampled more coarsely and more anisotropically.
  test::TempDir dir;
  mesh::TriangleMesh sheet = reconstruct::test::planeGrid(60, 300.0);
  sheet.N.resize(0, 3);
  ASSERT_TRUE(mesh::writePly(dir / "sheet.ply", sheet).isOk());
  reconstruct::SparseModel model;
  model.cameras.push_back(reconstruct::test::lookAt({-150, 150, 350}, {150, 150, 0}, 7000, 6000, 6000));
  ASSERT_TRUE(reconstruct::writeColmapModelText(dir / "model", model).isOk());
  const fs::path out = fs::path(RECTO_REVIEW_DIR) / "quality-oblique";
  auto r = test::runProcess(test::rectoCli(), {"quality", "--mesh", (dir / "sheet.ply").string(), "--cameras",
                                               (dir / "model").string(), "--out", out.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto maps = mesh::readPly(out / "quality.ply");
  ASSERT_TRUE(maps.isOk());
  const Eigen::VectorXd& dpi = maps->vertexScalars.at("dpi");
  const Eigen::VectorXd& anisotropy = maps->vertexScalars.at("anisotropy");
  const Eigen::Index nearEdge = 30 * 61 + 2, farEdge = 30 * 61 + 58;  // middle row, x = 10 and 290 mm
  EXPECT_GT(dpi(nearEdge), 1.5 * dpi(farEdge));
  EXPECT_GT(anisotropy(farEdge), anisotropy(nearEdge));
  // Analytic value at the far point (x = 290): distance and angle from the camera.
  const Eigen::Vector3d p(290, 150, 0), c(-150, 150, 350);
  const auto camera = model.cameras.front();
  const double z = (camera.R() * (p - c)).z();
  const double cosine = (c - p).normalized().z();
  // Along the tilt axis the image scale is f·cos(angle to the axis)…; check the mean density
  // against a 1 mm finite difference of the projection instead of a closed form.
  const Eigen::Vector2d dx = camera.project(p + Eigen::Vector3d(0.5, 0, 0)) - camera.project(p - Eigen::Vector3d(0.5, 0, 0));
  const Eigen::Vector2d dy = camera.project(p + Eigen::Vector3d(0, 0.5, 0)) - camera.project(p - Eigen::Vector3d(0, 0.5, 0));
  const double expected = 25.4 * std::sqrt(std::abs(dx.x() * dy.y() - dx.y() * dy.x()));
  EXPECT_NEAR(dpi(farEdge), expected, expected * 1e-3) << "z " << z << " cos " << cosine;
}

TEST(QualityCli, BadInputsGetOneLine) {
  test::TempDir dir;
  auto missing = test::runProcess(test::rectoCli(), {"quality", "--mesh", (dir / "none.ply").string(), "--cameras",
                                                     dir.path().string(), "--out", (dir / "q").string()});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  mesh::TriangleMesh sheet = reconstruct::test::planeGrid(4, 10.0);
  ASSERT_TRUE(mesh::writePly(dir / "sheet.ply", sheet).isOk());
  auto noModel = test::runProcess(test::rectoCli(), {"quality", "--mesh", (dir / "sheet.ply").string(), "--cameras",
                                                     dir.path().string(), "--out", (dir / "q").string()});
  EXPECT_EQ(noModel.exitCode, 2);
  EXPECT_NE(noModel.err.find("no COLMAP model"), std::string::npos) << noModel.err;
  auto badNumber = test::runProcess(test::rectoCli(), {"quality", "--mesh", (dir / "sheet.ply").string(), "--cameras",
                                                       dir.path().string(), "--out", (dir / "q").string(), "--mm-per-unit", "-3"});
  EXPECT_EQ(badNumber.exitCode, 2);
}

}  // namespace
}  // namespace recto::quality
