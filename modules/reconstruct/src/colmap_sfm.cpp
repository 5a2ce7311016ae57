#include "recto/reconstruct/colmap_sfm.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "recto/capture/image_probe.h"
#include "recto/core/child_process.h"
#include "recto/core/durable_file.h"
#include "recto/core/log.h"
#include "colmap_child.h"
#include "recto/reconstruct/colmap_database.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;
namespace {

// The mapper's flags that keep every camera's focal length at its EXIF value.
const std::vector<std::string> kKeepFocal = {"--Mapper.ba_refine_focal_length", "0"};

// One COLMAP command: its arguments, the share of the whole run it stands for, and how to
// read a progress fraction off its output.
struct Step {
  std::string name;       // for messages: "feature extraction"
  std::string command;    // colmap sub-command
  std::vector<std::string> arguments;
  double begin, end;      // share of the run
  std::function<std::optional<double>(const std::string&)> progressOf;
};

std::optional<double> fractionOf(const std::smatch& m, int done, int total) {
  const double t = std::stod(m[std::size_t(total)].str());
  return t > 0 ? std::optional<double>(std::stod(m[std::size_t(done)].str()) / t) : std::nullopt;
}

Status runStep(const Step& step, const SfmOptions& options, const fs::path& logFile, const JobContext& context) {
  std::vector<std::string> arguments{step.command};
  arguments.insert(arguments.end(), step.arguments.begin(), step.arguments.end());
  const ChildProcessOptions child = detail::colmapChild(options.colmapExecutable, std::move(arguments), logFile);
  context.progress(step.begin, step.name);
  auto result = runChildProcess(
      child,
      [&](std::string_view line) {
        if (auto f = step.progressOf(std::string(line))) {
          context.progress(step.begin + (step.end - step.begin) * std::min(1.0, *f), step.name);
        }
      },
      context);
  if (!result) {
    if (result.error().code == ErrorCode::NotFound) {
      return Error{ErrorCode::NotFound, "COLMAP is not available (" + result.error().message +
                                            "); install the Debian package colmap"};
    }
    return result.error();
  }
  if (result->exitCode != 0 || result->signal != 0) {
    std::string last = result->lastLines;
    while (!last.empty() && last.back() == '\n') last.pop_back();
    if (auto nl = last.rfind('\n'); nl != std::string::npos) last = last.substr(nl + 1);
    return Error{ErrorCode::Internal, "COLMAP " + step.name + " failed (" +
                                          (result->signal != 0 ? "killed by signal " + std::to_string(result->signal)
                                                               : "exit " + std::to_string(result->exitCode)) +
                                          "): " + last + " — see " + logFile.string()};
  }
  return {};
}

int countImages(const fs::path& folder) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) n += e.is_regular_file() && capture::looksLikeImageFile(e.path());
  return n;
}

// The model with most cameras among the folders COLMAP's mapper wrote under `sparse`.
Status keepLargestModel(const fs::path& sparse, SfmResult& result) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sparse, ec)) {
    if (!entry.is_directory()) continue;
    auto model = readColmapModel(entry.path());
    if (!model) return model.error();
    if (model->cameras.size() > result.model.cameras.size()) {
      result.model = std::move(model).value();
      result.modelFolder = entry.path();
    }
  }
  if (ec) return Error{ErrorCode::Io, "cannot list " + sparse.string() + ": " + ec.message()};
  return {};
}

// COLMAP's own focal prior is the 35 mm equivalent over 35 mm, 2.9 % long for a full-frame
// camera (measured on the synthetic sets, whose EXIF is exact); the focal plane's resolution,
// or the 35 mm equivalent over the frame's 36 mm, gives the camera's focal length in pixels.
// Returns the priors set, by image name.
Result<std::map<std::string, double>> setExifFocalPriors(const fs::path& imageFolder, const fs::path& database) {
  auto ids = readColmapImageIds(database);
  if (!ids) return ids.error();
  std::map<std::string, double> priors;
  for (const auto& [name, id] : *ids) {
    auto info = capture::probeImage(imageFolder / name);
    if (!info) continue;  // COLMAP read it; a probe failure only costs this image its prior
    if (auto f = capture::focalLengthPixels(info->exif, info->width)) priors[name] = *f;
  }
  auto changed = setColmapFocalPriors(database, priors);
  if (!changed) return changed.error();
  log::info("reconstruct", "focal length priors from EXIF for " + std::to_string(priors.size()) + " of " +
                               std::to_string(ids->size()) + " photographs (" + std::to_string(*changed) + " cameras)");
  return priors;
}

