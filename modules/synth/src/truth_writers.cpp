#include "recto/synth/truth_writers.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iomanip>
#include <sstream>

#include <Eigen/Geometry>

#include "recto/core/durable_file.h"
#include "recto/mesh/mesh_io.h"
#include "recto/synth/renderer.h"
#include "recto/synth/sheet_mesh.h"

namespace recto::synth {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string fixed(double v, int digits = 9) {
  std::ostringstream out;
  out << std::setprecision(digits) << std::fixed << v;
  return out.str();
}

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json vec(const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); }

std::string utf8(char32_t c) {
  std::string s;
  if (c < 0x80) s += char(c);
  else if (c < 0x800) { s += char(0xC0 | (c >> 6)); s += char(0x80 | (c & 0x3F)); }
  else { s += char(0xE0 | (c >> 12)); s += char(0x80 | ((c >> 6) & 0x3F)); s += char(0x80 | (c & 0x3F)); }
  return s;
}

}  // namespace

Status writeColmapModel(const fs::path& folder, const std::vector<Camera>& cameras) {
  std::ostringstream cams, imgs;
  cams << "# Camera list with one line of data per camera:\n"
       << "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
       << "# Recto synth: RADIAL f cx cy k1 k2 in pixels; world frame = sheet metric frame (mm)\n"
       << "# Number of cameras: " << cameras.size() << "\n";
  imgs << "# Image list with two lines of data per image:\n"
       << "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
       << "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
       << "# Number of images: " << cameras.size() << ", mean observations per image: 0\n";
  for (const Camera& c : cameras) {
    cams << c.id << " RADIAL " << c.width << ' ' << c.height << ' ' << fixed(c.f) << ' ' << fixed(c.cx) << ' '
         << fixed(c.cy) << ' ' << fixed(c.k1, 12) << ' ' << fixed(c.k2, 12) << '\n';
    Eigen::Quaterniond q(c.R);
    q.normalize();
    if (q.w() < 0) q.coeffs() *= -1;
    imgs << c.id << ' ' << fixed(q.w(), 12) << ' ' << fixed(q.x(), 12) << ' ' << fixed(q.y(), 12) << ' '
         << fixed(q.z(), 12) << ' ' << fixed(c.t.x()) << ' ' << fixed(c.t.y()) << ' ' << fixed(c.t.z()) << ' '
         << c.id << ' ' << c.name << "\n\n";
  }
  if (auto s = writeFileDurably(folder / "cameras.txt", cams.str()); !s) return s;
  if (auto s = writeFileDurably(folder / "images.txt", imgs.str()); !s) return s;
  return writeFileDurably(folder / "points3D.txt",
                          "# 3D point list with one line of data per point:\n"
                          "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
                          "# Number of points: 0, mean track length: 0\n");
}

std::string pageJson(const Page& page, Preset preset, std::uint64_t seed) {
  json lines = json::array();
  for (const TextLine& l : page.lines) {
    json baseline = json::array();
    for (const auto& p : l.baselineMm) baseline.push_back(vec(p));
    lines.push_back({{"kind", l.kind == LineKind::Text ? "text" : "marginal"}, {"x_height_mm", l.xHeightMm}, {"baseline_mm", baseline}});
  }
  json glyphs = json::array();
  for (const Glyph& g : page.glyphs) {
    glyphs.push_back({{"char", utf8(g.character)}, {"line", g.line}, {"box_mm", json::array({g.minMm.x(), g.minMm.y(), g.maxMm.x(), g.maxMm.y()})}});
  }
  json j = {
      {"format", "recto-synth-page/1"},
      {"units", "mm; origin top-left of the page, x right, y down; page.png pixel (i, j) covers [i, i+1) x [j, j+1) / (dpi / 25.4)"},
      {"preset", presetName(preset)},
      {"seed", seed},
      {"page_mm", json::array({0.0, 0.0, page.widthMm, page.heightMm})},
      {"dpi", page.dpi},
      {"pixels", json::array({page.width, page.height})},
      {"margins_mm", {{"left", page.margins.left}, {"right", page.margins.right}, {"top", page.margins.top}, {"bottom", page.margins.bottom}}},
      {"text_block_mm", json::array({page.margins.left, page.margins.top, page.widthMm - page.margins.right, page.heightMm - page.margins.bottom})},
      {"line_spacing_mm", page.lineSpacingMm},
      {"x_height_mm", page.lines.empty() ? 0.0 : page.lines.front().xHeightMm},
      {"lines", lines},
      {"glyphs", glyphs},
  };
  return j.dump(1) + "\n";
}

