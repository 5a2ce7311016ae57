// Self-consistency of a synthetic folio's truth, read back from the files it wrote: photographs
// against page and deformation, baselines against rendered ink, the meshes, DPI and EXIF.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>

#include "recto/capture/image_probe.h"
#include "recto/mesh/mesh_io.h"
#include "recto/mesh/topology.h"
#include "recto/synth/effective_dpi.h"
#include "recto/synth/sheet_mesh.h"
#include "recto/synth/synthesize.h"
#include "test_support.h"
#include "truth_reader.h"

namespace recto::synth {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector2d;
using Eigen::Vector3d;

class SynthTruth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new recto::test::TempDir();
    SynthOptions o;
    o.preset = Preset::Crumpled;
    o.seed = 7;
    o.images = 8;
    o.width = 640;
    o.dpi = 150;
    o.triangles = 6000;
    o.threads = 2;
    auto summary = synthesizeFolio(o, dir_->path() / "folio");
    ASSERT_TRUE(summary.isOk()) << summary.error().message;
    truth_ = dir_->path() / "folio" / "truth";
    auto sheet = mesh::readPly(truth_ / "mesh.ply");
    ASSERT_TRUE(sheet.isOk()) << sheet.error().message;
    sheet_ = new mesh::TriangleMesh(*sheet);
    auto dpi = mesh::readPly(truth_ / "dpi.ply");
    ASSERT_TRUE(dpi.isOk()) << dpi.error().message;
    dpi_ = new mesh::TriangleMesh(*dpi);
    cameras_ = new std::vector<Camera>(test::readColmapCameras(truth_));
    page_ = new test::Image8(test::readImage(truth_ / "page.png"));
    std::ifstream in(truth_ / "page.json");
    pageJson_ = new nlohmann::json(nlohmann::json::parse(in));
    images_ = new std::vector<test::Image8>();
    for (const Camera& c : *cameras_) images_->push_back(test::readImage(dir_->path() / "folio" / "images" / c.name));
  }
  static void TearDownTestSuite() {
    delete images_;
    delete pageJson_;
    delete page_;
    delete cameras_;
    delete dpi_;
    delete sheet_;
    delete dir_;
  }

  // Mean page luminance over a square of half-size `halfMm` around a flat position.
  static double pageLuminance(const Vector2d& flat, double halfMm) {
    const double ppmm = (*pageJson_)["dpi"].get<double>() / 25.4;
    const int r = std::max(0, int(std::lround(halfMm * ppmm)));
    return page_->boxLuminance(flat.x() * ppmm, flat.y() * ppmm, r);
  }
  static bool pageHasMaterial(const Vector2d& flat) {
    const double ppmm = (*pageJson_)["dpi"].get<double>() / 25.4;
    const int x = std::clamp(int(flat.x() * ppmm), 0, page_->width - 1), y = std::clamp(int(flat.y() * ppmm), 0, page_->height - 1);
    return page_->pixels[(std::size_t(y) * page_->width + x) * 4 + 3] > 0;
  }

  static recto::test::TempDir* dir_;
  static fs::path truth_;
  static mesh::TriangleMesh* sheet_;
  static mesh::TriangleMesh* dpi_;
  static std::vector<Camera>* cameras_;
  static test::Image8* page_;
  static nlohmann::json* pageJson_;
  static std::vector<test::Image8>* images_;
};

recto::test::TempDir* SynthTruth::dir_ = nullptr;
fs::path SynthTruth::truth_;
mesh::TriangleMesh* SynthTruth::sheet_ = nullptr;
mesh::TriangleMesh* SynthTruth::dpi_ = nullptr;
std::vector<Camera>* SynthTruth::cameras_ = nullptr;
test::Image8* SynthTruth::page_ = nullptr;
nlohmann::json* SynthTruth::pageJson_ = nullptr;
std::vector<test::Image8>* SynthTruth::images_ = nullptr;

TEST_F(SynthTruth, OutputLayoutIsComplete) {
  for (const char* name : {"page.png", "page.json", "mesh.ply", "cameras.txt", "images.txt", "dpi.ply", "folio.obj",
                           "folio.mtl", "folio.png", "scene.json"}) {
    EXPECT_TRUE(fs::is_regular_file(truth_ / name)) << name;
  }
  ASSERT_EQ(cameras_->size(), 8u);
  for (const auto& img : *images_) EXPECT_EQ(img.width, 640);
  // No temporary folder is left behind.
  for (const auto& entry : fs::directory_iterator(dir_->path())) EXPECT_EQ(entry.path().filename(), "folio");
}

