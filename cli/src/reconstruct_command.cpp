// recto-cli reconstruct: photographs → metric, textured sheet mesh (reconstruction_pipeline.h),
// inside a book (--book --side, recorded in the catalogue) or on a plain folder (--images --out).
#include <nlohmann/json.hpp>

#include <iostream>

#include "command.h"
#include "recto/jobs/reconstruct_job.h"

namespace recto::cli {
namespace {

Result<reconstruct::ReconstructionOptions> reconstructionOptions(const Args& args) {
  reconstruct::ReconstructionOptions options;
  auto triangles = args.integer("triangles", 1000, 5'000'000);
  if (!triangles) return triangles.error();
  if (*triangles) options.cleanup.targetTriangles = **triangles;
  auto denseSize = args.integer("dense-size", 200, 10000);
  if (!denseSize) return denseSize.error();
  if (*denseSize) options.dense.maxImageSize = **denseSize;
  if (auto matcher = args.value("matcher")) {
    if (*matcher == "auto") options.sfm.matcher = reconstruct::MatcherKind::Automatic;
    else if (*matcher == "exhaustive") options.sfm.matcher = reconstruct::MatcherKind::Exhaustive;
    else if (*matcher == "sequential") options.sfm.matcher = reconstruct::MatcherKind::Sequential;
    else return Error{ErrorCode::BadInput, "--matcher must be auto, exhaustive or sequential, not \"" + *matcher + "\""};
  }
  auto dpi = args.integer("max-dpi", 50, 2400);
  if (!dpi) return dpi.error();
  if (*dpi) options.texture.maxTexelsPerMm = **dpi / 25.4;
  if (auto colmap = args.value("colmap")) {
    options.sfm.colmapExecutable = *colmap;
    options.surface.colmapExecutable = *colmap;
  }
  auto pitch = args.positive("checker-pitch", options.checker.grid.pitchMm);
  if (!pitch) return pitch.error();
  options.checker.grid.pitchMm = *pitch;
  auto patch = args.positive("checker-patch", options.checker.grid.patchMm);
  if (!patch) return patch.error();
  options.checker.grid.patchMm = *patch;
  options.requireScale = !args.flag("allow-unscaled");
  if (auto model = args.value("camera-model")) {
    auto parsed = reconstruct::cameraModelFromName(*model);
    if (!parsed) return Error{ErrorCode::BadInput, "--camera-model: " + parsed.error().message};
    options.sfm.cameraModel = *parsed;
  }
  options.sfm.keepExifFocalLength = args.flag("keep-exif-focal");
  options.sfm.refineFocalAfterMapping = args.flag("focal-after-mapping");
  options.gaps.enabled = args.flag("close-gaps");
  options.sfm.rescueUnregistered = !args.flag("no-rescue");
  if (auto s = options.Check(); !s) return s.error();
  return options;
}

nlohmann::json summaryJson(const reconstruct::ReconstructionReport& r, const std::filesystem::path& folder) {
  nlohmann::json j = nlohmann::json::parse(r.json());
  j["folder"] = folder.string();
  return j;
}

void printSummary(const reconstruct::ReconstructionReport& r, const std::filesystem::path& folder) {
  double total = 0;
  for (const auto& [name, seconds] : r.stepSeconds) total += seconds;
  std::cout << r.registeredImages << " of " << r.images << " photographs registered ("
            << r.rescuedImages << " by affine features), " << r.densePoints
            << " dense points, " << r.triangles << " triangles; scale " << r.scale.mmPerUnit << " mm/unit ("
            << r.scale.method << ", ±" << r.scale.relativeUncertainty * 100 << " %); " << total << " s\n"
            << "textured sheet: " << (folder / "texture" / "folio.obj").string() << "\n";
  for (const std::string& notice : r.notices) std::cout << "note: " << notice << "\n";
}

int reconstructCommand(const Args& args) {
  auto options = reconstructionOptions(args);
  if (!options) return fail(options.error());
  const bool inBook = args.has("book") || args.has("side");
  if (inBook == (args.has("images") || args.has("out"))) {
    return fail({ErrorCode::BadInput, "give either --book B --side S, or --images DIR --out DIR"});
  }
  std::filesystem::path folder;
  Result<reconstruct::ReconstructionReport> report = Error{ErrorCode::Internal, "not run"};
  if (inBook) {
    auto side = args.required("side");
    if (!side) return fail(side.error());
    auto book = openBook(args, "reconstruct");
    if (!book) return fail(book.error());
    TerminalProgress progress(!args.flag("json"));
    auto done = jobs::reconstructSideInBook(**book, *side, *options, progress.context());
    if (!done) return fail(done.error());
    folder = done->folder;
    report = std::move(done->report);
  } else {
    auto images = args.required("images");
    auto out = args.required("out");
    if (!images) return fail(images.error());
    if (!out) return fail(out.error());
    folder = *out;
    TerminalProgress progress(!args.flag("json"));
    report = reconstruct::reconstructSide(*images, folder, *options, progress.context());
  }
  if (!report) return fail(report.error());
  if (args.flag("json")) {
    printJson(summaryJson(*report, folder).dump(2));
  } else {
    printSummary(*report, folder);
  }
  return kExitOk;
}

}  // namespace

std::vector<Command> reconstructCommands() {
  return {
      {"reconstruct", "(--book B --side S | --images DIR --out DIR) [options]",
       "Reconstruct a side: COLMAP SfM, metric scale from the colour checker, CPU dense stereo, Poisson mesh, "
       "clean-up to the sheet, texture.",
       {{"book", true, "BOOK: the book (with --side)"},
        {"side", true, "SIDE: the side to reconstruct, e.g. A1r"},
        {"images", true, "DIR: photographs outside a book (with --out)"},
        {"out", true, "DIR: new output folder (sparse/, dense/, mesh/, texture/, provenance/, report.json, log/)"},
        {"triangles", true, "N: triangles of the cleaned sheet (default 50000)"},
        {"dense-size", true, "PX: longest image side for dense stereo (default 800)"},
        {"matcher", true, "M: auto, exhaustive or sequential (default auto)"},
        {"max-dpi", true, "D: highest texture resolution (default 600)"},
        {"colmap", true, "PATH: the colmap program (default: colmap in PATH)"},
        {"checker-pitch", true, "MM: centre-to-centre distance of the colour checker's patches (default 18)"},
        {"checker-patch", true, "MM: side of one patch of the colour checker (default 16)"},
        {"allow-unscaled", false, "go on in model units when no colour checker is found"},
        {"camera-model", true, "M: COLMAP camera model to fit: SIMPLE_RADIAL, RADIAL, OPENCV, PINHOLE or SIMPLE_PINHOLE (default SIMPLE_RADIAL)"},
        {"keep-exif-focal", false, "keep the EXIF focal lengths instead of refining them (default: refined)"},
        {"focal-after-mapping", false, "hold the EXIF focal lengths while mapping, refine them once afterwards"},
        {"close-gaps", false, "close the holes the photographs show parchment across (gaps in the data)"},
        {"no-rescue", false, "leave out the photographs COLMAP's mapper cannot register (default: affine-feature rescue)"}},
       reconstructCommand},
  };
}

}  // namespace recto::cli
