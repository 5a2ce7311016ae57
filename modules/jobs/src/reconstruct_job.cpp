#include "recto/jobs/reconstruct_job.h"

#include <nlohmann/json.hpp>

#include <ctime>
#include <iomanip>
#include <sstream>

#include "recto/reconstruct/colmap_model.h"

namespace recto::jobs {
namespace fs = std::filesystem;

std::string newRunFolder(const db::Book& book, const std::string& sideLabel, const std::string& kind) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
  const std::string base = "derived/" + sideLabel + "/" + kind + "-" + stamp;
  std::string name = base;
  std::error_code ec;
  for (int n = 2; fs::exists(book.resolve(name), ec) ||
                  fs::exists(reconstruct::stagingFolderFor(book.resolve(name)), ec);
       ++n) {
    name = base + "-" + std::to_string(n);
  }
  return name;
}

namespace {

// The parameters worth recording to reproduce a run.
std::string parametersJson(const reconstruct::ReconstructionOptions& o) {
  return nlohmann::json{{"camera_model", reconstruct::cameraModelName(o.sfm.cameraModel)},
                        {"matcher", int(o.sfm.matcher)},
                        {"sfm_max_image_size", o.sfm.maxImageSize},
                        {"keep_exif_focal_length", o.sfm.keepExifFocalLength},
                        {"refine_focal_after_mapping", o.sfm.refineFocalAfterMapping},
                        {"rescue_unregistered", o.sfm.rescueUnregistered},
                        {"dense_max_image_size", o.dense.maxImageSize},
                        {"dense_iterations", o.dense.iterations},
                        {"dense_window_radius", o.dense.windowRadius},
                        {"dense_view_facing_seed_share", o.dense.viewFacingSeedShare},
                        {"dense_bilateral_sigma_grey", o.dense.bilateralSigmaGrey},
                        {"dense_source_cost_cap", o.dense.sourceCostCap},
                        {"dense_cap_sources_that_cannot_judge", o.dense.capSourcesThatCannotJudge},
                        {"dense_min_consistent_views", o.dense.minConsistentViews},
                        {"dense_min_consistent_views_where_hidden", o.dense.minConsistentViewsWhereHidden},
                        {"mesh_outlier_quantile", o.surface.outlierQuantile},
                        {"mesh_outlier_margin", o.surface.outlierMargin},
                        {"trim_min_neighbours", o.surface.trim.minNeighbours},
                        {"table_max_under_share", o.cleanup.table.maxUnderShare},
                        {"table_iterations", o.cleanup.table.iterations},
                        {"target_triangles", o.cleanup.targetTriangles},
                        {"close_gaps", o.gaps.enabled},
                        {"gap_dark_luma", o.gaps.darkLuma},
                        {"gap_sheet_share", o.gaps.sheetShare},
                        {"texture_max_dpi", o.texture.maxTexelsPerMm * 25.4},
                        {"blend_count", o.views.blendCount}}
      .dump();
}

// The output hashes of one step: files whose path starts with one of `prefixes`.
std::vector<std::string> hashesUnder(const reconstruct::ReconstructionReport& report,
                                     std::initializer_list<const char*> prefixes) {
  std::vector<std::string> out;
  for (const auto& [path, hash] : report.outputHashes) {
    for (const char* prefix : prefixes) {
      if (path.rfind(prefix, 0) == 0) out.push_back(hash);
    }
  }
  return out;
}

// One line for a step's event in the paradata log: what the step produced, and how long it took.
std::string stepMessage(const reconstruct::ReconstructionReport& report, const std::string& step, double seconds) {
  std::ostringstream out;
  if (step == "sfm") {
    out << report.registeredImages << " of " << report.images << " photographs registered";
    if (report.rescuedImages > 0) out << " (" << report.rescuedImages << " rescued)";
    out << ", " << report.sparsePoints << " sparse points, " << std::setprecision(3) << report.reprojectionErrorPx
        << " px mean reprojection error";
  } else if (step == "scale") {
    out << report.scale.method << ", " << std::setprecision(6) << report.scale.mmPerUnit << " mm/unit";
  } else if (step == "dense") {
    out << report.densePoints << " dense points";
  } else if (step == "clean") {
    out << report.triangles << " triangles";
    if (report.gaps.holes > 0) {
      out << "; of " << report.gaps.holes << " holes " << report.gaps.closed << " closed as gaps in the data, "
          << report.gaps.seeThrough + report.gaps.unseen + report.gaps.folded << " kept";
    }
    for (const std::string& notice : report.notices) out << "; " << notice;  // notices come from the clean-up and the gaps
  } else if (step == "texture") {
    out << report.atlasWidth << "×" << report.atlasHeight << " atlas";
  }
  if (out.tellp() > 0) out << ", ";
  out << std::fixed << std::setprecision(1) << seconds << " s";
  return out.str();
}

}  // namespace

