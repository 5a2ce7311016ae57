#include "recto/jobs/restore_job.h"

#include <nlohmann/json.hpp>

#include "recto/core/sha256.h"
#include "recto/jobs/reconstruct_job.h"

namespace recto::jobs {
namespace fs = std::filesystem;

Result<fs::path> latestReconstructionMesh(db::Book& book, const std::string& sideLabel) {
  auto side = book.catalogue().findSide(sideLabel);
  if (!side) return side.error();
  const auto runs = book.catalogue().reconstructions(side->id);
  if (runs.empty()) {
    return Error{ErrorCode::NotFound, "side " + side->label() + " has no reconstruction yet; run recto-cli reconstruct first"};
  }
  return book.resolve(runs.front().folder) / "texture" / "folio.obj";
}

Result<SideRestoration> restoreSideInBook(db::Book& book, const std::string& sideLabel,
                                          restore::RestoreSideOptions options, const JobContext& context) {
  db::Catalogue& catalogue = book.catalogue();
  auto side = catalogue.findSide(sideLabel);
  if (!side) return side.error();
  auto meshPath = latestReconstructionMesh(book, sideLabel);
  if (!meshPath) return meshPath.error();
  const auto run = catalogue.reconstructions(side->id).front();
  if (auto nominal = catalogue.bookSettings().nominalXHeightMm) options.nominalXHeightMm = *nominal;

  const std::string relative = newRunFolder(book, side->label(), "restoration");
  const fs::path folder = book.resolve(relative);
  auto done = restore::restoreTexturedMesh(*meshPath, folder, options, context);
  if (!done) {
    db::Event failure;
    failure.type = "restore";
    failure.outcome = db::Outcome::Failure;
    failure.message = done.error().message;
    failure.folioId = side->folioId;
    failure.sideId = side->id;
    catalogue.recordEvent(failure);
    return done.error();
  }

  nlohmann::json hashes = nlohmann::json::object();
  std::vector<std::string> outputs;
  for (const char* file : {"flat.obj", "flattened.tif", "flattened-normalised.tif", "constraints.json", "report.json"}) {
    std::error_code ec;
    if (!fs::exists(folder / file, ec)) continue;
    auto hash = sha256File(folder / file);
    if (!hash) return hash.error();
    hashes[file] = *hash;
    outputs.push_back(*hash);
  }
  const nlohmann::json report = nlohmann::json::parse(done->reportJson);
  const nlohmann::json runHashes = nlohmann::json::parse(run.outputHashesJson);
  std::vector<std::string> inputs;
  for (auto it = runHashes.begin(); it != runHashes.end(); ++it) {
    if (it.key().rfind("texture/folio.", 0) == 0) inputs.push_back(it->get<std::string>());
  }

  SideRestoration result;
  result.folder = folder;
  {
    auto lock = book.database().lock();
    db::Transaction tx(book.database());
    db::ConstraintRevisionRecord revision;
    revision.sideId = side->id;
    revision.author = options.constraints ? "user" : "automatic";
    revision.file = relative + "/constraints.json";
    revision.sha256 = hashes["constraints.json"].get<std::string>();
    revision.countsJson = report["constraints"].dump();
    const db::RowId revisionId = catalogue.addConstraintRevision(revision);
    result.revision = revision.revision;

    db::RestorationRecord record;
    record.sideId = side->id;
    record.reconstructionId = run.id;
    record.constraintRevisionId = revisionId;
    record.folder = relative;
    record.parametersJson = nlohmann::json{{"automatic", options.automatic}, {"dpi", options.dpi},
                                           {"normalise_colour", options.normaliseColour}}
                                .dump();
    record.energy = done->report.energy;
    record.minJacobianDet = done->report.minDeterminant;
    record.flipped = done->report.flipped;
    record.reportJson = report.dump();
    record.outputHashesJson = hashes.dump();
    result.restorationId = catalogue.addRestoration(record);

    db::Event e;
    e.type = "restore";
    e.parametersJson = record.parametersJson;
    e.inputHashes = inputs;
    e.outputHashes = outputs;
    e.message = std::to_string(done->report.lines) + " text lines, constraint revision " +
                std::to_string(revision.revision) + ", " + std::to_string(done->report.flipped) +
                " flipped triangles; in " + relative;
    e.folioId = side->folioId;
    e.sideId = side->id;
    catalogue.recordEvent(e);
    catalogue.setSideStatus(side->id, db::SideStatus::Restored);
    tx.commit();
  }
  result.result = std::move(done).value();
  return result;
}

}  // namespace recto::jobs
