#pragma once
/// QA of a side inside a book: the side's newest reconstruction → quality files (quality_files.h)
/// in <reconstruction>/quality-<time>/ (or a folder the caller names) → a quality_report row
/// with the figures, histograms and worst regions, a paradata event, and the side's status set
/// to qa_passed or qa_failed, against the book's thresholds.
#include <filesystem>
#include <optional>
#include <string>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/db/book.h"
#include "recto/quality/quality_files.h"

namespace recto::jobs {

struct SideQuality {
  db::RowId reportId = 0;
  std::filesystem::path folder;  ///< where the files are
  quality::QualityFiles files;
};

/// NotFound when the side has no reconstruction yet; errors of the files otherwise.
Result<SideQuality> assessSideQuality(db::Book& book, const std::string& sideLabel,
                                      const std::optional<std::filesystem::path>& reportFolder = std::nullopt,
                                      const JobContext& context = JobContext::none());

}  // namespace recto::jobs
