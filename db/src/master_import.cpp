#include "recto/db/master_import.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>

#include "recto/core/durable_file.h"
#include "recto/core/log.h"
#include "recto/core/sha256.h"

namespace recto::db {
namespace fs = std::filesystem;
namespace {

using Kind = ImportItem::Kind;

// A name in masters/<side>/ for `hash`: the source's own name, or name-2, name-3 … when taken
// by another file. A file already there with this content and no row (left by a killed
// import) is returned with adopt = true.
struct Destination {
  fs::path path;
  bool adopt = false;
};

Result<Destination> chooseDestination(Catalogue& catalogue, const fs::path& bookRoot,
                                      const fs::path& folder, const fs::path& sourceName,
                                      const std::string& hash, const std::set<fs::path>& taken) {
  const std::string stem = sourceName.stem().string();
  const std::string ext = sourceName.extension().string();
  for (int k = 1; k < 10000; ++k) {
    const fs::path candidate = folder / (k == 1 ? sourceName.string() : stem + "-" + std::to_string(k) + ext);
    std::error_code ec;
    if (taken.count(candidate) != 0) continue;
    if (!fs::exists(candidate, ec)) return Destination{candidate, false};
    const std::string relative = fs::relative(candidate, bookRoot).string();
    if (catalogue.imageByPath(relative)) continue;
    auto existing = sha256File(candidate);
    if (existing && *existing == hash) return Destination{candidate, true};
  }
  return Error{ErrorCode::Conflict, "no free name for " + sourceName.string() + " in " + folder.string()};
}

ImageRecord recordFor(const capture::ImageInfo& info, const std::string& hash, const std::string& relative,
                      const fs::path& source, RowId sideId, const ImportOptions& options) {
  ImageRecord r;
  r.sideId = sideId;
  r.path = relative;
  r.originalName = source.filename().string();
  r.sha256 = hash;
  r.bytes = static_cast<std::int64_t>(info.bytes);
  r.width = info.width;
  r.height = info.height;
  r.format = info.format;
  r.make = info.exif.make;
  r.model = info.exif.model;
  r.lens = info.exif.lens;
  r.focalLengthMm = info.exif.focalLengthMm;
  r.exposureTimeS = info.exif.exposureTimeS;
  r.fNumber = info.exif.fNumber;
  if (info.exif.iso) r.iso = *info.exif.iso;
  r.taken = info.exif.timestamp;
  r.role = options.role;
  return r;
}

}  // namespace

Result<std::vector<fs::path>> expandImportSources(const std::vector<fs::path>& sources) {
  std::vector<fs::path> files;
  for (const fs::path& source : sources) {
    std::error_code ec;
    if (fs::is_directory(source, ec)) {
      std::vector<fs::path> inFolder;
      for (const auto& entry : fs::directory_iterator(source, ec)) {
        if (entry.is_regular_file() && capture::looksLikeImageFile(entry.path()) &&
            entry.path().filename().string().front() != '.') {
          inFolder.push_back(entry.path());
        }
      }
      if (ec) return Error{ErrorCode::Io, "cannot list " + source.string() + ": " + ec.message()};
      std::sort(inFolder.begin(), inFolder.end());
      files.insert(files.end(), inFolder.begin(), inFolder.end());
    } else {
      files.push_back(source);  // a missing file is rejected on its own, with its own line
    }
  }
  return files;
}

Result<ImportReport> importMasters(Book& book, const std::string& sideLabel,
                                   const std::vector<fs::path>& files, const ImportOptions& options,
                                   const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  Catalogue& catalogue = book.catalogue();
  auto side = catalogue.findSide(sideLabel);
  if (!side) return side.error();
  if (options.sessionId) {
    const auto sessions = catalogue.captureSessions(side->id);
    if (std::none_of(sessions.begin(), sessions.end(), [&](const CaptureSession& c) { return c.id == *options.sessionId; })) {
      return Error{ErrorCode::NotFound, "no capture session " + std::to_string(*options.sessionId) + " on side " + side->label()};
    }
  }

  const fs::path folder = book.mastersDir() / side->label();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + folder.string() + ": " + ec.message()};
  // Temporaries of an import that was killed; we hold the book's lock, so none is in use.
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.path().filename().string().rfind(kTemporaryPrefix, 0) == 0) fs::remove(entry.path(), ec);
  }

  ImportReport report;
  std::vector<fs::path> newlyCopied;  // removed again if the catalogue refuses the rows
  std::set<fs::path> taken;
  std::set<std::string> hashesInBatch;
  std::vector<ImageRecord> accepted;
  auto reject = [&](const fs::path& source, std::string message) {
    log::warning("import", message);
    report.items.push_back({Kind::Rejected, source, std::move(message), std::nullopt});
    ++report.rejected;
  };

  for (std::size_t i = 0; i < files.size(); ++i) {
    const fs::path& source = files[i];
    if (context.stopRequested()) {
      report.cancelled = true;
      break;
    }
    context.progress(double(i) / double(files.size()), "importing " + source.filename().string());
    auto info = capture::probeImage(source, {options.check});
    if (!info) {
      reject(source, info.error().message);
      continue;
    }
    // One read of the source: copy into masters/ under a temporary name, hashing as we go;
    // the copy only gets its name once it is known to be new.
    auto staged = StagedCopy::create(source, folder, /*readOnly=*/true);
    if (!staged) {
      if (staged.error().code == ErrorCode::Io) {
        // Disk full or permissions: every further file would fail alike.
        for (const fs::path& p : newlyCopied) fs::remove(p, ec);
        return Error{ErrorCode::Io, "import stopped, nothing recorded: " + staged.error().message};
      }
      reject(source, staged.error().message);
      continue;
    }
    const std::string hash = staged->copied().sha256;
    if (auto existing = catalogue.imageByHash(hash)) {
      const auto owner = catalogue.side(existing->sideId);
      report.items.push_back({Kind::Duplicate, source,
                              source.string() + ": already in the book as " + existing->path +
                                  (owner ? " (side " + owner->label() + ")" : ""),
                              existing});
      ++report.duplicates;
      continue;
    }
    if (!hashesInBatch.insert(hash).second) {
      report.items.push_back({Kind::Duplicate, source, source.string() + ": same content as an earlier file of this import", std::nullopt});
      ++report.duplicates;
      continue;
    }
    auto destination = chooseDestination(catalogue, book.root(), folder, source.filename(), hash, taken);
    if (!destination) {
      reject(source, destination.error().message);
      continue;
    }
    if (destination->adopt) {
      if (auto s = makeReadOnly(destination->path); !s) {
        reject(source, s.error().message);
        continue;
      }
    } else {
      // The folder is synced once, below, before any row names these files.
      if (auto s = staged->publish(destination->path, /*syncFolder=*/false); !s) {
        if (s.error().code == ErrorCode::Io) {
          for (const fs::path& p : newlyCopied) fs::remove(p, ec);
          return Error{ErrorCode::Io, "import stopped, nothing recorded: " + s.error().message};
        }
        reject(source, s.error().message);
        continue;
      }
      newlyCopied.push_back(destination->path);
      report.bytes += staged->copied().bytes;
    }
    taken.insert(destination->path);
    accepted.push_back(recordFor(*info, hash, fs::relative(destination->path, book.root()).string(),
                                 source, side->id, options));
    report.items.push_back({Kind::Imported, source, destination->path.string(), std::nullopt});
  }
  if (report.items.empty() && !report.cancelled) return report;

  std::vector<std::string> hashes;
  for (const ImageRecord& r : accepted) hashes.push_back(r.sha256);
  nlohmann::json rejected = nlohmann::json::array();
  for (const ImportItem& item : report.items) {
    if (item.kind == Kind::Rejected) rejected.push_back(item.message);
  }
  if (!newlyCopied.empty()) {
    if (auto s = syncDirectory(folder); !s) {
      for (const fs::path& p : newlyCopied) fs::remove(p, ec);
      return Error{ErrorCode::Io, "import not recorded, copies removed: " + s.error().message};
    }
  }
  try {
    Transaction tx(book.database());
    RowId sessionId = options.sessionId.value_or(0);
    if (!options.sessionId && !accepted.empty()) {
      CaptureSession session;
      session.sideId = side->id;
      session.operatorName = options.operatorName;
      session.cameraBody = !options.cameraBody.empty() ? options.cameraBody
                                                       : (accepted.front().make.empty() ? "" : accepted.front().make + " ") + accepted.front().model;
      session.lens = !options.lens.empty() ? options.lens : accepted.front().lens;
      session.lighting = options.lighting;
      sessionId = catalogue.addCaptureSession(session);
    }
    report.sessionId = sessionId;
    std::size_t next = 0;
    for (ImportItem& item : report.items) {
      if (item.kind != Kind::Imported) continue;
      ImageRecord& r = accepted[next++];
      if (sessionId != 0) r.sessionId = sessionId;
      r.id = catalogue.addImage(r);
      item.image = r;
      ++report.imported;
    }
    Event event;
    event.type = "import";
    event.sideId = side->id;
    event.folioId = side->folioId;
    event.inputHashes = hashes;
    event.outputHashes = hashes;
    event.parametersJson = nlohmann::json{{"side", side->label()},
                                          {"role", toString(options.role)},
                                          {"check", options.check == capture::IntegrityCheck::FullDecode ? "full-decode" : "structure"},
                                          {"files", files.size()},
                                          {"imported", report.imported},
                                          {"duplicates", report.duplicates},
                                          {"rejected", rejected},
                                          {"cancelled", report.cancelled}}
                               .dump();
    event.outcome = report.rejected == 0 && !report.cancelled ? Outcome::Success
                    : report.imported > 0                     ? Outcome::Partial
                                                              : Outcome::Failure;
    // "imported 0 of 1" alone reads as a failure; say what happened to the files not imported.
    std::string notImported;
    if (report.duplicates > 0) notImported += std::to_string(report.duplicates) + " already in the book";
    if (report.rejected > 0) notImported += (notImported.empty() ? "" : ", ") + std::to_string(report.rejected) + " rejected";
    if (report.cancelled) notImported += notImported.empty() ? "cancelled" : ", cancelled";
    event.message = "imported " + std::to_string(report.imported) + " of " + std::to_string(files.size()) +
                    " files into " + side->label() + (notImported.empty() ? "" : " (" + notImported + ")");
    report.eventId = catalogue.recordEvent(event);
    if (report.imported > 0 && side->status == SideStatus::New) catalogue.setSideStatus(side->id, SideStatus::Captured);
    tx.commit();
  } catch (const DbError& e) {
    for (const fs::path& p : newlyCopied) fs::remove(p, ec);
    return Error{ErrorCode::Io, std::string("import not recorded, copies removed: ") + e.what()};
  }
  context.progress(1.0, "imported");
  return report;
}

}  // namespace recto::db
