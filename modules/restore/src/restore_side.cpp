#include "recto/restore/restore_side.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <set>
#include <string>

#include "recto/core/durable_file.h"
#include "recto/mesh/mesh_io.h"
#include "recto/restore/colour_normalise.h"
#include "recto/restore/constraint_io.h"
#include "recto/restore/flat_raster.h"

namespace recto::restore {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

nlohmann::json reportJson(const RestoreReport& r) {
  const auto finite = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"constraints", {{"lines", r.lines}, {"verticals", r.verticals}, {"letter_samples", r.letterSamples},
                           {"line_pitch_samples", r.linePitchSamples}, {"ellipse_samples", r.ellipseSamples},
                           {"slant_samples", r.slantSamples}}},
          {"energy", r.energy},
          {"linear_energy", r.linearEnergy},
          {"linear_flipped", r.linearFlipped},
          {"min_jacobian_determinant", r.minDeterminant},
          {"flipped_triangles", r.flipped},
          {"constraint_residual_mm", r.constraintResidual},
          {"reference_x_height_mm", finite(r.referenceXHeightMm)},
          {"restored_x_height_mm", finite(r.restoredXHeightMm)},
          {"scale", r.scale},
          {"filled_holes", r.filledHoles},
          {"fill_faces", r.fillFaces},
          {"newton_iterations", r.iterations},
          {"constraint_substeps", r.substeps}};
}

// Removes the staging folder unless the result was moved into place.
struct StagingFolder {
  fs::path path;
  bool keep = false;
  ~StagingFolder() {
    std::error_code e;
    if (!keep) fs::remove_all(path, e);
  }
};

// An id not yet in `taken` (and now in it): `id` itself, or with -2, -3, … appended.
std::string freeId(std::set<std::string>& taken, const std::string& id) {
  std::string out = id;
  for (int k = 2; taken.count(out) > 0; ++k) out = id + "-" + std::to_string(k);
  taken.insert(out);
  return out;
}

// User constraints first; automatic ones join them. Their ids already name them (auto-…); one
// that a given constraint of the same list holds too is numbered apart, so none clash.
void merge(ConstraintSet& into, const ConstraintSet& detected) {
  const auto ids = [](const auto& list) {
    std::set<std::string> taken;
    for (const auto& item : list) taken.insert(item.id);
    return taken;
  };
  std::set<std::string> lines = ids(into.lines), verticals = ids(into.verticals), scales = ids(into.scales);
  for (TextLine line : detected.lines) {
    line.id = freeId(lines, line.id);
    into.lines.push_back(std::move(line));
  }
  for (Vertical v : detected.verticals) {
    v.id = freeId(verticals, v.id);
    into.verticals.push_back(std::move(v));
  }
  for (ScaleSample s : detected.scales) {
    s.id = freeId(scales, s.id);
    into.scales.push_back(std::move(s));
  }
  if (!std::isfinite(into.nominalXHeightMm)) into.nominalXHeightMm = detected.nominalXHeightMm;
}

}  // namespace

Status RestoreSideOptions::Check() const {
  if (!constraints && !automatic) {
    return Error{ErrorCode::BadInput, "restore needs constraints: a constraints file, automatic detection, or both"};
  }
  if (!(dpi >= 50 && dpi <= 2400)) return Error{ErrorCode::BadInput, "the raster resolution must be 50–2400 DPI"};
  if (nominalXHeightMm && !(*nominalXHeightMm > 0)) return Error{ErrorCode::BadInput, "the nominal x-height must be positive"};
  return detection.Check();
}

