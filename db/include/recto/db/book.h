#pragma once
/// A book on disk: the folder NAME.recto/ with catalogue.sqlite, masters/, derived/, exports/,
/// opened under an exclusive advisory lock so only one process writes it at a time.
#include <filesystem>
#include <memory>
#include <string>

#include "recto/core/result.h"
#include "recto/db/catalogue.h"
#include "recto/db/records.h"
#include "recto/db/sqlite.h"

namespace recto::db {

/// Options for opening or creating a book.
struct BookOpenOptions {
  /// Name of the program holding the lock, shown to a second process ("recto-cli import").
  std::string holder = "recto";
  [[nodiscard]] Status Check() const;
};

class BookLock;

class Book {
 public:
  /// Creates NAME.recto/ (".recto" is appended when missing) with an empty catalogue at the
  /// newest schema. Conflict if it exists.
  static Result<std::unique_ptr<Book>> create(std::filesystem::path folder, const BookInfo& info,
                                              const BookOpenOptions& options = {});
  /// Opens an existing book, migrating its schema forward. NotFound if absent; Locked naming
  /// the holder if another process has it open; Corrupt if the catalogue is unreadable or
  /// from a newer Recto.
  static Result<std::unique_ptr<Book>> open(std::filesystem::path folder,
                                            const BookOpenOptions& options = {});
  ~Book();

  [[nodiscard]] const std::filesystem::path& root() const { return root_; }
  [[nodiscard]] std::filesystem::path mastersDir() const { return root_ / "masters"; }
  [[nodiscard]] std::filesystem::path derivedDir() const { return root_ / "derived"; }
  [[nodiscard]] std::filesystem::path exportsDir() const { return root_ / "exports"; }
  [[nodiscard]] std::filesystem::path catalogueFile() const { return root_ / "catalogue.sqlite"; }
  /// Absolute path of a path stored relative to the book.
  [[nodiscard]] std::filesystem::path resolve(const std::string& relative) const { return root_ / relative; }

  [[nodiscard]] Database& database() { return *db_; }
  [[nodiscard]] Catalogue& catalogue() { return *catalogue_; }

  /// The newest schema version this build knows.
  static int schemaVersion();

 private:
  Book(std::filesystem::path root, std::unique_ptr<BookLock> lock, std::unique_ptr<Database> db);
  std::filesystem::path root_;
  std::unique_ptr<BookLock> lock_;
  std::unique_ptr<Database> db_;
  std::unique_ptr<Catalogue> catalogue_;
};

/// The folder a user's path names: appends ".recto" unless present.
std::filesystem::path bookFolder(std::filesystem::path path);

}  // namespace recto::db
