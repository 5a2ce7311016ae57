// recto-cli quality: effective DPI and anisotropy maps of any mesh seen by COLMAP cameras.
#include <nlohmann/json.hpp>

#include <iostream>

#include <iomanip>

#include "command.h"
#include "recto/core/durable_file.h"
#include "recto/core/version.h"
#include "recto/jobs/quality_job.h"
#include "recto/quality/quality_files.h"
#include "seen_mesh.h"

namespace recto::cli {
namespace fs = std::filesystem;
namespace {

void printVerdict(const quality::QualitySummary& s, const quality::QualityThresholds& t) {
  std::cout << "quality: " << quality::toString(s.verdict) << " — " << int(s.fractionAtMinimum * 1000) / 10.0
            << " % of the area at ≥ " << t.minimumDpi << " DPI, " << int(s.fractionAtIdeal * 1000) / 10.0 << " % at ≥ "
            << t.idealDpi << " DPI, 5th percentile " << int(s.percentile5Dpi) << " DPI\n";
}

int qualityOfMesh(const Args& args) {
  auto meshPath = args.required("mesh");
  auto camerasPath = args.required("cameras");
  auto outPath = args.required("out");
  for (const auto* r : {&meshPath, &camerasPath, &outPath}) {
    if (!*r) return fail(r->error());
  }
  auto mmPerUnit = args.positive("mm-per-unit", 1.0);
  if (!mmPerUnit) return fail(mmPerUnit.error());
  quality::QualityThresholds thresholds;
  auto minimum = args.positive("minimum-dpi", thresholds.minimumDpi);
  auto ideal = args.positive("ideal-dpi", thresholds.idealDpi);
  if (!minimum) return fail(minimum.error());
  if (!ideal) return fail(ideal.error());
  thresholds.minimumDpi = *minimum;
  thresholds.idealDpi = *ideal;
  if (auto s = thresholds.Check(); !s) return fail(s.error());

  TerminalProgress progress(!args.flag("json"));
  auto seen = loadSeenMesh(*meshPath, *camerasPath, {}, progress.context());
  if (!seen) return fail(seen.error());
  const reconstruct::SparseModel* model = &seen->model;
  if (auto images = args.value("images")) {
    for (const auto& c : model->cameras) {
      if (!fs::exists(fs::path(*images) / c.imageName)) {
        return fail({ErrorCode::NotFound, "camera image " + c.imageName + " is not in " + *images});
      }
    }
  }

  quality::ReportHeader header;
  header.subject = *meshPath;
  header.source = *meshPath;
  header.agent = agentString();
  auto files = quality::writeQualityFiles(seen->mesh, seen->model, seen->sheet, *mmPerUnit, thresholds, header, *outPath);
  if (!files) return fail(files.error());
  const quality::QualitySummary& weighted = files->weighted;
  const fs::path out = *outPath;
  if (args.flag("json")) {
    printJson(files->json);
  } else {
    printVerdict(weighted, thresholds);
    std::cout << "wrote quality.ply, quality.json, heat maps, histograms and report.html in " << out.string() << "\n";
  }
  return kExitOk;
}

// --book B --side S: QA of the side's newest reconstruction, recorded in the catalogue.
int qualityOfSide(const Args& args) {
  auto side = args.required("side");
  if (!side) return fail(side.error());
  auto book = openBook(args, "quality");
  if (!book) return fail(book.error());
  std::optional<fs::path> folder;
  if (auto report = args.value("report")) folder = fs::path(*report);
  TerminalProgress progress(!args.flag("json"));
  auto done = jobs::assessSideQuality(**book, *side, folder, progress.context());
  if (!done) return fail(done.error());
  if (args.flag("json")) {
    nlohmann::json j = nlohmann::json::parse(done->files.json);
    j["side"] = *side;
    j["report"] = (done->folder / "report.html").string();
    printJson(j.dump(2));
  } else {
    const db::BookSettings b = (*book)->catalogue().bookSettings();
    printVerdict(done->files.weighted, {b.qualityMinDpi, b.qualityIdealDpi, b.qualityPassFraction});
    for (const auto& r : done->files.worst) {
      std::cout << "  below " << b.qualityMinDpi << " DPI: " << int(r.areaMm2 / 100) << " cm² at the " << r.place << " ("
                << r.kind << ")\n";
    }
    std::cout << "report: " << (done->folder / "report.html").string() << "\n";
  }
  return kExitOk;
}

// --book B --all: every side's newest QA figures in one table.
int qualityOfBook(const Args& args) {
  auto book = openBook(args, "quality");
  if (!book) return fail(book.error());
  db::Catalogue& catalogue = (*book)->catalogue();
  nlohmann::json rows = nlohmann::json::array();
  for (const db::Side& side : catalogue.sides()) {
    const auto reports = catalogue.qualityReports(side.id);
    nlohmann::json row = {{"side", side.label()}, {"status", db::toString(side.status)}};
    if (!reports.empty()) {
      const auto& r = reports.front();
      row.update({{"verdict", r.verdict}, {"fraction_at_minimum", r.fractionMinimum}, {"fraction_at_ideal", r.fractionIdeal},
                  {"percentile5_dpi", r.percentile5Dpi}, {"median_dpi", r.medianDpi},
                  {"median_anisotropy", r.medianAnisotropy}, {"report", r.folder}, {"created_utc", r.createdUtc}});
    }
    rows.push_back(row);
  }
  if (args.flag("json")) {
    printJson(nlohmann::json{{"sides", rows}}.dump(2));
    return kExitOk;
  }
  std::cout << std::left << std::setw(8) << "side" << std::setw(16) << "status" << std::setw(8) << "verdict"
            << std::right << std::setw(9) << "≥min" << std::setw(9) << "≥ideal" << std::setw(8) << "p5" << std::setw(8)
            << "median" << "\n";
  for (const auto& row : rows) {
    std::cout << std::left << std::setw(8) << row["side"].get<std::string>() << std::setw(16)
              << row["status"].get<std::string>();
    if (!row.contains("verdict")) {
      std::cout << "no QA yet\n";
      continue;
    }
    std::cout << std::setw(8) << row["verdict"].get<std::string>() << std::right << std::fixed << std::setprecision(1)
              << std::setw(8) << row["fraction_at_minimum"].get<double>() * 100 << "%" << std::setw(8)
              << row["fraction_at_ideal"].get<double>() * 100 << "%" << std::setprecision(0) << std::setw(8)
              << row["percentile5_dpi"].get<double>() << std::setw(8) << row["median_dpi"].get<double>() << "\n";
  }
  return kExitOk;
}

int qualityCommand(const Args& args) {
  if (args.has("book")) {
    if (args.has("mesh") || args.has("cameras")) return fail({ErrorCode::BadInput, "--book cannot be combined with --mesh/--cameras"});
    if (args.flag("all") == args.has("side")) return fail({ErrorCode::BadInput, "with --book give either --side S or --all"});
    return args.flag("all") ? qualityOfBook(args) : qualityOfSide(args);
  }
  return qualityOfMesh(args);
}

}  // namespace

std::vector<Command> qualityCommands() {
  return {
      {"quality", "(--mesh MESH --cameras MODEL --out DIR | --book B --side S [--report DIR] | --book B --all)",
       "Effective DPI and anisotropy maps, figures, histograms and a one-page report; in a book, recorded per side.",
       {{"mesh", true, "FILE: mesh (.ply, .obj, .off) in the cameras' frame"},
        {"cameras", true, "DIR: COLMAP model folder (cameras and images, .txt or .bin)"},
        {"images", true, "DIR: the photographs (checked to exist)"},
        {"out", true, "DIR: where quality.ply and quality.json go"},
        {"mm-per-unit", true, "X: millimetres per model unit (default 1)"},
        {"minimum-dpi", true, "D: archival minimum (default 300)"},
        {"ideal-dpi", true, "D: archival ideal (default 600)"},
        {"book", true, "BOOK: assess a side of this book (its newest reconstruction) with the book's thresholds"},
        {"side", true, "SIDE: the side, e.g. A1r"},
        {"report", true, "DIR: where the side's report goes (default: in its reconstruction folder)"},
        {"all", false, "list every side's newest QA figures"}},
       qualityCommand},
  };
}

}  // namespace recto::cli