Status writePagePng(const fs::path& path, const Page& page) {
  auto bytes = encodePng(page.width, page.height, 4, page.rgba.data());
  if (!bytes) return bytes.status();
  return writeFileDurably(path, *bytes);
}

std::string sceneJson(const Scene& scene, const Fold& fold, const std::vector<Camera>& cameras) {
  json checker = nullptr;
  if (scene.checker.present) {
    const ColourChecker& c = scene.checker;
    json patches = json::array();
    for (int i = 0; i < 24; ++i) {
      const auto& s = ColourChecker::patchSrgb()[std::size_t(i)];
      patches.push_back({{"centre_mm", vec(c.patchCentre(i))}, {"srgb", json::array({s[0], s[1], s[2]})}});
    }
    checker = {{"layout", "6 x 4, row-major as printed"}, {"origin_mm", vec(c.origin)}, {"axis_x", vec(c.axisX)}, {"axis_y", vec(c.axisY)},
               {"patch_mm", c.patchMm}, {"pitch_mm", c.pitchMm}, {"border_mm", c.borderMm},
               {"size_mm", json::array({c.widthMm(), c.heightMm()})}, {"patches", patches}};
  }
  json bearings = json::array();
  for (const auto& b : scene.bearings) bearings.push_back({{"centre_mm", vec(Eigen::Vector3d(b.head<3>()))}, {"diameter_mm", 2 * b.w()}});
  json lights = json::array();
  for (const AreaLight& l : scene.lights) {
    lights.push_back({{"centre_mm", vec(l.centre)}, {"half_u_mm", vec(l.halfU)}, {"half_v_mm", vec(l.halfV)}, {"normal", vec(l.normal)}, {"radiance", l.radiance}});
  }
  json images = json::array();
  for (const Camera& c : cameras) {
    images.push_back({{"id", c.id}, {"name", c.name}, {"role", imageRoleName(c.role)}, {"focal_mm", c.focalMm},
                      {"focus_distance_mm", c.focusDistanceMm}, {"exposure", c.exposure}, {"blur_sigma_px", c.blurSigmaPx},
                      {"centre_mm", vec(c.centre())}});
  }
  json j = {{"format", "recto-synth-scene/1"},
            {"units", "mm; world frame: table z = 0, z up (COLMAP model in cameras.txt / images.txt uses it)"},
            {"table", "black velvet, z = 0"},
            {"sheet_bounds_mm", json::array({vec(scene.sheetBounds.min()), vec(scene.sheetBounds.max())})},
            {"colour_checker", checker},
            {"ball_bearings", bearings},
            {"lights", lights},
            {"fold", fold.active ? json{{"point_mm", vec(fold.point)}, {"normal", vec(fold.normal)}, {"radius_mm", fold.radiusMm},
                                        {"angle_deg", fold.angleRad * 180 / 3.14159265358979323846}}
                                 : json(nullptr)},
            {"images", images}};
  return j.dump(1) + "\n";
}

Status writeTruthMesh(const fs::path& path, const mesh::TriangleMesh& sheet) {
  mesh::PlyWriteOptions o;
  o.doublePrecision = true;
  return mesh::writePly(path, sheet, o);
}

Status writeDpiMesh(const fs::path& path, const mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras,
                    const VertexSampling& sampling) {
  mesh::TriangleMesh m;
  m.V = sheet.V;
  m.F = sheet.F;
  m.vertexScalars[kFlatX] = sheet.vertexScalars.at(kFlatX);
  m.vertexScalars[kFlatY] = sheet.vertexScalars.at(kFlatY);
  m.vertexScalars["dpi"] = sampling.dpi;
  m.vertexScalars["anisotropy"] = sampling.anisotropy;
  Eigen::VectorXd best(sampling.bestCamera.size());
  for (Eigen::Index v = 0; v < best.size(); ++v) {
    best(v) = sampling.bestCamera(v) < 0 ? 0.0 : double(cameras[std::size_t(sampling.bestCamera(v))].id);
  }
  m.vertexScalars["best_image"] = best;
  mesh::PlyWriteOptions o;
  o.doublePrecision = true;
  return mesh::writePly(path, m, o);
}

Status writeTexturedFolio(const fs::path& folder, const mesh::TriangleMesh& sheet, const TextureAtlas& atlas) {
  mesh::TriangleMesh m;
  m.V = sheet.V;
  m.F = sheet.F;
  m.TC = atlas.TC;
  m.FTC = atlas.FTC;
  m.texture = "folio.png";
  auto png = encodePng(atlas.width, atlas.height, 3, atlas.rgb.data());
  if (!png) return png.status();
  if (auto s = writeFileDurably(folder / "folio.png", *png); !s) return s;
  return mesh::writeObj(folder / "folio.obj", m);
}

}  // namespace recto::synth
