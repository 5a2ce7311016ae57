#pragma once
/// Bringing original photographs into a book safely: each is checked, copied into
/// masters/<side>/ through a temporary file, fsynced, renamed, made read-only, and recorded
/// together with one import event in a single transaction.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "recto/capture/image_probe.h"
#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/db/book.h"

namespace recto::db {

/// Options of importMasters; bound to `recto-cli import` flags and the import dialog.
struct ImportOptions {
  /// Role recorded for every imported image (default close-up).
  ImageRole role = ImageRole::CloseUp;
  /// How thoroughly each file is checked before it is accepted (default: structure).
  capture::IntegrityCheck check = capture::IntegrityCheck::Structure;
  /// Capture session to attach the images to; a new one is made when empty.
  std::optional<RowId> sessionId;
  /// Details of the new capture session (ignored with sessionId). Camera and lens default
  /// to the first image's EXIF.
  std::string operatorName;
  std::string cameraBody;
  std::string lens;
  std::string lighting;
  [[nodiscard]] Status Check() const { return {}; }
};

/// What happened to one source file.
struct ImportItem {
  enum class Kind { Imported, Duplicate, Rejected };
  Kind kind = Kind::Rejected;
  std::filesystem::path source;
  std::string message;           ///< why it was rejected, or where the duplicate lives
  std::optional<ImageRecord> image;  ///< the recorded master (Imported)
};

struct ImportReport {
  std::vector<ImportItem> items;
  int imported = 0;
  int duplicates = 0;
  int rejected = 0;
  bool cancelled = false;
  std::uint64_t bytes = 0;  ///< bytes copied
  RowId eventId = 0;        ///< the import event (0 when nothing was attempted)
  RowId sessionId = 0;
};

/// Files a source list names: regular files as given; folders expanded (not recursively) to
/// their image files by extension, sorted by name. A path that does not exist stays in the
/// list, so importMasters rejects it with its own message.
Result<std::vector<std::filesystem::path>> expandImportSources(
    const std::vector<std::filesystem::path>& sources);

/// Imports `files` into side `sideLabel` of `book`. A bad file is rejected with a message and
/// changes nothing; exact duplicates (by SHA-256, anywhere in the book) are skipped. A file
/// already in masters/ with the same content (left by a killed import) is adopted. Stopping
/// through `context` keeps what was imported so far. Errors only for a missing side or a
/// failure that affects the whole import (disk, catalogue).
Result<ImportReport> importMasters(Book& book, const std::string& sideLabel,
                                   const std::vector<std::filesystem::path>& files,
                                   const ImportOptions& options, const JobContext& context);

}  // namespace recto::db
