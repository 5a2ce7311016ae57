#pragma once
/// Restoring a side inside a book: the side's newest reconstruction's textured sheet →
/// derived/<side>/restoration-<time>/ (restore_side.h's layout) → a constraint revision (the
/// constraints.json it used, hashed), a restoration row and a paradata event, and the side
/// marked restored, in one transaction once the files are in place.
#include <filesystem>
#include <string>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/db/book.h"
#include "recto/restore/restore_side.h"

namespace recto::jobs {

struct SideRestoration {
  db::RowId restorationId = 0;
  int revision = 0;
  std::filesystem::path folder;  ///< absolute
  restore::RestoreSideResult result;
};

/// texture/folio.obj of the side's newest reconstruction; NotFound without one.
Result<std::filesystem::path> latestReconstructionMesh(db::Book& book, const std::string& sideLabel);

/// Restores side `sideLabel`; the book's nominal x-height (if set) scales the result.
Result<SideRestoration> restoreSideInBook(db::Book& book, const std::string& sideLabel,
                                          restore::RestoreSideOptions options,
                                          const JobContext& context = JobContext::none());

}  // namespace recto::jobs