// The photographs the mapper left out get affine-simulated features in place of COLMAP's, are
// matched again (COLMAP skips the pairs whose matches are kept, so only theirs are redone),
// registered into the model and bundle-adjusted with it. Returns how many more images the
// model holds, and counts the photographs given affine features in result.affineImages.
Result<int> rescueUnregistered(const fs::path& imageFolder, const fs::path& runFolder, const fs::path& database,
                               const Step& matching, double begin, bool keepFocal, const std::string& threads,
                               SfmResult& result, const SfmOptions& options, const fs::path& logFile,
                               const JobContext& context) {
  auto ids = readColmapImageIds(database);
  if (!ids) return ids.error();
  std::set<std::string> registered;
  for (const Camera& c : result.model.cameras) registered.insert(c.imageName);
  std::vector<std::pair<std::string, int>> missing;
  for (const auto& [name, id] : *ids) {
    if (!registered.contains(name)) missing.emplace_back(name, id);
  }
  if (missing.empty()) return 0;
  const double share = 1.0 - begin;  // from the mapper's end to the run's
  for (std::size_t k = 0; k < missing.size(); ++k) {
    const auto& [name, id] = missing[k];
    context.progress(begin + share * 0.4 * double(k) / double(missing.size()), "affine features of " + name);
    auto features = detectAffineFeatures(imageFolder / name, options.rescueFeatures, context);
    if (!features) return features.error();
    log::info("reconstruct", name + " was left out by the mapper; " + std::to_string(features->frames.rows()) +
                                 " affine-simulated features replace its SIFT features");
    if (auto s = replaceColmapFeatures(database, id, *features); !s) return s.error();
    ++result.affineImages;
  }
  const fs::path rescued = runFolder / "sparse-rescued";
  std::error_code ec;
  fs::remove_all(rescued, ec);
  fs::create_directories(rescued, ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + rescued.string() + ": " + ec.message()};
  // One physical point yields near-twin features in several simulated views, which a cross
  // check would discard; the ratio test and the geometric verification remain.
  std::vector<std::string> matchArguments = matching.arguments;
  matchArguments.insert(matchArguments.end(), {"--SiftMatching.cross_check", "0"});
  std::vector<Step> steps = {
      {"matching with affine features", matching.command, matchArguments, begin + share * 0.4,
       begin + share * 0.7, matching.progressOf},
      {"registration of the left-out images", "image_registrator",
       {"--database_path", database.string(), "--input_path", result.modelFolder.string(), "--output_path",
        rescued.string(), "--Mapper.num_threads", threads},
       begin + share * 0.7, begin + share * 0.8, [](const std::string&) { return std::nullopt; }},
      {"bundle adjustment", "bundle_adjuster",
       {"--input_path", rescued.string(), "--output_path", rescued.string()},
       begin + share * 0.8, 1.0, [](const std::string&) { return std::nullopt; }},
  };
  if (keepFocal) {
    steps[1].arguments.insert(steps[1].arguments.end(), kKeepFocal.begin(), kKeepFocal.end());
    steps[2].arguments.insert(steps[2].arguments.end(), {"--BundleAdjustment.refine_focal_length", "0"});
  }
  for (const Step& step : steps) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "structure from motion cancelled"};
    if (auto s = runStep(step, options, logFile, context); !s) return s.error();
  }
  auto model = readColmapModel(rescued);
  if (!model) return model.error();
  const int gained = int(model->cameras.size()) - int(result.model.cameras.size());
  if (gained <= 0) return 0;
  result.model = std::move(model).value();
  result.modelFolder = rescued;
  return gained;
}

// Index of the first distortion parameter of a model (the parameter count when it has none).
std::size_t firstDistortionParameter(CameraModel model) {
  switch (model) {
    case CameraModel::SimpleRadial:
    case CameraModel::Radial: return 3;
    case CameraModel::OpenCV: return 4;
    default: return std::size_t(cameraModelParameterCount(model));
  }
}

