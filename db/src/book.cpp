#include "recto/db/book.h"

#include "book_lock.h"
#include "migrations.h"
#include "recto/core/durable_file.h"
#include "recto/core/log.h"

namespace recto::db {
namespace fs = std::filesystem;
namespace {

// Applies every migration newer than the catalogue's user_version, each in one transaction
// together with its version bump, so a crash leaves the schema at a whole version.
Status migrate(Database& db) {
  const int current = db.userVersion();
  if (current > Book::schemaVersion()) {
    return Error{ErrorCode::Corrupt, "catalogue " + db.file().string() + " has schema version " +
                                         std::to_string(current) + ", newer than this Recto (" +
                                         std::to_string(Book::schemaVersion()) + "); upgrade Recto"};
  }
  for (const Migration& m : migrations()) {
    if (m.version <= current) continue;
    Transaction tx(db);
    db.execute(m.sql);
    db.setUserVersion(m.version);
    tx.commit();
    log::info("db", std::string("applied migration ") + m.name);
  }
  return {};
}

Status checkIsCatalogue(Database& db) {
  try {
    Statement s = db.prepare("PRAGMA quick_check");
    s.step();
    if (s.text(0) != "ok") {
      return Error{ErrorCode::Corrupt, "catalogue " + db.file().string() + " is damaged: " + s.text(0)};
    }
  } catch (const DbError& e) {
    return Error{ErrorCode::Corrupt, "catalogue " + db.file().string() + " is not readable: " + e.what()};
  }
  return {};
}

}  // namespace

Status BookOpenOptions::Check() const {
  if (holder.empty()) return Error{ErrorCode::BadInput, "BookOpenOptions.holder is empty"};
  return {};
}

int Book::schemaVersion() { return migrations().empty() ? 0 : migrations().back().version; }

fs::path bookFolder(fs::path path) {
  while (!path.empty() && !path.has_filename()) path = path.parent_path();  // "x.recto/"
  if (path.extension() != ".recto") path += ".recto";
  return path;
}

Book::Book(fs::path root, std::unique_ptr<BookLock> lock, std::unique_ptr<Database> db)
    : root_(std::move(root)), lock_(std::move(lock)), db_(std::move(db)),
      catalogue_(std::make_unique<Catalogue>(*db_)) {}

Book::~Book() = default;

Result<std::unique_ptr<Book>> Book::create(fs::path folder, const BookInfo& info,
                                           const BookOpenOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  if (info.title.empty()) return Error{ErrorCode::BadInput, "a book needs a title"};
  const fs::path root = fs::absolute(bookFolder(std::move(folder)));
  std::error_code ec;
  if (fs::exists(root, ec)) return Error{ErrorCode::Conflict, "book " + root.string() + " already exists"};
  // Build the folder under a temporary name and rename it, so a half-made book never appears.
  const fs::path staging = root.parent_path() / (std::string(kTemporaryPrefix) + root.filename().string());
  fs::remove_all(staging, ec);
  for (const char* sub : {"masters", "derived", "exports"}) {
    fs::create_directories(staging / sub, ec);
    if (ec) return Error{ErrorCode::Io, "cannot create " + (staging / sub).string() + ": " + ec.message()};
  }
  try {
    Database db(staging / "catalogue.sqlite", true);
    if (auto s = migrate(db); !s) return s.error();
    Catalogue catalogue(db);
    BookInfo stored = info;
    stored.createdUtc = utcNow();
    Transaction tx(db);
    db.prepare("INSERT INTO book(id, title, institution, shelfmark, notes, created_utc) VALUES (1, ?, ?, ?, ?, ?)")
        .bind(1, stored.title).bind(2, stored.institution).bind(3, stored.shelfmark)
        .bind(4, stored.notes).bind(5, stored.createdUtc).run();
    Event event;
    event.type = "book-create";
    event.message = "created book \"" + stored.title + "\"";
    catalogue.recordEvent(event);
    tx.commit();
  } catch (const DbError& e) {
    fs::remove_all(staging, ec);
    return Error{ErrorCode::Io, std::string("cannot create catalogue: ") + e.what()};
  }
  if (auto s = syncDirectory(staging); !s) return s.error();
  fs::rename(staging, root, ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + root.string() + ": " + ec.message()};
  if (auto s = syncDirectory(root.parent_path()); !s) return s.error();
  return open(root, options);
}

Result<std::unique_ptr<Book>> Book::open(fs::path folder, const BookOpenOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  fs::path root = folder;
  std::error_code ec;
  if (!fs::exists(root / "catalogue.sqlite", ec)) root = bookFolder(folder);
  root = fs::absolute(root);
  if (!fs::is_directory(root, ec)) return Error{ErrorCode::NotFound, "no book at " + folder.string()};
  if (!fs::exists(root / "catalogue.sqlite", ec)) {
    return Error{ErrorCode::NotFound, root.string() + " is not a Recto book (no catalogue.sqlite)"};
  }
  auto lock = BookLock::acquire(root, options.holder);
  if (!lock) return lock.error();
  std::unique_ptr<Database> db;
  try {
    db = std::make_unique<Database>(root / "catalogue.sqlite", false);
  } catch (const DbError& e) {
    return Error{ErrorCode::Corrupt, e.what()};
  }
  if (auto s = checkIsCatalogue(*db); !s) return s.error();
  try {
    if (auto s = migrate(*db); !s) return s.error();
  } catch (const DbError& e) {
    return Error{ErrorCode::Corrupt, std::string("cannot migrate catalogue: ") + e.what()};
  }
  for (const char* sub : {"masters", "derived", "exports"}) fs::create_directories(root / sub, ec);
  return std::unique_ptr<Book>(new Book(root, std::move(lock).value(), std::move(db)));
}

}  // namespace recto::db
