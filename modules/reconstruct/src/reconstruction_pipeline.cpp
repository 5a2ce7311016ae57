#include "recto/reconstruct/reconstruction_pipeline.h"

#include <nlohmann/json.hpp>

#include <chrono>

#include "recto/core/durable_file.h"
#include "recto/core/log.h"
#include "recto/core/sha256.h"
#include "recto/mesh/mesh_io.h"
#include "recto/mesh/topology.h"
#include "recto/reconstruct/sheet_texture.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;

Status ReconstructionOptions::Check() const {
  for (const Status& s : {sfm.Check(), checker.Check(), dense.Check(), surface.Check(), cleanup.Check(),
                          gaps.Check(), views.Check(), texture.Check()}) {
    if (!s) return s;
  }
  if (knownDistance && !(knownDistance->distanceMm > 0 && (knownDistance->a - knownDistance->b).norm() > 0)) {
    return Error{ErrorCode::BadInput, "the known distance needs two different points and a positive length in mm"};
  }
  return {};
}

namespace {

// parent / (prefix + name + suffix) for outFolder = parent / name, with or without a trailing slash.
fs::path besideOutFolder(const fs::path& outFolder, const std::string& prefix, const std::string& suffix) {
  const fs::path out = outFolder.lexically_normal();
  const fs::path name = out.has_filename() ? out.filename() : out.parent_path().filename();
  const fs::path parent = out.has_filename() ? out.parent_path() : out.parent_path().parent_path();
  return parent / (prefix + name.string() + suffix);
}

}  // namespace

fs::path stagingFolderFor(const fs::path& outFolder) { return besideOutFolder(outFolder, ".", ".partial"); }
fs::path failedFolderFor(const fs::path& outFolder) { return besideOutFolder(outFolder, "", ".failed"); }

std::string ReconstructionReport::json() const {
  nlohmann::json steps = nlohmann::json::object();
  double total = 0;
  for (const auto& [name, seconds] : stepSeconds) {
    steps[name] = seconds;
    total += seconds;
  }
  nlohmann::json j = {
      {"format", "recto-reconstruction/1"},
      {"colmap_version", colmapVersion},
      {"images", images},
      {"registered_images", registeredImages},
      {"rescued_images", rescuedImages},
      {"affine_feature_images", affineImages},
      {"focal_lengths", focalLengthsKept ? "kept from EXIF" : "refined"},
      {"focal_resets", focalResets},
      {"sparse_points", sparsePoints},
      {"dense_points", densePoints},
      {"triangles", triangles},
      {"mean_reprojection_error_px", reprojectionErrorPx},
      {"scale",
       {{"method", scale.method},
        {"mm_per_unit", scale.mmPerUnit},
        {"relative_uncertainty", scale.relativeUncertainty},
        {"views", scale.views},
        {"refined_views", scale.refinedViews},
        {"rms_reprojection_px", scale.rmsReprojectionPx}}},
      {"frame", tableFound ? "mm, table plane z = 0, z up" : "mm, COLMAP's orientation"},
      {"cleanup",
       {{"table_faces", cleanup.tableFaces},
        {"checker_faces", cleanup.checkerFaces},
        {"stray_components", cleanup.strayComponents},
        {"sheet_area", cleanup.sheetArea},  // the frame's unit squared, before holes are filled
        {"largest_stray_area", cleanup.largestStrayArea},
        {"holes_filled", cleanup.holesFilled},
        {"holes_kept", cleanup.holesKept},
        {"handles_cut", cleanup.handlesCut},
        {"disc", cleanup.disc}}},
      {"gaps",
       {{"holes", gaps.holes},
        {"closed", gaps.closed},
        {"see_through", gaps.seeThrough},
        {"unseen", gaps.unseen},
        {"folded", gaps.folded},
        {"added_faces", gaps.addedFaces}}},
      {"texture", {{"atlas", {atlasWidth, atlasHeight}}, {"texels_per_mm", texelsPerMm}}},
      {"seconds", steps},
      {"total_seconds", total},
      {"outputs", outputHashes},
      {"notices", notices},
  };
  return j.dump(2) + "\n";
}

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