// The focal-drift guard (SfmOptions::maxFocalDrift). A close-up of a nearly flat sheet lets
// bundle adjustment trade focal length for distance, and the sheet's depth in it then comes out
// scaled. Cameras whose focal length drifted that far are set back to their EXIF prior, and the
// model (as text, tracks included) is bundle-adjusted again with every focal length and
// distortion held. Their distortion went along with the focal length (one close-up's radial
// term once reached −1.39, bending its image by 19 % at the corners and its texture into
// arcs), so it is set to none: a close-up's narrow field hardly tells a radial term from the
// rest, and refined afresh it went to ±0.1–0.2 against the truth's 0.003–0.008. Returns how
// many cameras were reset.
Result<int> guardFocalDrift(const fs::path& runFolder, const std::map<std::string, double>& priors, SfmResult& result,
                            const SfmOptions& options, const fs::path& logFile, const JobContext& context) {
  if (!(options.maxFocalDrift > 0) || priors.empty()) return 0;
  SparseModel reset = result.model;
  std::map<int, double> factor;  // camera id → prior / refined focal length
  for (const Camera& c : reset.cameras) {
    const auto prior = priors.find(c.imageName);
    const double f = c.intrinsics.focalLength();
    if (prior == priors.end() || !(f > 0) || std::abs(f / prior->second - 1) <= options.maxFocalDrift) continue;
    factor[c.intrinsics.id] = prior->second / f;
  }
  if (factor.empty()) return 0;
  for (Camera& c : reset.cameras) {
    const auto k = factor.find(c.intrinsics.id);
    if (k == factor.end()) continue;
    const int focalParameters = c.intrinsics.model == CameraModel::Pinhole || c.intrinsics.model == CameraModel::OpenCV ? 2 : 1;
    for (int p = 0; p < focalParameters; ++p) c.intrinsics.params[std::size_t(p)] *= k->second;
    for (std::size_t p = firstDistortionParameter(c.intrinsics.model); p < c.intrinsics.params.size(); ++p) {
      c.intrinsics.params[p] = 0;
    }
  }
  const fs::path guarded = runFolder / "sparse-guarded";
  std::error_code ec;
  fs::remove_all(guarded, ec);
  fs::create_directories(guarded, ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + guarded.string() + ": " + ec.message()};
  const std::vector<Step> steps = {
      {"model as text", "model_converter",
       {"--input_path", result.modelFolder.string(), "--output_path", guarded.string(), "--output_type", "TXT"}, 1.0,
       1.0, [](const std::string&) { return std::nullopt; }},
      {"bundle adjustment with the focal lengths and distortions held", "bundle_adjuster",
       {"--input_path", guarded.string(), "--output_path", guarded.string(), "--BundleAdjustment.refine_focal_length", "0",
        "--BundleAdjustment.refine_extra_params", "0"},
       1.0, 1.0, [](const std::string&) { return std::nullopt; }},
  };
  if (auto s = runStep(steps[0], options, logFile, context); !s) return s.error();
  if (auto s = writeFileDurably(guarded / "cameras.txt", colmapCamerasText(reset)); !s) return s.error();
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "structure from motion cancelled"};
  if (auto s = runStep(steps[1], options, logFile, context); !s) return s.error();
  auto model = readColmapModel(guarded);
  if (!model) return model.error();
  if (model->cameras.size() != result.model.cameras.size()) {
    return Error{ErrorCode::Internal, "the bundle adjustment after the focal-drift guard lost cameras; see " + logFile.string()};
  }
  log::info("reconstruct", std::to_string(factor.size()) + " cameras' focal lengths drifted more than " +
                               std::to_string(int(std::lround(100 * options.maxFocalDrift))) +
                               " % from their EXIF priors; set back (their distortion to none) and bundle-adjusted "
                               "with focal lengths and distortions held");
  result.model = std::move(model).value();
  result.modelFolder = guarded;
  return int(factor.size());
}

// SfmOptions::refineFocalAfterMapping: the mapped model (focal lengths held) bundle-adjusted
// once with the focal lengths free.
Status refineFocalLengths(const fs::path& runFolder, SfmResult& result, const SfmOptions& options,
                          const fs::path& logFile, const JobContext& context) {
  const fs::path refined = runFolder / "sparse-refined";
  std::error_code ec;
  fs::remove_all(refined, ec);
  fs::create_directories(refined, ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + refined.string() + ": " + ec.message()};
  const Step step{"bundle adjustment with the focal lengths free", "bundle_adjuster",
                  {"--input_path", result.modelFolder.string(), "--output_path", refined.string(),
                   "--BundleAdjustment.refine_focal_length", "1"},
                  1.0, 1.0, [](const std::string&) { return std::nullopt; }};
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "structure from motion cancelled"};
  if (auto s = runStep(step, options, logFile, context); !s) return s;
  auto model = readColmapModel(refined);
  if (!model) return model.error();
  if (model->cameras.size() != result.model.cameras.size()) {
    return Error{ErrorCode::Internal, "the final bundle adjustment lost cameras; see " + logFile.string()};
  }
  result.model = std::move(model).value();
  result.modelFolder = refined;
  return {};
}

}  // namespace