TEST_F(SynthTruth, PhotographsShowThePageAtEachVertexFlatPosition) {
  const Eigen::VectorXd& fx = sheet_->vertexScalars.at("flat_x");
  const Eigen::VectorXd& fy = sheet_->vertexScalars.at("flat_y");
  const Eigen::VectorXd& best = dpi_->vertexScalars.at("best_image");
  const Eigen::VectorXd& dpi = dpi_->vertexScalars.at("dpi");
  // Compare detail, not the slowly varying scorch and lighting: each value minus its
  // neighbourhood's mean, in the photograph and on the page alike.
  std::vector<double> rendered, truth, shifted;
  for (Eigen::Index v = 0; v < sheet_->V.rows(); ++v) {
    if (best(v) < 1) continue;
    const Camera& cam = (*cameras_)[std::size_t(best(v)) - 1];
    const auto pixel = cam.project(sheet_->V.row(v).transpose());
    ASSERT_TRUE(pixel.has_value());
    if (pixel->x() < 6 || pixel->y() < 6 || pixel->x() > cam.width - 7 || pixel->y() > cam.height - 7) continue;
    const Vector2d flat(fx(v), fy(v));
    if (!pageHasMaterial(flat)) continue;
    const double footprintMm = 25.4 / dpi(v);
    const test::Image8& img = (*images_)[std::size_t(best(v)) - 1];
    rendered.push_back(img.boxLuminance(pixel->x(), pixel->y(), 0) - img.boxLuminance(pixel->x(), pixel->y(), 5));
    truth.push_back(pageLuminance(flat, 0.5 * footprintMm) - pageLuminance(flat, 5.5 * footprintMm));
    const Vector2d moved = flat + Vector2d(2.5, 1.7);
    shifted.push_back(pageLuminance(moved, 0.5 * footprintMm) - pageLuminance(moved, 5.5 * footprintMm));
  }
  ASSERT_GT(rendered.size(), std::size_t(sheet_->V.rows() / 2));
  const double r = test::pearson(rendered, truth), control = test::pearson(rendered, shifted);
  EXPECT_GT(r, 0.6) << "rendered vs page at flat position";
  EXPECT_LT(control, r - 0.2) << "a 3 mm misregistration must be detectable";
}

// Point location in the flat page: which face holds a flat point, and where on it.
class FlatLocator {
 public:
  explicit FlatLocator(const mesh::TriangleMesh& m) : m_(m), fx_(m.vertexScalars.at("flat_x")), fy_(m.vertexScalars.at("flat_y")) {
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      Eigen::AlignedBox2d box;
      for (int k = 0; k < 3; ++k) box.extend(Vector2d(fx_(m.F(f, k)), fy_(m.F(f, k))));
      for (int x = int(box.min().x() / kCell); x <= int(box.max().x() / kCell); ++x) {
        for (int y = int(box.min().y() / kCell); y <= int(box.max().y() / kCell); ++y) bins_[{x, y}].push_back(int(f));
      }
    }
  }
  // Face and barycentric coordinates of a flat point, or face −1.
  std::pair<int, Vector3d> locate(const Vector2d& p) const {
    auto it = bins_.find({int(p.x() / kCell), int(p.y() / kCell)});
    if (it == bins_.end()) return {-1, {}};
    for (int f : it->second) {
      const Vector2d a(fx_(m_.F(f, 0)), fy_(m_.F(f, 0))), b(fx_(m_.F(f, 1)), fy_(m_.F(f, 1))), c(fx_(m_.F(f, 2)), fy_(m_.F(f, 2)));
      const Vector2d e1 = b - a, e2 = c - a, d = p - a;
      const double det = e1.x() * e2.y() - e1.y() * e2.x();
      const double u = (d.x() * e2.y() - d.y() * e2.x()) / det, v = (e1.x() * d.y() - e1.y() * d.x()) / det;
      if (u >= -1e-9 && v >= -1e-9 && u + v <= 1 + 1e-9) return {f, Vector3d(1 - u - v, u, v)};
    }
    return {-1, {}};
  }

 private:
  static constexpr double kCell = 10.0;
  const mesh::TriangleMesh& m_;
  const Eigen::VectorXd& fx_;
  const Eigen::VectorXd& fy_;
  std::map<std::pair<int, int>, std::vector<int>> bins_;
};