mesh::TriangleMesh cloudAsMesh(const DenseCloud& cloud) {
  mesh::TriangleMesh m;
  m.V = cloud.points;
  m.N = cloud.normals;
  m.C = cloud.colours;
  m.F.resize(0, 3);
  return m;
}

// Every file under `folder`, relative to it, with its SHA-256 (the paradata of the run).
Result<std::map<std::string, std::string>> hashOutputs(const fs::path& folder) {
  std::map<std::string, std::string> hashes;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string rel = fs::relative(it->path(), folder).generic_string();
    if (rel.rfind("log/", 0) == 0 || rel == "report.json") continue;
    auto hash = sha256File(it->path());
    if (!hash) return hash.error();
    hashes[rel] = *hash;
  }
  if (ec) return Error{ErrorCode::Io, "cannot list " + folder.string() + ": " + ec.message()};
  return hashes;
}

Status prepareFolders(const fs::path& outFolder, const fs::path& staging) {
  std::error_code ec;
  if (fs::exists(outFolder, ec) && !fs::is_empty(outFolder, ec)) {
    return Error{ErrorCode::Conflict, outFolder.string() + " already holds a reconstruction; choose a new folder"};
  }
  // A staging folder left by a killed run is only ever a half result: start afresh.
  fs::remove_all(staging, ec);
  if (ec) return Error{ErrorCode::Io, "cannot remove the old partial run " + staging.string() + ": " + ec.message()};
  for (const char* sub : {"sparse", "dense", "mesh", "log"}) {
    fs::create_directories(staging / sub, ec);
    if (ec) return Error{ErrorCode::Io, "cannot create " + (staging / sub).string() + ": " + ec.message()};
  }
  return {};
}

// The scale of the run: the colour checker, else the user's two points, else (if allowed) none.
Result<MetricScale> findScale(const SparseModel& model, const fs::path& imageFolder, const ReconstructionOptions& options,
                              const JobContext& context) {
  auto checker = scaleFromColourChecker(model, imageFolder, options.checker, context);
  if (checker) return checker;
  if (checker.error().code == ErrorCode::Cancelled) return checker.error();
  log::warning("reconstruct", "colour checker: " + checker.error().message);
  if (options.knownDistance) {
    return scaleFromKnownDistance(options.knownDistance->a, options.knownDistance->b, options.knownDistance->distanceMm);
  }
  if (options.requireScale) {
    return Error{ErrorCode::BadInput, "no metric scale: " + checker.error().message +
                                          "; photograph the colour checker in the overview images, or give two "
                                          "points with a known distance"};
  }
  MetricScale none;
  none.method = "none";
  return none;
}

// Winds the faces so their normals face the cameras (the photographed side): a flattening keeps
// the winding, so a sheet wound the other way would be restored mirrored.
void orientTowardsCameras(mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras) {
  double facing = 0;
  for (Eigen::Index f = 0; f < sheet.F.rows(); ++f) {
    const Eigen::Vector3d a = sheet.V.row(sheet.F(f, 0)), b = sheet.V.row(sheet.F(f, 1)), c = sheet.V.row(sheet.F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a), centre = (a + b + c) / 3.0;
    for (const Camera& camera : cameras) facing += n.dot((camera.centre() - centre).normalized());
  }
  if (facing < 0) {
    sheet.F.col(1).swap(sheet.F.col(2));
    if (sheet.N.rows() == sheet.V.rows()) sheet.N = -sheet.N;
  }
}

