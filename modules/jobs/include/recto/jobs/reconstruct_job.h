#pragma once
/// Reconstructing a side inside a book: the side's masters → derived/<side>/<run>/ (the
/// layout of reconstruction_pipeline.h) → a reconstruction row with its camera poses, one
/// paradata event per step with input and output hashes, and the side marked reconstructed,
/// all in one transaction once the files are in place. A failed or stopped run records a
/// failure event and leaves the catalogue otherwise unchanged.
#include <filesystem>
#include <string>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/db/book.h"
#include "recto/reconstruct/reconstruction_pipeline.h"

namespace recto::jobs {

struct SideReconstruction {
  db::RowId reconstructionId = 0;
  std::filesystem::path folder;  ///< absolute
  reconstruct::ReconstructionReport report;
};

/// Reconstructs side `sideLabel` ("A1r") of `book`. BadInput when the side has fewer than
/// three photographs; otherwise the errors of reconstructSide.
Result<SideReconstruction> reconstructSideInBook(db::Book& book, const std::string& sideLabel,
                                                 const reconstruct::ReconstructionOptions& options,
                                                 const JobContext& context = JobContext::none());

/// A new run folder name under derived/<side>/ for `kind` ("reconstruction", "restoration"…):
/// kind-YYYYMMDDTHHMMSSZ, with -2, -3 … when taken. Relative to the book.
std::string newRunFolder(const db::Book& book, const std::string& sideLabel, const std::string& kind);

}  // namespace recto::jobs
