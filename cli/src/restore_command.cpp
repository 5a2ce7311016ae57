// recto-cli restore: the global restoration of a textured folio mesh (modules/restore).
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "command.h"
#include "recto/jobs/restore_job.h"
#include "recto/mesh/mesh_io.h"
#include "recto/restore/constraint_io.h"
#include "recto/restore/restore_side.h"

namespace recto::cli {
namespace fs = std::filesystem;
namespace {

void printResult(const restore::RestoreSideResult& r, const fs::path& out, bool json) {
  if (json) {
    nlohmann::json j = nlohmann::json::parse(r.reportJson);
    j["out"] = out.string();
    printJson(j.dump(2));
    return;
  }
  std::cout << "restored with " << r.report.lines << " text lines, " << r.report.verticals << " verticals, "
            << r.report.letterSamples + r.report.linePitchSamples + r.report.ellipseSamples << " scale and "
            << r.report.slantSamples << " slant samples in "
            << r.report.totalSeconds << " s: " << r.report.flipped << " flipped, min det " << r.report.minDeterminant
            << ", page " << r.pageWidthMm << " × " << r.pageHeightMm << " mm\n"
            << "  " << (out / "flattened.tif").string() << " (" << r.rasterWidth << "×" << r.rasterHeight << ")\n";
  if (r.normalised) std::cout << "  " << (out / "flattened-normalised.tif").string() << "\n";
  std::cout << "  " << (out / "flat.obj").string() << ", " << (out / "report.json").string() << "\n";
}

// `meshPath` is read only to check a constraints file's faces against it (the restoration
// reads the mesh itself).
Result<restore::RestoreSideOptions> sideOptions(const Args& args, const fs::path& meshPath) {
  restore::RestoreSideOptions options;
  auto dpi = args.positive("dpi", 600.0);
  if (!dpi) return dpi.error();
  options.dpi = *dpi;
  options.automatic = args.flag("auto");
  options.normaliseColour = args.flag("normalise-colour");
  if (auto path = args.value("constraints")) {
    auto mesh = mesh::readObj(meshPath);
    if (!mesh) return mesh.error();
    auto set = restore::readConstraints(*path, int(mesh->F.rows()));
    if (!set) return set.error();
    options.constraints = std::move(set).value();
  }
  if (auto s = options.Check(); !s) return Error{ErrorCode::BadInput, s.error().message + " (--constraints C.json and/or --auto)"};
  return options;
}

int restoreFolio(const Args& args) {
  if (args.has("book") || args.has("side")) {
    if (args.has("mesh") || args.has("out")) return fail({ErrorCode::BadInput, "give either --book B --side S, or --mesh M --out DIR"});
    auto side = args.required("side");
    if (!side) return fail(side.error());
    auto book = openBook(args, "restore");
    if (!book) return fail(book.error());
    auto run = jobs::latestReconstructionMesh(**book, *side);
    if (!run) return fail(run.error());
    auto options = sideOptions(args, *run);
    if (!options) return fail(options.error());
    TerminalProgress progress(!args.flag("json"));
    auto done = jobs::restoreSideInBook(**book, *side, *options, progress.context());
    if (!done) return fail(done.error());
    printResult(done->result, done->folder, args.flag("json"));
    return kExitOk;
  }
  auto meshPath = args.required("mesh");
  if (!meshPath) return fail(meshPath.error());
  auto out = args.required("out");
  if (!out) return fail(out.error());
  auto options = sideOptions(args, *meshPath);
  if (!options) return fail(options.error());
  TerminalProgress progress(!args.flag("json"));
  auto done = restore::restoreTexturedMesh(*meshPath, *out, *options, progress.context());
  if (!done) return fail(done.error());
  printResult(*done, *out, args.flag("json"));
  return kExitOk;
}

}  // namespace

std::vector<Command> restoreCommands() {
  return {
      {"restore", "(--mesh FOLIO.obj --out DIR | --book B --side S) [--constraints C.json] [--auto] [--dpi D] [--normalise-colour]",
       "Restore a folio from its writing: text lines, margins and letter sizes → flat.obj, flattened.tif, constraints.json, report.json.",
       {{"mesh", true, "FOLIO.obj: the textured mesh of the folio side (mm)"},
        {"out", true, "DIR: the folder to create (must not exist or be empty)"},
        {"book", true, "BOOK: restore a side of this book (its newest reconstruction), recorded in the catalogue"},
        {"side", true, "SIDE: the side, e.g. A1r"},
        {"constraints", true, "C.json: the constraints (recto-constraints/1, docs/constraints-format.md)"},
        {"auto", false, "detect text lines and letter sizes automatically (added to --constraints when both)"},
        {"dpi", true, "D: resolution of the flattened raster (default 600)"},
        {"normalise-colour", false, "also write flattened-normalised.tif with even parchment colour"}},
       restoreFolio},
  };
}

}  // namespace recto::cli