// The whole chain into the staging folder, renamed to outFolder at the end. `staged` tells
// whether the staging folder is this run's (it was cleared and created).
Result<ReconstructionReport> reconstructInto(const fs::path& imageFolder, const fs::path& outFolder,
                                             const ReconstructionOptions& options, const JobContext& context,
                                             bool& staged) {
  if (auto s = options.Check(); !s) return s.error();
  std::error_code ec;
  if (!fs::is_directory(imageFolder, ec)) return Error{ErrorCode::NotFound, imageFolder.string() + ": no such folder"};
  const fs::path staging = stagingFolderFor(outFolder);
  if (auto s = prepareFolders(outFolder, staging); !s) return s.error();
  staged = true;
  ReconstructionReport report;
  auto step = [&](const char* name, Clock::time_point t0) { report.stepSeconds.emplace_back(name, secondsSince(t0)); };

  // 1. Structure from motion, in COLMAP's own units and frame.
  auto t0 = Clock::now();
  auto version = colmapVersion(options.sfm.colmapExecutable, staging / "log" / "colmap-version.log");
  if (!version) return version.error();
  report.colmapVersion = *version;
  auto sfm = runColmapSfm(imageFolder, staging / "colmap", options.sfm, context.slice(0.0, 0.25));
  if (!sfm) return sfm.error();
  step("sfm", t0);
  report.images = sfm->inputImages;
  report.registeredImages = sfm->registeredImages;
  report.rescuedImages = sfm->rescuedImages;
  report.affineImages = sfm->affineImages;
  report.focalLengthsKept = sfm->focalLengthsKept;
  report.focalResets = sfm->focalResets;
  report.sparsePoints = Eigen::Index(sfm->model.points.size());
  report.reprojectionErrorPx = sfm->model.meanReprojectionError();
  SparseModel model = std::move(sfm->model);

  // 2. Metric scale; everything after this is in millimetres.
  t0 = Clock::now();
  auto scale = findScale(model, imageFolder, options, context.slice(0.25, 0.3));
  if (!scale) return scale.error();
  report.scale = *scale;
  const Similarity toMm = metricFrame(scale->mmPerUnit);
  applySimilarity(toMm, model);
  step("scale", t0);

  // 3. Dense stereo.
  t0 = Clock::now();
  auto dense = denseStereo(model, imageFolder, options.dense, context.slice(0.3, 0.65));
  if (!dense) return dense.error();
  mesh::TriangleMesh cloud = cloudAsMesh(*dense);
  report.densePoints = cloud.V.rows();
  step("dense", t0);

  // 4. Poisson surface, trimmed to the points.
  t0 = Clock::now();
  context.progress(0.65, "meshing");
  auto surface = meshPointCloud(cloud, staging / "mesh" / "poisson", options.surface, context.slice(0.65, 0.75));
  if (!surface) return surface.error();
  step("mesh", t0);

  // 5. Clean-up to one disc-shaped sheet, without table and checker.
  t0 = Clock::now();
  SheetCleanupOptions cleanupOptions = options.cleanup;
  if (scale->method != "two points" && scale->method != "none") {
    for (const Eigen::Vector3d& corner : scale->checkerCorners) cleanupOptions.checkerCorners.push_back(toMm.apply(corner));
  }
  auto cleaned = cleanUpSheet(surface->mesh, cleanupOptions, context.slice(0.75, 0.78));
  if (!cleaned) return cleaned.error();
  report.cleanup = cleaned->report;
  // Told to the photographer, who can still take the close-ups that would join the piece.
  if (std::string notice = strayPieceNotice(cleaned->report, cleanupOptions, scale->method == "none" ? "unit" : "mm");
      !notice.empty()) {
    log::warning("reconstruct", notice);
    report.notices.push_back(std::move(notice));
  }
  mesh::TriangleMesh sheet = std::move(cleaned->sheet);
  mesh::TriangleMesh poisson = std::move(surface->mesh);
  // Turn the frame so the table is z = 0 with z up, as the synthetic truth and the viewer expect.
  if (cleaned->report.table.inliers > 0) {
    report.tableFound = true;
    const Similarity level = metricFrame(1.0, cleaned->report.table.normal, cleaned->report.table.offset);
    applySimilarity(level, model);
    applySimilarity(level, cloud);
    applySimilarity(level, poisson);
    applySimilarity(level, sheet);
  }
  orientTowardsCameras(sheet, model.cameras);
  // Holes kept for their size that the photographs show parchment across are gaps in the data
  // (a step off by default, DataGapOptions::enabled). Where it fails, the sheet goes on as the
  // clean-up left it.
  if (options.gaps.enabled) {
    auto gaps = closeDataGaps(sheet, model.cameras, imageFolder, options.gaps, context.slice(0.78, 0.8));
    if (gaps) {
      report.gaps = *gaps;
    } else if (gaps.error().code == ErrorCode::Cancelled) {
      return gaps.error();
    } else {
      std::string notice = "the holes were left as the clean-up kept them: " + gaps.error().message;
      log::warning("reconstruct", notice);
      report.notices.push_back(std::move(notice));
    }
  }
  report.cleanup.disc = mesh::checkDisc(sheet.F, int(sheet.V.rows())).isOk();
  report.triangles = sheet.F.rows();
  step("clean", t0);

  // Intermediate results, in the final frame.
  t0 = Clock::now();
  if (auto s = writeColmapModelText(staging / "sparse", model); !s) return s.error();
  DenseCloud fused = std::move(dense).value();
  fused.points = cloud.V;
  fused.normals = cloud.N;
  if (auto s = writeDenseCloudPly(staging / "dense" / "fused.ply", fused); !s) return s.error();
  if (auto s = mesh::writePly(staging / "mesh" / "surface.ply", poisson); !s) return s.error();
  if (auto s = mesh::writePly(staging / "mesh" / "sheet.ply", sheet); !s) return s.error();

  // 6. Texture and provenance.
  auto seen = seeSheet(sheet.V, sheet.F, model.cameras, options.views, context.slice(0.8, 0.85));
  if (!seen) return seen.error();
  auto textured = textureSheet(sheet, model.cameras, *seen, imageFolder, staging, options.texture,
                               context.slice(0.85, 1.0));
  if (!textured) return textured.error();
  report.atlasWidth = textured->atlasWidth;
  report.atlasHeight = textured->atlasHeight;
  report.texelsPerMm = textured->texelsPerMm;
  step("texture", t0);

  // COLMAP's working files are not part of the result; its logs are.
  for (const auto& entry : fs::directory_iterator(staging / "colmap" / "log", ec)) {
    fs::rename(entry.path(), staging / "log" / entry.path().filename(), ec);
  }
  if (fs::exists(surface->logFile, ec)) fs::rename(surface->logFile, staging / "log" / "poisson.log", ec);
  fs::remove_all(staging / "colmap", ec);
  fs::remove_all(staging / "mesh" / "poisson", ec);

  auto hashes = hashOutputs(staging);
  if (!hashes) return hashes.error();
  report.outputHashes = std::move(hashes).value();
  if (auto s = writeFileDurably(staging / "report.json", report.json()); !s) return s.error();
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "the reconstruction was stopped"};
  fs::remove(outFolder, ec);  // an empty folder the caller made
  fs::rename(staging, outFolder, ec);
  if (ec) return Error{ErrorCode::Io, "cannot move " + staging.string() + " to " + outFolder.string() + ": " + ec.message()};
  if (auto s = syncDirectory(outFolder.parent_path().empty() ? fs::path(".") : outFolder.parent_path()); !s) {
    return s.error();
  }
  context.progress(1.0, "done");
  return report;
}