Result<std::string> colmapVersion(const std::string& executable, const fs::path& logFile) {
  const ChildProcessOptions child = detail::colmapChild(executable, {"-h"}, logFile);
  std::vector<std::string> lines;
  auto result = runChildProcess(child, [&](std::string_view line) { if (lines.size() < 2) lines.emplace_back(line); },
                                JobContext::none());
  if (!result) {
    if (result.error().code == ErrorCode::NotFound) {
      return Error{ErrorCode::NotFound, "COLMAP is not available (" + result.error().message +
                                            "); install the Debian package colmap"};
    }
    return result.error();
  }
  if (lines.empty() || lines[0].rfind("COLMAP", 0) != 0) {
    return Error{ErrorCode::Internal, executable + " -h did not print a COLMAP version; see " + logFile.string()};
  }
  std::string version = lines[0];
  if (auto dash = version.find(" -- "); dash != std::string::npos) version.resize(dash);
  if (lines.size() > 1) {
    std::string detail = lines[1];
    detail.erase(0, detail.find_first_not_of(' '));
    version += " " + detail;
  }
  return version;
}

Status SfmOptions::Check() const {
  if (colmapExecutable.empty()) return Error{ErrorCode::BadInput, "SfmOptions.colmapExecutable is empty"};
  if (exhaustiveLimit < 2) return Error{ErrorCode::BadInput, "SfmOptions.exhaustiveLimit must be at least 2"};
  if (maxImageSize < 100) return Error{ErrorCode::BadInput, "SfmOptions.maxImageSize must be at least 100"};
  if (threads < 0) return Error{ErrorCode::BadInput, "SfmOptions.threads must not be negative"};
  if (minRegisteredImages < 2) return Error{ErrorCode::BadInput, "SfmOptions.minRegisteredImages must be at least 2"};
  if (!(maxFocalDrift >= 0)) return Error{ErrorCode::BadInput, "SfmOptions.maxFocalDrift must not be negative"};
  if (auto s = rescueFeatures.Check(); !s) return s;
  return {};
}

