#include "recto/db/fsck.h"

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <set>

#include "recto/core/durable_file.h"
#include "recto/core/sha256.h"

namespace recto::db {
namespace fs = std::filesystem;

const char* toString(FsckProblem::Kind kind) {
  using K = FsckProblem::Kind;
  switch (kind) {
    case K::IntegrityCheck: return "integrity";
    case K::MissingFile: return "missing";
    case K::HashMismatch: return "hash-mismatch";
    case K::SizeMismatch: return "size-mismatch";
    case K::Writable: return "writable";
    case K::Orphan: return "orphan";
    case K::StaleTemporary: return "stale-temporary";
  }
  return "integrity";
}

Result<FsckReport> checkBook(Book& book, const JobContext& context) {
  using K = FsckProblem::Kind;
  FsckReport report;
  Catalogue& catalogue = book.catalogue();
  try {
    context.progress(0.0, "integrity check");
    auto lock = book.database().lock();
    Statement check = book.database().prepare("PRAGMA integrity_check");
    while (check.step()) {
      if (check.text(0) != "ok") report.problems.push_back({K::IntegrityCheck, "", "catalogue: " + check.text(0)});
    }
    Statement keys = book.database().prepare("PRAGMA foreign_key_check");
    while (keys.step()) {
      report.problems.push_back({K::IntegrityCheck, "", "catalogue: broken reference in table " + keys.text(0)});
    }

    const std::vector<ImageRecord> images = catalogue.images();
    std::set<fs::path> recorded;
    for (std::size_t i = 0; i < images.size(); ++i) {
      if (context.stopRequested()) return Error{ErrorCode::Cancelled, "fsck cancelled"};
      const ImageRecord& image = images[i];
      context.progress(0.05 + 0.9 * double(i) / double(images.size()), "verifying " + image.path);
      const fs::path file = book.resolve(image.path);
      recorded.insert(file.lexically_normal());
      std::error_code ec;
      if (!fs::exists(file, ec)) {
        report.problems.push_back({K::MissingFile, image.path, image.path + ": recorded but missing"});
        continue;
      }
      const auto size = fs::file_size(file, ec);
      if (!ec && std::int64_t(size) != image.bytes) {
        report.problems.push_back({K::SizeMismatch, image.path, image.path + ": " + std::to_string(size) +
                                                                    " bytes, recorded " + std::to_string(image.bytes)});
      }
      auto hash = sha256File(file);
      if (!hash) {
        report.problems.push_back({K::MissingFile, image.path, hash.error().message});
        continue;
      }
      report.bytesChecked += size;
      ++report.imagesChecked;
      if (*hash != image.sha256) {
        report.problems.push_back({K::HashMismatch, image.path, image.path + ": SHA-256 " + hash->substr(0, 12) +
                                                                    "… differs from recorded " + image.sha256.substr(0, 12) + "…"});
      }
      struct stat st {};
      if (::stat(file.c_str(), &st) == 0 && (st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) != 0) {
        report.problems.push_back({K::Writable, image.path, image.path + ": master is writable (should be read-only)"});
      }
    }

    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(book.mastersDir(), ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (!it->is_regular_file()) continue;
      const fs::path file = it->path().lexically_normal();
      if (recorded.count(file) != 0) continue;
      const std::string relative = fs::relative(file, book.root()).string();
      if (file.filename().string().rfind(kTemporaryPrefix, 0) == 0) {
        report.problems.push_back({K::StaleTemporary, relative, relative + ": temporary left by an interrupted import"});
      } else {
        report.problems.push_back({K::Orphan, relative, relative + ": in masters/ but not in the catalogue"});
      }
    }

    nlohmann::json counts = nlohmann::json::object();
    for (const FsckProblem& p : report.problems) counts[toString(p.kind)] = counts.value(toString(p.kind), 0) + 1;
    Event event;
    event.type = "fsck";
    event.outcome = report.ok() ? Outcome::Success : Outcome::Failure;
    event.parametersJson = nlohmann::json{{"images", report.imagesChecked}, {"problems", counts}}.dump();
    event.message = report.ok() ? "verified " + std::to_string(report.imagesChecked) + " masters, no problems"
                                : std::to_string(report.problems.size()) + " problems found";
    catalogue.recordEvent(event);
  } catch (const DbError& e) {
    return Error{ErrorCode::Corrupt, std::string("catalogue cannot be read: ") + e.what()};
  }
  context.progress(1.0, "verified");
  return report;
}

}  // namespace recto::db
