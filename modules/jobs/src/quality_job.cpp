#include "recto/jobs/quality_job.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

#include "recto/core/version.h"
#include "recto/jobs/reconstruct_job.h"
#include "recto/mesh/mesh_io.h"

namespace recto::jobs {
namespace fs = std::filesystem;

Result<SideQuality> assessSideQuality(db::Book& book, const std::string& sideLabel,
                                      const std::optional<fs::path>& reportFolder, const JobContext& context) {
  db::Catalogue& catalogue = book.catalogue();
  auto side = catalogue.findSide(sideLabel);
  if (!side) return side.error();
  const auto runs = catalogue.reconstructions(side->id);
  if (runs.empty()) {
    return Error{ErrorCode::NotFound, "side " + side->label() + " has no reconstruction yet; run recto-cli reconstruct first"};
  }
  const db::ReconstructionRecord& run = runs.front();
  const fs::path runFolder = book.resolve(run.folder);
  auto sheet = mesh::readMesh(runFolder / "mesh" / "sheet.ply");
  if (!sheet) return sheet.error();
  auto model = reconstruct::readColmapModel(runFolder / "sparse");
  if (!model) return model.error();
  auto seen = reconstruct::seeSheet(sheet->V, sheet->F, model->cameras, {}, context);
  if (!seen) return seen.error();

  const db::BookSettings settings = catalogue.bookSettings();
  quality::QualityThresholds thresholds;
  thresholds.minimumDpi = settings.qualityMinDpi;
  thresholds.idealDpi = settings.qualityIdealDpi;
  thresholds.passAreaFraction = settings.qualityPassFraction;
  quality::ReportHeader header;
  header.subject = catalogue.bookInfo().title + ", side " + side->label();
  header.source = run.folder;
  header.createdUtc = db::utcNow();
  header.agent = agentString();

  const std::string stampName = newRunFolder(book, side->label(), "quality");
  const fs::path folder = reportFolder ? *reportFolder : runFolder / fs::path(stampName).filename();
  // The sheet is in millimetres (the reconstruction's metric frame).
  auto files = quality::writeQualityFiles(*sheet, *model, *seen, 1.0, thresholds, header, folder);
  if (!files) return files.error();

  const quality::QualitySummary& s = files->weighted;
  const nlohmann::json report = nlohmann::json::parse(files->json);
  db::QualityReportRecord record;
  record.sideId = side->id;
  record.reconstructionId = run.id;
  record.verdict = quality::toString(s.verdict);
  record.areaMm2 = s.areaMm2;
  record.unseenAreaMm2 = s.unseenAreaMm2;
  record.fractionMinimum = s.fractionAtMinimum;
  record.fractionIdeal = s.fractionAtIdeal;
  record.percentile5Dpi = s.percentile5Dpi;
  record.medianDpi = s.medianDpi;
  record.medianAnisotropy = s.medianAnisotropy;
  record.thresholdsJson = report["most_weighted_camera"]["thresholds"].dump();
  record.histogramsJson = nlohmann::json{{"dpi", report["most_weighted_camera"]["dpi_histogram"]},
                                         {"anisotropy", report["most_weighted_camera"]["anisotropy_histogram"]}}
                              .dump();
  record.worstRegionsJson = report["worst_regions"].dump();
  std::error_code ec;
  const fs::path relative = fs::relative(folder, book.root(), ec);
  record.folder = ec || relative.empty() || *relative.begin() == ".." ? folder.string() : relative.generic_string();

  SideQuality result;
  result.folder = folder;
  {
    auto lock = book.database().lock();
    db::Transaction tx(book.database());
    result.reportId = catalogue.addQualityReport(record);
    db::Event e;
    e.type = "quality";
    e.parametersJson = record.thresholdsJson;
    const nlohmann::json outputs = nlohmann::json::parse(run.outputHashesJson);
    for (auto it = outputs.begin(); it != outputs.end(); ++it) {
      if (it.key() == "mesh/sheet.ply" || it.key().rfind("sparse/", 0) == 0) e.inputHashes.push_back(it->get<std::string>());
    }
    e.outcome = db::Outcome::Success;
    std::ostringstream message;
    message << record.verdict << ": " << std::fixed << std::setprecision(1) << s.fractionAtMinimum * 100.0
            << " % of the area at ≥ " << int(thresholds.minimumDpi) << " DPI; report in " << record.folder;
    e.message = message.str();
    e.folioId = side->folioId;
    e.sideId = side->id;
    catalogue.recordEvent(e);
    catalogue.setSideStatus(side->id, s.verdict == quality::Verdict::Fail ? db::SideStatus::QaFailed
                                                                          : db::SideStatus::QaPassed);
    tx.commit();
  }
  result.files = std::move(files).value();
  return result;
}

}  // namespace recto::jobs
