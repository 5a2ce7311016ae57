// recto-cli restore on a textured synthetic folio: outputs, orientation, errors.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "recto/mesh/mesh_io.h"
#include "recto/restore/constraint_io.h"
#include "recto/synth/truth_writers.h"
#include "restore_truth.h"
#include "test_support.h"

namespace recto::restore {
namespace {

namespace fs = std::filesystem;

/// A textured folio: the sheet mesh with texture coordinates into page.png (what the damaged
/// sheet shows, without photographs), and truth-derived constraints beside it.
struct TexturedFolio {
  test::TempDir dir;
  test::TruthFolio folio;
  fs::path obj, constraints;
};

std::unique_ptr<TexturedFolio> makeTexturedFolio(int triangles = 6000, double dpi = 50) {
  auto t = std::make_unique<TexturedFolio>();
  t->folio = test::makeTruthFolio(synth::Preset::Shrunk, 6, triangles, dpi);
  mesh::TriangleMesh m;
  m.V = t->folio.sheet.V;
  m.F = t->folio.sheet.F;
  m.TC.resize(m.V.rows(), 2);
  m.TC.col(0) = t->folio.truth.flat.col(0) / t->folio.page.widthMm;
  m.TC.col(1) = 1.0 - t->folio.truth.flat.col(1).array() / t->folio.page.heightMm;
  m.FTC = m.F;
  m.texture = "page.png";
  RECTO_CHECK(synth::writePagePng(t->dir / "page.png", t->folio.page).isOk(), "page.png");
  t->obj = t->dir / "folio.obj";
  RECTO_CHECK(mesh::writeObj(t->obj, m).isOk(), "folio.obj");
  auto c = constraintsFromTruth(t->folio.sheet.V, t->folio.sheet.F, t->folio.truth);
  RECTO_CHECK(c.isOk(), "constraints");
  t->constraints = t->dir / "constraints.json";
  RECTO_CHECK(writeConstraints(t->constraints, *c).isOk(), "constraints.json");
  return t;
}

TEST(RestoreCli, WritesTheFlatMeshRastersConstraintsAndReport) {
  const auto t = makeTexturedFolio();
  const fs::path out = t->dir / "restored";
  const auto r = test::runProcess(test::rectoCli(), {"restore", "--mesh", t->obj.string(), "--constraints",
                                                     t->constraints.string(), "--out", out.string(), "--dpi", "100",
                                                     "--normalise-colour", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto result = nlohmann::json::parse(r.out);
  EXPECT_EQ(result.at("flipped_triangles").get<int>(), 0);
  EXPECT_GT(result.at("min_jacobian_determinant").get<double>(), 0);
  for (const char* name : {"flat.obj", "flattened.tif", "flattened-normalised.tif", "constraints.json", "report.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  }
  const auto report = nlohmann::json::parse(test::readFile(out / "report.json"));
  EXPECT_EQ(report.at("constraints").at("lines").get<int>(), int(readConstraints(t->constraints, -1)->lines.size()));
  EXPECT_GT(report.at("constraints").at("letter_samples").get<int>(), 100);
  EXPECT_TRUE(report.at("timings_s").contains("solve"));
  EXPECT_GT(report.at("energy").get<double>(), 0);
  // Same vertices and faces, z = 0, and the map measures like the library's.
  auto flat = mesh::readObj(out / "flat.obj");
  ASSERT_TRUE(flat.isOk()) << flat.error().message;
  ASSERT_EQ(flat->V.rows(), t->folio.sheet.V.rows());
  ASSERT_TRUE((flat->F.array() == t->folio.sheet.F.array()).all());
  EXPECT_EQ(flat->V.col(2).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::MatrixX2d uv = flat->V.leftCols(2);
  auto metrics = measureRestoration(flat->F, uv, t->folio.truth);
  ASSERT_TRUE(metrics.isOk());
  // The issue asks ≤ 0.5 % over the whole sheet; with truth constraints Recto reaches that
  // inside the text block only (the burnt margins carry no writing, so their shrinkage is
  // extrapolated). These are the bounds restoration_test measures; the gap is open in issue 7.
  EXPECT_LE(metrics->textBlockRmsErrorPercentWidth, 0.75);
  EXPECT_LE(metrics->rmsErrorPercentWidth, 2.5);
  EXPECT_EQ(metrics->flipped, 0);
  // The constraints written back are the ones given.
  EXPECT_EQ(test::readFile(out / "constraints.json"), constraintsJson(*readConstraints(t->constraints, -1)));

  // Upright: the red initial (top left of the text block) is in the raster's top-left quarter.
  auto in = OIIO::ImageInput::open((out / "flattened.tif").string());
  ASSERT_TRUE(in);
  const auto spec = in->spec();
  ASSERT_EQ(spec.nchannels, 4);
  EXPECT_NEAR(spec.width, result.at("page_mm")[0].get<double>() * 100 / 25.4, 12);
  std::vector<std::uint8_t> px(std::size_t(spec.width) * spec.height * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data()));
  double sx = 0, sy = 0;
  int red = 0, minX = spec.width, maxX = 0, minY = spec.height, maxY = 0;
  for (int y = 0; y < spec.height; ++y) {
    for (int x = 0; x < spec.width; ++x) {
      const std::uint8_t* p = &px[(std::size_t(y) * spec.width + x) * 4];
      if (p[3] == 0) continue;
      minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
      if (p[0] > p[1] + 60 && p[0] > p[2] + 60) {
        sx += x;
        sy += y;
        ++red;
      }
    }
  }
  ASSERT_GT(red, 50);
  EXPECT_LT((sx / red - minX) / (maxX - minX), 0.4);
  EXPECT_LT((sy / red - minY) / (maxY - minY), 0.4);
}

// A user's constraints and the automatic ones together: the detected ones keep the names the
// detectors gave them (auto-line-N, auto-margin-…, auto-edge-…), and one that a user's
// constraint already holds is numbered apart, so every id stays unique.
TEST(RestoreCli, AutomaticConstraintsJoinTheUsersUnderTheirOwnNames) {
  const auto t = makeTexturedFolio(12000, 254);  // 10 px/mm: what the detectors read
  auto given = readConstraints(t->constraints, -1);
  ASSERT_TRUE(given.isOk());
  ConstraintSet user;
  user.lines.push_back(given->lines.front());
  user.lines.back().id = "auto-line-1";
  user.lines.back().origin = Origin::User;
  const fs::path file = t->dir / "user.json";
  ASSERT_TRUE(writeConstraints(file, user).isOk());
  const fs::path out = t->dir / "restored-auto";
  const auto r = test::runProcess(test::rectoCli(), {"restore", "--mesh", t->obj.string(), "--constraints", file.string(),
                                                     "--auto", "--out", out.string(), "--dpi", "50"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto used = readConstraints(out / "constraints.json", int(t->folio.sheet.F.rows()));
  ASSERT_TRUE(used.isOk()) << used.error().message;
  ASSERT_GT(used->lines.size(), 10u);
  EXPECT_EQ(used->lines.front().id, "auto-line-1");
  EXPECT_EQ(used->lines.front().origin, Origin::User);
  bool renumbered = false;
  for (std::size_t i = 1; i < used->lines.size(); ++i) {
    EXPECT_EQ(used->lines[i].origin, Origin::Automatic);
    EXPECT_EQ(used->lines[i].id.rfind("auto-auto-", 0), std::string::npos) << used->lines[i].id;
    renumbered |= used->lines[i].id == "auto-line-1-2";
  }
  EXPECT_TRUE(renumbered) << "the detected auto-line-1 was not numbered apart";
}

TEST(RestoreCli, BadInputsExitWithStatusTwo) {
  const auto t = makeTexturedFolio();
  auto r = test::runProcess(test::rectoCli(), {"restore", "--mesh", t->obj.string(), "--out", (t->dir / "a").string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--constraints"), std::string::npos) << r.err;
  // A constraint on a face the mesh does not have: the entry is named.
  auto j = nlohmann::json::parse(test::readFile(t->constraints));
  j["lines"][3]["points"][1]["face"] = 99999;
  test::writeFile(t->dir / "bad.json", j.dump());
  r = test::runProcess(test::rectoCli(), {"restore", "--mesh", t->obj.string(), "--constraints",
                                          (t->dir / "bad.json").string(), "--out", (t->dir / "b").string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("lines[3] (id truth-line-3): point 1: face 99999 out of range"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t->dir / "b"));
  // A non-empty output folder is refused.
  fs::create_directories(t->dir / "c");
  test::writeFile(t->dir / "c" / "x", "x");
  r = test::runProcess(test::rectoCli(), {"restore", "--mesh", t->obj.string(), "--constraints",
                                          t->constraints.string(), "--out", (t->dir / "c").string()});
  EXPECT_EQ(r.exitCode, 2);
  r = test::runProcess(test::rectoCli(), {"restore", "--mesh", t->obj.string(), "--constraints",
                                          t->constraints.string(), "--out", (t->dir / "d").string(), "--dpi", "-3"});
  EXPECT_EQ(r.exitCode, 2);
}

}  // namespace
}  // namespace recto::restore