// A failed run keeps only its logs, in `failed`/log/, and the message names them there.
std::string keepLogsOfFailedRun(const fs::path& staging, const fs::path& failed, std::string message) {
  std::error_code ec;
  fs::remove_all(failed, ec);  // an earlier failure of the same run name
  fs::create_directories(failed / "log", ec);
  if (ec) return message;  // the logs stay in the staging folder the message names
  for (const fs::path& logs : {staging / "colmap" / "log", staging / "log", staging / "mesh" / "poisson"}) {
    for (const auto& entry : fs::directory_iterator(logs, ec)) {
      if (!entry.is_regular_file() || (logs.filename() == "poisson" && entry.path().extension() != ".log")) continue;
      fs::rename(entry.path(), failed / "log" / entry.path().filename(), ec);
    }
    const std::string from = logs.string(), to = (failed / "log").string();
    for (std::size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size())) {
      message.replace(at, from.size(), to);
    }
  }
  fs::remove_all(staging, ec);
  return message;
}

}  // namespace

Result<ReconstructionReport> reconstructSide(const fs::path& imageFolder, const fs::path& outFolder,
                                             const ReconstructionOptions& options, const JobContext& context) {
  bool staged = false;
  auto report = reconstructInto(imageFolder, outFolder, options, context, staged);
  if (report || !staged) return report;
  const fs::path staging = stagingFolderFor(outFolder);
  if (report.error().code == ErrorCode::Cancelled) {
    std::error_code ec;
    fs::remove_all(staging, ec);  // asked to stop: nothing to inspect
    return report.error();
  }
  return Error{report.error().code, keepLogsOfFailedRun(staging, failedFolderFor(outFolder), report.error().message)};
}

}  // namespace recto::reconstruct