Result<SfmResult> runColmapSfm(const fs::path& imageFolder, const fs::path& runFolder, const SfmOptions& options,
                               const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  if (!fs::is_directory(imageFolder, ec)) return Error{ErrorCode::NotFound, "no image folder " + imageFolder.string()};
  const int inputImages = countImages(imageFolder);
  if (inputImages < options.minRegisteredImages) {
    return Error{ErrorCode::BadInput, imageFolder.string() + " has " + std::to_string(inputImages) +
                                          " photographs; structure from motion needs at least " +
                                          std::to_string(options.minRegisteredImages)};
  }
  fs::create_directories(runFolder / "log", ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + (runFolder / "log").string() + ": " + ec.message()};
  // COLMAP's database is scratch: a fresh one per run, so a killed run never poisons the next.
  const fs::path database = runFolder / "colmap.db";
  fs::remove(database, ec);
  fs::remove_all(runFolder / "sparse", ec);
  fs::create_directories(runFolder / "sparse", ec);
  const fs::path logFile = runFolder / "log" / "colmap.log";
  const std::string threads = options.threads == 0 ? "-1" : std::to_string(options.threads);
  const bool exhaustive = options.matcher == MatcherKind::Exhaustive ||
                          (options.matcher == MatcherKind::Automatic && inputImages <= options.exhaustiveLimit);

  std::vector<Step> steps = {
      {"feature extraction", "feature_extractor",
       {"--database_path", database.string(), "--image_path", imageFolder.string(), "--ImageReader.camera_model",
        cameraModelName(options.cameraModel), "--ImageReader.single_camera", options.singleCamera ? "1" : "0",
        "--SiftExtraction.use_gpu", "0", "--SiftExtraction.num_threads", threads, "--SiftExtraction.max_image_size",
        std::to_string(options.maxImageSize)},
       0.0, 0.3,
       [](const std::string& line) -> std::optional<double> {
         static const std::regex re(R"(Processed file \[(\d+)/(\d+)\])");
         std::smatch m;
         return std::regex_search(line, m, re) ? fractionOf(m, 1, 2) : std::nullopt;
       }},
      {"matching", exhaustive ? "exhaustive_matcher" : "sequential_matcher",
       {"--database_path", database.string(), "--SiftMatching.use_gpu", "0", "--SiftMatching.num_threads", threads},
       0.3, 0.6,
       [](const std::string& line) -> std::optional<double> {
         static const std::regex block(R"(Matching block \[(\d+)/(\d+), (\d+)/(\d+)\])");
         static const std::regex image(R"(Matching image \[(\d+)/(\d+)\])");
         std::smatch m;
         if (std::regex_search(line, m, block)) {
           const double rows = std::stod(m[2].str()), cols = std::stod(m[4].str());
           return ((std::stod(m[1].str()) - 1) * cols + std::stod(m[3].str())) / (rows * cols);
         }
         return std::regex_search(line, m, image) ? fractionOf(m, 1, 2) : std::nullopt;
       }},
      {"mapping", "mapper",
       {"--database_path", database.string(), "--image_path", imageFolder.string(), "--output_path",
        (runFolder / "sparse").string(), "--Mapper.num_threads", threads},
       0.6, options.rescueUnregistered ? 0.8 : 1.0,
       [inputImages](const std::string& line) -> std::optional<double> {
         static const std::regex re(R"(Registering image #\d+ \((\d+)\))");
         std::smatch m;
         if (!std::regex_search(line, m, re)) return std::nullopt;
         return std::stod(m[1].str()) / double(inputImages);
       }},
  };
  bool keepFocal = false, holdWhileMapping = false;
  std::map<std::string, double> exifPriors;
  for (Step& step : steps) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "structure from motion cancelled"};
    if (step.command == "mapper" && (options.keepExifFocalLength || options.refineFocalAfterMapping)) {
      auto fromExif = colmapFocalLengthsFromExif(database);
      if (!fromExif) return fromExif.error();
      holdWhileMapping = *fromExif;
      keepFocal = holdWhileMapping && options.keepExifFocalLength;
      if (holdWhileMapping) step.arguments.insert(step.arguments.end(), kKeepFocal.begin(), kKeepFocal.end());
    }
    if (auto s = runStep(step, options, logFile, context); !s) {
      // The mapper's own words for "no two photographs could be put together".
      if (step.command == "mapper" && s.error().message.find("failed to create sparse model") != std::string::npos) {
        return Error{ErrorCode::BadInput, "COLMAP registered none of the " + std::to_string(inputImages) +
                                              " photographs (do they overlap and show one scene?) — see " +
                                              logFile.string()};
      }
      return s.error();
    }
    if (step.command == "feature_extractor") {
      auto priors = setExifFocalPriors(imageFolder, database);
      if (!priors) return priors.error();
      exifPriors = std::move(priors).value();
    }
  }

  // COLMAP may split the scene into several models; keep the one with most cameras.
  SfmResult result;
  result.inputImages = inputImages;
  if (auto s = keepLargestModel(runFolder / "sparse", result); !s) return s.error();
  if (options.rescueUnregistered && !result.model.cameras.empty() && int(result.model.cameras.size()) < inputImages) {
    auto rescued = rescueUnregistered(imageFolder, runFolder, database, steps[1], steps[2].end, holdWhileMapping,
                                      threads, result, options, logFile, context);
    if (!rescued && rescued.error().code == ErrorCode::Cancelled) return rescued.error();
    // A failed rescue costs the left-out images, not the run: the mapper's model stands.
    result.rescueRan = true;
    if (!rescued) {
      result.rescueProblem = rescued.error().message;
      log::warning("reconstruct", "rescue of the left-out images failed: " + result.rescueProblem);
    } else {
      result.rescuedImages = *rescued;
    }
  }
  if (holdWhileMapping && !keepFocal && !result.model.cameras.empty()) {
    if (auto s = refineFocalLengths(runFolder, result, options, logFile, context); !s) {
      if (s.error().code == ErrorCode::Cancelled) return s.error();
      log::warning("reconstruct", "the final refinement of the focal lengths failed: " + s.error().message);
    }
  }
  if (!keepFocal && !result.model.cameras.empty()) {
    auto resets = guardFocalDrift(runFolder, exifPriors, result, options, logFile, context);
    if (!resets && resets.error().code == ErrorCode::Cancelled) return resets.error();
    // A failed guard costs the correction, not the run: the refined model stands.
    if (!resets) log::warning("reconstruct", "focal-drift guard failed: " + resets.error().message);
    else result.focalResets = *resets;
  }
  result.focalLengthsKept = keepFocal;
  result.registeredImages = int(result.model.cameras.size());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (result.registeredImages < options.minRegisteredImages) {
    return Error{ErrorCode::BadInput, "COLMAP registered only " + std::to_string(result.registeredImages) + " of " +
                                          std::to_string(inputImages) +
                                          " photographs (do they overlap and show one scene?) — see " + logFile.string()};
  }
  log::info("reconstruct", "registered " + std::to_string(result.registeredImages) + " of " +
                               std::to_string(inputImages) + " images (" + std::to_string(result.rescuedImages) +
                               " by affine features)");
  context.progress(1.0, "structure from motion done");
  return result;
}

}  // namespace recto::reconstruct
