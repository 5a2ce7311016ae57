// recto-cli quality: effective DPI and anisotropy maps of any mesh seen by COLMAP cameras.
#include <nlohmann/json.hpp>

#include <iostream>

#include "command.h"
#include "recto/core/durable_file.h"
#include "recto/mesh/mesh_io.h"
#include "recto/quality/effective_dpi.h"
#include "recto/quality/heat_map.h"
#include "recto/quality/quality_report.h"
#include "seen_mesh.h"

namespace recto::cli {
namespace fs = std::filesystem;
namespace {

nlohmann::json histogramJson(const quality::Histogram& h) { return {{"edges", h.edges}, {"area_mm2", h.weights}}; }

nlohmann::json summaryJson(const quality::QualitySummary& s, const quality::QualityThresholds& t) {
  return {{"area_mm2", s.areaMm2},
          {"unseen_area_mm2", s.unseenAreaMm2},
          {"fraction_at_minimum", s.fractionAtMinimum},
          {"fraction_at_ideal", s.fractionAtIdeal},
          {"percentile5_dpi", s.percentile5Dpi},
          {"median_dpi", s.medianDpi},
          {"median_anisotropy", s.medianAnisotropy},
          {"verdict", quality::toString(s.verdict)},
          {"thresholds", {{"minimum_dpi", t.minimumDpi}, {"ideal_dpi", t.idealDpi}, {"pass_area_fraction", t.passAreaFraction}}},
          {"dpi_histogram", histogramJson(s.dpiHistogram)},
          {"anisotropy_histogram", histogramJson(s.anisotropyHistogram)}};
}

Result<double> positiveNumber(const Args& args, const std::string& name, double fallback) {
  auto v = args.value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double x = std::stod(*v, &used);
    if (used == v->size() && x > 0) return x;
  } catch (const std::exception&) {
  }
  return Error{ErrorCode::BadInput, "--" + name + " must be a positive number, not \"" + *v + "\""};
}

int qualityOfMesh(const Args& args) {
  auto meshPath = args.required("mesh");
  auto camerasPath = args.required("cameras");
  auto outPath = args.required("out");
  for (const auto* r : {&meshPath, &camerasPath, &outPath}) {
    if (!*r) return fail(r->error());
  }
  auto mmPerUnit = positiveNumber(args, "mm-per-unit", 1.0);
  if (!mmPerUnit) return fail(mmPerUnit.error());
  quality::QualityThresholds thresholds;
  auto minimum = positiveNumber(args, "minimum-dpi", thresholds.minimumDpi);
  auto ideal = positiveNumber(args, "ideal-dpi", thresholds.idealDpi);
  if (!minimum) return fail(minimum.error());
  if (!ideal) return fail(ideal.error());
  thresholds.minimumDpi = *minimum;
  thresholds.idealDpi = *ideal;
  if (auto s = thresholds.Check(); !s) return fail(s.error());

  TerminalProgress progress(!args.flag("json"));
  auto seen = loadSeenMesh(*meshPath, *camerasPath, {}, progress.context());
  if (!seen) return fail(seen.error());
  const mesh::TriangleMesh* mesh = &seen->mesh;
  const reconstruct::SparseModel* model = &seen->model;
  if (auto images = args.value("images")) {
    for (const auto& c : model->cameras) {
      if (!fs::exists(fs::path(*images) / c.imageName)) {
        return fail({ErrorCode::NotFound, "camera image " + c.imageName + " is not in " + *images});
      }
    }
  }

  const quality::DpiMaps maps = quality::computeDpiMaps(mesh->V, seen->sheet.normals, model->cameras, seen->sheet.visibility, seen->sheet.views, *mmPerUnit);
  // Areas in mm² for the summary.
  const Eigen::MatrixX3d Vmm = mesh->V * *mmPerUnit;
  const quality::QualitySummary weighted = quality::summarise(Vmm, mesh->F, maps.dpi, maps.anisotropy, thresholds);
  const quality::QualitySummary sharpest = quality::summarise(Vmm, mesh->F, maps.bestDpi, maps.bestAnisotropy, thresholds);

  const fs::path out = *outPath;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return fail({ErrorCode::Io, "cannot create " + out.string() + ": " + ec.message()});
  mesh::TriangleMesh result;
  result.V = mesh->V;
  result.F = mesh->F;
  result.vertexScalars["dpi"] = maps.dpi;
  result.vertexScalars["anisotropy"] = maps.anisotropy;
  result.vertexScalars["best_dpi"] = maps.bestDpi;
  // COLMAP image id of the most-weighted camera (0 = unseen), as synth's dpi.ply names it.
  Eigen::VectorXd bestImage = Eigen::VectorXd::Zero(mesh->V.rows());
  for (Eigen::Index v = 0; v < bestImage.rows(); ++v) {
    if (maps.camera(v) >= 0) bestImage(v) = model->cameras[std::size_t(maps.camera(v))].imageId;
  }
  result.vertexScalars["best_image"] = bestImage;
  if (auto s = mesh::writePly(out / "quality.ply", result); !s) return fail(s.error());
  quality::HeatMapOptions dpiScale;
  dpiScale.marks = {thresholds.minimumDpi, thresholds.idealDpi};
  if (auto s = quality::writeHeatMap(out / "dpi.png", quality::renderHeatMap(mesh->V, mesh->F, seen->sheet.normals, maps.dpi, dpiScale)); !s) {
    return fail(s.error());
  }
  quality::HeatMapOptions anisotropyScale;
  anisotropyScale.minimum = 1.0;
  anisotropyScale.maximum = 4.0;
  anisotropyScale.marks = {2.0};
  anisotropyScale.unit = "";
  if (auto s = quality::writeHeatMap(out / "anisotropy.png",
                                     quality::renderHeatMap(mesh->V, mesh->F, seen->sheet.normals, maps.anisotropy, anisotropyScale));
      !s) {
    return fail(s.error());
  }
  const nlohmann::json report = {{"mesh", *meshPath},
                                 {"cameras", model->cameras.size()},
                                 {"vertices", mesh->V.rows()},
                                 {"mm_per_unit", *mmPerUnit},
                                 {"most_weighted_camera", summaryJson(weighted, thresholds)},
                                 {"best_resolution_camera", summaryJson(sharpest, thresholds)}};
  if (auto s = writeFileDurably(out / "quality.json", report.dump(2)); !s) return fail(s.error());
  if (args.flag("json")) {
    printJson(report.dump(2));
  } else {
    std::cout << "quality: " << quality::toString(weighted.verdict) << " — " << int(weighted.fractionAtMinimum * 1000) / 10.0
              << " % of the area at ≥ " << thresholds.minimumDpi << " DPI, " << int(weighted.fractionAtIdeal * 1000) / 10.0
              << " % at ≥ " << thresholds.idealDpi << " DPI, 5th percentile " << int(weighted.percentile5Dpi) << " DPI\n"
              << "wrote quality.ply, quality.json, dpi.png and anisotropy.png in " << out.string() << "\n";
  }
  return kExitOk;
}

}  // namespace

std::vector<Command> qualityCommands() {
  return {
      {"quality", "--mesh MESH --cameras MODEL --out DIR [--images DIR]",
       "Effective DPI and anisotropy per vertex of a mesh seen by COLMAP cameras: PLY, JSON figures, heat maps.",
       {{"mesh", true, "FILE: mesh (.ply, .obj, .off) in the cameras' frame"},
        {"cameras", true, "DIR: COLMAP model folder (cameras and images, .txt or .bin)"},
        {"images", true, "DIR: the photographs (checked to exist)"},
        {"out", true, "DIR: where quality.ply and quality.json go"},
        {"mm-per-unit", true, "X: millimetres per model unit (default 1)"},
        {"minimum-dpi", true, "D: archival minimum (default 300)"},
        {"ideal-dpi", true, "D: archival ideal (default 600)"}},
       qualityOfMesh},
  };
}

}  // namespace recto::cli