Result<RestoreSideResult> restoreTexturedMesh(const fs::path& meshPath, const fs::path& outFolder,
                                              const RestoreSideOptions& options, const JobContext& context) {
  const auto start = Clock::now();
  if (auto s = options.Check(); !s) return s.error();
  std::error_code ec;
  if (fs::exists(outFolder, ec) && (!fs::is_directory(outFolder, ec) || !fs::is_empty(outFolder, ec))) {
    return Error{ErrorCode::Conflict, outFolder.string() + " exists and is not an empty folder"};
  }
  auto mesh = mesh::readObj(meshPath);
  if (!mesh) return mesh.error();
  if (auto s = mesh::validateMesh(*mesh); !s) return Error{ErrorCode::BadInput, meshPath.string() + ": " + s.error().message};
  auto texture = loadTexture(*mesh, meshPath.parent_path());
  if (!texture) return texture.error();

  ConstraintSet constraints = options.constraints.value_or(ConstraintSet{});
  // The automatic mode's first restoration (for the margins) has closed the holes and analysed
  // the field of this mesh; the solve below starts from it.
  std::shared_ptr<Restorer> restorer;
  if (options.automatic) {
    auto detected = detectConstraintsDetailed(*mesh, *texture, options.detection, context.slice(0.0, 0.4));
    if (!detected) return detected.error();
    merge(constraints, detected->constraints);
    restorer = std::move(detected->restorer);
  }
  if (options.nominalXHeightMm) constraints.nominalXHeightMm = *options.nominalXHeightMm;

  if (!restorer) {
    auto created = Restorer::create(mesh->V, mesh->F);
    if (!created) return created.error();
    restorer = std::make_shared<Restorer>(std::move(created).value());
  }
  if (auto s = restorer->setConstraints(constraints); !s) return s.error();
  auto restored = restorer->solve(context.slice(0.4, 0.8));
  if (!restored) return restored.error();
  const Eigen::MatrixX2d& uv = restored->uv;
  // flat.obj keeps the solver's frame (x right, y up); the raster goes through (u, H − v), the
  // page frame with v down, so the text reads upright in flattened.tif.
  const double height = uv.col(1).maxCoeff();
  Eigen::MatrixX2d pageUv(uv.rows(), 2);
  pageUv.col(0) = uv.col(0);
  pageUv.col(1) = height - uv.col(1).array();

  const fs::path parent = outFolder.has_parent_path() ? outFolder.parent_path() : fs::path(".");
  StagingFolder staging{parent / (".recto-tmp-" + outFolder.filename().string() + "-" + std::to_string(::getpid()))};
  fs::remove_all(staging.path, ec);
  if (!fs::create_directories(staging.path, ec) && ec) {
    return Error{ErrorCode::Io, "cannot create " + staging.path.string() + ": " + ec.message()};
  }
  mesh::TriangleMesh flat;
  flat.V.resize(uv.rows(), 3);
  flat.V << uv, Eigen::VectorXd::Zero(uv.rows());
  flat.F = mesh->F;
  if (auto s = mesh::writeObj(staging.path / "flat.obj", flat); !s) return s.error();

  const auto rasterStart = Clock::now();
  FlatRasterOptions rasterOptions;
  rasterOptions.pixelsPerMm = options.dpi / 25.4;
  auto raster = renderFlatRaster(*mesh, *texture, pageUv, rasterOptions, context.slice(0.8, 0.9));
  if (!raster) return raster.error();
  if (auto s = writeRasterTiff(staging.path / "flattened.tif", *raster); !s) return s.error();
  RestoreSideResult result;
  if (options.normaliseColour) {
    auto even = normaliseColour(*raster, {}, context.slice(0.9, 1.0));
    if (!even) return even.error();
    if (auto s = writeRasterTiff(staging.path / "flattened-normalised.tif", *even); !s) return s.error();
    result.normalised = true;
  }
  const double rasterSeconds = secondsSince(rasterStart);
  if (auto s = writeConstraints(staging.path / "constraints.json", restorer->constraints()); !s) return s.error();

  const RestoreReport& report = restored->report;
  nlohmann::json json = reportJson(report);
  json["format"] = "recto-restoration/1";
  json["mesh"] = meshPath.string();
  json["vertices"] = uv.rows();
  json["faces"] = mesh->F.rows();
  json["automatic"] = options.automatic;
  json["page_mm"] = {uv.col(0).maxCoeff() - uv.col(0).minCoeff(), height - uv.col(1).minCoeff()};
  json["raster"] = {{"dpi", options.dpi}, {"width", raster->width}, {"height", raster->height},
                    {"normalised", result.normalised}};
  json["orientation"] =
      "flat.obj: x right, y up (faces counter-clockwise from +z); flattened.tif: (x, page height - y), text upright";
  json["timings_s"] = {{"field", report.fieldSeconds},
                       {"inversion", report.inversionSeconds},
                       {"solve", report.totalSeconds},
                       {"raster", rasterSeconds},
                       {"total", secondsSince(start)}};
  result.reportJson = json.dump(2) + "\n";
  if (auto s = writeFileDurably(staging.path / "report.json", result.reportJson); !s) return s.error();
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "the restoration was stopped"};
  if (fs::exists(outFolder, ec)) fs::remove(outFolder, ec);  // an empty folder the caller made
  fs::rename(staging.path, outFolder, ec);
  if (ec) return Error{ErrorCode::Io, "cannot move the result to " + outFolder.string() + ": " + ec.message()};
  staging.keep = true;
  if (auto s = syncDirectory(parent); !s) return s.error();

  result.report = report;
  result.constraints = restorer->constraints();
  result.rasterWidth = raster->width;
  result.rasterHeight = raster->height;
  result.pageWidthMm = json["page_mm"][0].get<double>();
  result.pageHeightMm = json["page_mm"][1].get<double>();
  return result;
}

}  // namespace recto::restore