Result<SideReconstruction> reconstructSideInBook(db::Book& book, const std::string& sideLabel,
                                                 const reconstruct::ReconstructionOptions& options,
                                                 const JobContext& context) {
  db::Catalogue& catalogue = book.catalogue();
  auto side = catalogue.findSide(sideLabel);
  if (!side) return side.error();
  const std::vector<db::ImageRecord> images = catalogue.images(side->id);
  if (images.size() < 3) {
    return Error{ErrorCode::BadInput, "side " + side->label() + " has " + std::to_string(images.size()) +
                                          (images.size() == 1 ? " photograph" : " photographs") +
                                          "; a reconstruction needs at least 3"};
  }
  std::vector<std::string> inputHashes;
  for (const auto& image : images) inputHashes.push_back(image.sha256);
  const fs::path imageFolder = book.resolve(images.front().path).parent_path();
  const std::string relative = newRunFolder(book, side->label(), "reconstruction");
  const fs::path folder = book.resolve(relative);
  std::error_code ec;
  fs::create_directories(folder.parent_path(), ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + folder.parent_path().string() + ": " + ec.message()};

  const std::string parameters = parametersJson(options);
  auto report = reconstruct::reconstructSide(imageFolder, folder, options, context);
  if (!report) {
    db::Event failure;
    failure.type = "reconstruct";
    failure.parametersJson = parameters;
    failure.inputHashes = inputHashes;
    failure.outcome = db::Outcome::Failure;
    failure.message = report.error().message;
    failure.folioId = side->folioId;
    failure.sideId = side->id;
    catalogue.recordEvent(failure);
    return report.error();
  }

  // Camera poses as written (the metric frame), matched to their masters by file name.
  auto model = reconstruct::readColmapModel(folder / "sparse");
  if (!model) return model.error();
  std::vector<db::CameraPoseRecord> poses;
  for (const reconstruct::Camera& camera : model->cameras) {
    db::CameraPoseRecord pose;
    pose.imageName = camera.imageName;
    for (const auto& image : images) {
      if (fs::path(image.path).filename() == camera.imageName) pose.imageId = image.id;
    }
    pose.cameraModel = reconstruct::cameraModelName(camera.intrinsics.model);
    pose.width = camera.intrinsics.width;
    pose.height = camera.intrinsics.height;
    pose.paramsJson = nlohmann::json(camera.intrinsics.params).dump();
    pose.q = {camera.rotation.w(), camera.rotation.x(), camera.rotation.y(), camera.rotation.z()};
    pose.t = {camera.translation.x(), camera.translation.y(), camera.translation.z()};
    poses.push_back(std::move(pose));
  }

  db::ReconstructionRecord record;
  record.sideId = side->id;
  record.folder = relative;
  record.colmapVersion = report->colmapVersion;
  record.parametersJson = parameters;
  record.images = report->images;
  record.registeredImages = report->registeredImages;
  record.sparsePoints = report->sparsePoints;
  record.densePoints = report->densePoints;
  record.triangles = report->triangles;
  record.reprojectionErrorPx = report->reprojectionErrorPx;
  record.mmPerUnit = report->scale.mmPerUnit;
  record.scaleUncertainty = report->scale.relativeUncertainty;
  record.scaleSource = report->scale.method;
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [name, seconds] : report->stepSeconds) timings[name] = seconds;
  record.timingsJson = timings.dump();
  record.outputHashesJson = nlohmann::json(report->outputHashes).dump();

  SideReconstruction result;
  result.folder = folder;
  {
    auto lock = book.database().lock();
    db::Transaction tx(book.database());
    result.reconstructionId = catalogue.addReconstruction(record, poses);
    // One event per step; each step's inputs are the previous step's outputs.
    struct StepFiles {
      const char* step;
      std::initializer_list<const char*> prefixes;
    };
    const StepFiles steps[] = {{"sfm", {"sparse/"}},       {"scale", {"sparse/"}},
                               {"dense", {"dense/"}},      {"mesh", {"mesh/surface.ply"}},
                               {"clean", {"mesh/sheet.ply"}}, {"texture", {"texture/", "provenance/"}}};
    std::vector<std::string> previous = inputHashes;
    for (const auto& [name, seconds] : report->stepSeconds) {
      db::Event e;
      e.type = "reconstruct-" + name;
      e.parametersJson = nlohmann::json{{"reconstruction", relative}, {"seconds", seconds}}.dump();
      e.inputHashes = previous;
      for (const StepFiles& s : steps) {
        if (name == s.step) e.outputHashes = hashesUnder(*report, s.prefixes);
      }
      e.folioId = side->folioId;
      e.sideId = side->id;
      e.message = stepMessage(*report, name, seconds);
      catalogue.recordEvent(e);
      if (!e.outputHashes.empty()) previous = e.outputHashes;
    }
    db::Event done;
    done.type = "reconstruct";
    done.parametersJson = parameters;
    done.inputHashes = inputHashes;
    done.outputHashes = hashesUnder(*report, {""});
    done.message = std::to_string(report->registeredImages) + " of " + std::to_string(report->images) +
                   " photographs registered, " + std::to_string(report->triangles) + " triangles, in " + relative;
    done.folioId = side->folioId;
    done.sideId = side->id;
    catalogue.recordEvent(done);
    catalogue.setSideStatus(side->id, db::SideStatus::Reconstructed);
    tx.commit();
  }
  result.report = std::move(report).value();
  return result;
}

}  // namespace recto::jobs
