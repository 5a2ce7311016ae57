#pragma once
/// Verifying a book: every master's hash and size against its row, SQLite's integrity check,
/// files in masters/ that no row names (orphans), rows whose file is gone, stale temporaries.
#include <filesystem>
#include <string>
#include <vector>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/db/book.h"

namespace recto::db {

struct FsckProblem {
  enum class Kind { IntegrityCheck, MissingFile, HashMismatch, SizeMismatch, Writable, Orphan, StaleTemporary };
  Kind kind = Kind::IntegrityCheck;
  std::string path;     ///< relative to the book, when the problem is a file
  std::string message;  ///< one line a user can act on
};

const char* toString(FsckProblem::Kind kind);

struct FsckReport {
  int imagesChecked = 0;
  std::uint64_t bytesChecked = 0;
  std::vector<FsckProblem> problems;
  [[nodiscard]] bool ok() const { return problems.empty(); }
};

/// Checks `book` and records an fsck event with the outcome. Reads every master once.
Result<FsckReport> checkBook(Book& book, const JobContext& context);

}  // namespace recto::db
