// recto-cli flatten, run as a user would: outputs, --json, exit statuses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "recto/mesh/mesh_io.h"
#include "recto/param/distortion.h"
#include "sheet_meshes.h"
#include "test_support.h"

namespace recto::param {
namespace {

TEST(FlattenCli, EveryMethodWritesTheSameMeshFlat) {
  recto::test::TempDir dir;
  const mesh::TriangleMesh sheet = test::crumpledSheet(24, 16, 2.0, 0.8, 19.0, 0.8);
  ASSERT_TRUE(mesh::writeMesh(dir / "sheet.obj", sheet));
  for (const char* method : {"lscm", "arap", "injective"}) {
    const auto out = dir / (std::string(method) + ".obj");
    auto r = recto::test::runProcess(recto::test::rectoCli(),
                                     {"flatten", "--mesh", (dir / "sheet.obj").string(), "--method", method, "--out",
                                      out.string(), "--json"});
    ASSERT_EQ(r.exitCode, 0) << method << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("faces").get<int>(), sheet.F.rows());
    EXPECT_EQ(j.at("flipped").get<int>(), 0);
    EXPECT_GE(j.at("seconds").get<double>(), 0.0);
    auto flat = mesh::readMesh(out);
    ASSERT_TRUE(flat) << flat.error().message;
    ASSERT_EQ(flat->V.rows(), sheet.V.rows());
    ASSERT_EQ(flat->F, sheet.F);
    EXPECT_EQ(flat->V.col(2).cwiseAbs().maxCoeff(), 0.0);
    auto d = distortion(sheet.V, sheet.F, flat->V.leftCols(2));
    ASSERT_TRUE(d);
    EXPECT_LT(d->l2Stretch, 1.05) << method;
  }
}

TEST(FlattenCli, BadInputIsOneLineAndStatusTwo) {
  recto::test::TempDir dir;
  mesh::TriangleMesh sheet = test::planarGrid(6, 6);
  ASSERT_TRUE(mesh::writeMesh(dir / "sheet.ply", sheet));
  auto bad = recto::test::runProcess(recto::test::rectoCli(), {"flatten", "--mesh", (dir / "sheet.ply").string(),
                                                               "--method", "magic", "--out", (dir / "o.obj").string()});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  // A mesh with a hole is not a disc.
  Eigen::MatrixX3i F(sheet.F.rows() - 2, 3);
  F << sheet.F.topRows(30), sheet.F.bottomRows(sheet.F.rows() - 32);
  sheet.F = F;
  ASSERT_TRUE(mesh::writeMesh(dir / "holed.ply", sheet));
  auto holed = recto::test::runProcess(recto::test::rectoCli(), {"flatten", "--mesh", (dir / "holed.ply").string(),
                                                                 "--out", (dir / "o.obj").string()});
  EXPECT_EQ(holed.exitCode, 2);
  EXPECT_NE(holed.err.find("boundary loops"), std::string::npos) << holed.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o.obj"));
  auto missing = recto::test::runProcess(recto::test::rectoCli(), {"flatten", "--mesh", (dir / "none.obj").string(),
                                                                   "--out", (dir / "o.obj").string()});
  EXPECT_EQ(missing.exitCode, 2);
}

}  // namespace
}  // namespace recto::param