TEST_F(SynthTruth, BaselinesMappedThroughTheDeformationLieOnRenderedInk) {
  const FlatLocator locator(*sheet_);
  const Eigen::VectorXd& best = dpi_->vertexScalars.at("best_image");
  const Eigen::VectorXd& dpi = dpi_->vertexScalars.at("dpi");
  const nlohmann::json& lines = (*pageJson_)["lines"];
  const double spacing = (*pageJson_)["line_spacing_mm"].get<double>();
  // Luminance of the photograph at a flat position, in the best image of the face's corners.
  auto photographed = [&](const Vector2d& flat, int& image) -> double {
    const auto [f, bary] = locator.locate(flat);
    if (f < 0) return -1;
    if (image < 0) {
      image = int(best(sheet_->F(f, 0)));
      for (int k = 1; k < 3; ++k) if (int(best(sheet_->F(f, k))) != image) return -1;
      // Strokes are resolved only where the photograph samples the page finely enough.
      for (int k = 0; k < 3; ++k) if (dpi(sheet_->F(f, k)) < 100) return -1;
      if (image < 1) return -1;
    }
    Vector3d X = Vector3d::Zero();
    for (int k = 0; k < 3; ++k) X += bary[k] * sheet_->V.row(sheet_->F(f, k)).transpose();
    const Camera& cam = (*cameras_)[std::size_t(image) - 1];
    const auto px = cam.project(X);
    if (!px || !cam.inside(*px)) return -1;
    return (*images_)[std::size_t(image) - 1].luminance(int(px->x()), int(px->y()));
  };
  int tested = 0, onInk = 0, onGap = 0;
  for (const auto& g : (*pageJson_)["glyphs"]) {
    const std::string c = g["char"].get<std::string>();
    const int line = g["line"].get<int>();
    if (line < 0 || c.find_first_of("mnuwvx") == std::string::npos) continue;
    const auto& l = lines[std::size_t(line)];
    if (l["kind"] != "text") continue;
    const double xh = l["x_height_mm"].get<double>();
    const double baseY = l["baseline_mm"][0][1].get<double>();
    const auto box = g["box_mm"];
    double inkMin = 2, gapMin = 2, reference = 0;
    bool ok = true;
    int image = -1;
    for (int k = 0; k <= 8 && ok; ++k) {
      const double x = box[0].get<double>() + (box[2].get<double>() - box[0].get<double>()) * k / 8.0;
      const double a = photographed(Vector2d(x, baseY - 0.45 * xh), image);
      const double b = photographed(Vector2d(x, baseY + 0.22 * spacing), image);
      if (a < 0 || b < 0) { ok = false; break; }
      inkMin = std::min(inkMin, a);
      gapMin = std::min(gapMin, b);
      reference = std::max(reference, b);
    }
    if (!ok || reference <= 0) continue;
    ++tested;
    if (inkMin < 0.75 * reference) ++onInk;
    if (gapMin < 0.75 * reference) ++onGap;
  }
  ASSERT_GT(tested, 50);
  const double inkFraction = double(onInk) / tested, gapFraction = double(onGap) / tested;
  EXPECT_GT(inkFraction, 0.75) << tested << " glyphs";
  EXPECT_LT(gapFraction, inkFraction - 0.35);
}

TEST_F(SynthTruth, TruthMeshIsOneSheetWithTrueJacobians) {
  const mesh::TopologySummary t = mesh::describeTopology(sheet_->F, int(sheet_->V.rows()));
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.nonManifoldEdges, 0);
  EXPECT_EQ(t.nonManifoldVertices, 0);
  EXPECT_GE(t.boundaryLoops, 1);
  EXPECT_TRUE(mesh::validateMesh(*sheet_).isOk());
  int nonConformal = 0, overhanging = 0;
  const Eigen::MatrixX3d normals = mesh::faceNormals(sheet_->V, sheet_->F);
  for (Eigen::Index f = 0; f < sheet_->F.rows(); ++f) {
    const Eigen::Matrix<double, 3, 2> D = faceDeformationJacobian(*sheet_, f);
    for (int k = 0; k < 6; ++k) ASSERT_NEAR(sheet_->faceScalars.at(kJacobianNames[k])(f), D(k / 2, k % 2), 1e-6);
    if (sheet_->faceScalars.at(kStretchMax)(f) > 1.1 * sheet_->faceScalars.at(kStretchMin)(f)) ++nonConformal;
    if (normals(f, 2) < -0.5) ++overhanging;
  }
  EXPECT_GT(nonConformal, sheet_->F.rows() / 5) << "the shrink field must be non-conformal";
  EXPECT_GT(overhanging, sheet_->F.rows() / 100) << "the fold must turn part of the sheet over";
}

TEST_F(SynthTruth, TexturedFolioHidesTheFlatPageButCarriesItsTexture) {
  auto folio = mesh::readObj(truth_ / "folio.obj");
  ASSERT_TRUE(folio.isOk()) << folio.error().message;
  ASSERT_EQ(folio->V.rows(), sheet_->V.rows());
  EXPECT_LT((folio->V - sheet_->V).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(folio->F, sheet_->F);
  ASSERT_TRUE(folio->hasTexture());
  EXPECT_TRUE(folio->vertexScalars.empty());
  // Vertex order says nothing about the page grid.
  const Eigen::VectorXd& fx = sheet_->vertexScalars.at("flat_x");
  const Eigen::VectorXd& fy = sheet_->vertexScalars.at("flat_y");
  std::vector<double> index, xs, ys;
  double step = 0;
  for (Eigen::Index v = 0; v < fx.size(); ++v) {
    index.push_back(double(v));
    xs.push_back(fx(v));
    ys.push_back(fy(v));
    if (v > 0) step += std::hypot(fx(v) - fx(v - 1), fy(v) - fy(v - 1));
  }
  EXPECT_LT(std::abs(test::pearson(index, xs)), 0.1);
  EXPECT_LT(std::abs(test::pearson(index, ys)), 0.1);
  EXPECT_GT(step / double(fx.size() - 1), 50.0) << "consecutive vertices must not be neighbours on the page";
  // The atlas holds the page's colour at each face's flat centroid.
  const test::Image8 atlas = test::readImage(truth_ / folio->texture);
  ASSERT_GT(atlas.width, 0);
  double error = 0;
  for (Eigen::Index f = 0; f < folio->F.rows(); ++f) {
    Vector2d tc = Vector2d::Zero(), flat = Vector2d::Zero();
    for (int k = 0; k < 3; ++k) {
      tc += folio->TC.row(folio->FTC(f, k)).transpose() / 3;
      flat += Vector2d(fx(folio->F(f, k)), fy(folio->F(f, k))) / 3;
    }
    error += std::abs(atlas.boxLuminance(tc.x() * atlas.width, (1 - tc.y()) * atlas.height, 1) - pageLuminance(flat, 0.4));
  }
  EXPECT_LT(error / double(folio->F.rows()), 0.06);
}

TEST_F(SynthTruth, DpiTruthMatchesFiniteDifferencesOfTheCameras) {
  const Eigen::VectorXd& best = dpi_->vertexScalars.at("best_image");
  const Eigen::VectorXd& dpi = dpi_->vertexScalars.at("dpi");
  const Eigen::VectorXd& aniso = dpi_->vertexScalars.at("anisotropy");
  const Eigen::MatrixX3d normals = mesh::vertexNormals(sheet_->V, sheet_->F);
  int checked = 0, seen = 0;
  for (Eigen::Index v = 0; v < best.size(); ++v) {
    if (best(v) < 1) continue;
    ++seen;
    EXPECT_GE(aniso(v), 1.0 - 1e-9);
    if (v % 37 != 0) continue;
    const Camera& cam = (*cameras_)[std::size_t(best(v)) - 1];
    const Vector3d p = sheet_->V.row(v).transpose(), n = normals.row(v).transpose();
    const Vector3d t1 = (Vector3d::UnitX() - n.x() * n).normalized(), t2 = n.cross(t1);
    const double h = 0.01;
    const Vector2d p0 = *cam.project(p), p1 = *cam.project(p + h * t1), p2 = *cam.project(p + h * t2);
    Eigen::Matrix2d J;
    J.col(0) = (p1 - p0) / h * 25.4;
    J.col(1) = (p2 - p0) / h * 25.4;
    EXPECT_NEAR(effectiveDpi(J), dpi(v), 0.01 * dpi(v));
    EXPECT_NEAR(anisotropy(J), aniso(v), 0.02 * aniso(v));
    ++checked;
  }
  EXPECT_GT(checked, 20);
  EXPECT_GT(seen, best.size() * 9 / 10);
}

TEST_F(SynthTruth, PhotographsCarryCameraExif) {
  for (const Camera& c : *cameras_) {
    auto info = capture::probeImage(truth_.parent_path() / "images" / c.name);
    ASSERT_TRUE(info.isOk()) << info.error().message;
    EXPECT_EQ(info->width, c.width);
    EXPECT_EQ(info->exif.make, "Canon");
    EXPECT_FALSE(info->exif.model.empty());
    ASSERT_TRUE(info->exif.focalLengthMm.has_value());
    ASSERT_TRUE(info->exif.focalPlaneXResolution.has_value());
    ASSERT_EQ(info->exif.focalPlaneResolutionUnit.value_or(0), 2);
    // Focal length in pixels from EXIF, as COLMAP computes it, equals the true f.
    const double f = *info->exif.focalLengthMm * *info->exif.focalPlaneXResolution / 25.4;
    EXPECT_NEAR(f, c.f, 1e-3 * c.f);
    EXPECT_EQ(info->exif.timestamp.size(), 19u);
  }
}

}  // namespace
}  // namespace recto::synth
