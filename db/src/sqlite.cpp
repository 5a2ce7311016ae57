#include "recto/db/sqlite.h"

#include <sqlite3.h>

#include "recto/core/check.h"

namespace recto::db {
namespace {

[[noreturn]] void fail(sqlite3* db, int rc, const std::string& context) {
  const char* message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  const int code = db != nullptr ? sqlite3_extended_errcode(db) : rc;
  throw DbError(code, std::string("SQLite: ") + message + " [" + context + "]");
}

}  // namespace

bool DbError::isConstraintViolation() const { return (code_ & 0xff) == SQLITE_CONSTRAINT; }

Statement::Statement(Database& db, std::string_view sql) : db_(&db), sql_(sql) {
  const int rc = sqlite3_prepare_v2(db.handle(), sql_.c_str(), int(sql_.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) fail(db.handle(), rc, "prepare: " + sql_);
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), stmt_(other.stmt_), sql_(std::move(other.sql_)) {
  other.stmt_ = nullptr;
}

void Statement::check(int rc, const char* what) const {
  if (rc != SQLITE_OK) fail(db_->handle(), rc, std::string(what) + ": " + sql_);
}

Statement& Statement::bind(int index, std::int64_t value) {
  check(sqlite3_bind_int64(stmt_, index, value), "bind");
  return *this;
}
Statement& Statement::bind(int index, double value) {
  check(sqlite3_bind_double(stmt_, index, value), "bind");
  return *this;
}
Statement& Statement::bind(int index, std::string_view value) {
  check(sqlite3_bind_text(stmt_, index, value.data(), int(value.size()), SQLITE_TRANSIENT), "bind");
  return *this;
}
Statement& Statement::bindNull(int index) {
  check(sqlite3_bind_null(stmt_, index), "bind");
  return *this;
}

Statement& Statement::bindBlob(int index, const void* data, std::size_t bytes) {
  check(sqlite3_bind_blob64(stmt_, index, data, sqlite3_uint64(bytes), SQLITE_TRANSIENT), "bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_->handle(), rc, "step: " + sql_);
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::isNull(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
std::int64_t Statement::int64(int column) const { return sqlite3_column_int64(stmt_, column); }
double Statement::real(int column) const { return sqlite3_column_double(stmt_, column); }
std::string Statement::text(int column) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  return p != nullptr ? std::string(p, std::size_t(sqlite3_column_bytes(stmt_, column))) : std::string();
}
std::vector<std::uint8_t> Statement::blob(int column) const {
  const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, column));
  return p != nullptr ? std::vector<std::uint8_t>(p, p + sqlite3_column_bytes(stmt_, column)) : std::vector<std::uint8_t>();
}
std::optional<double> Statement::optionalReal(int column) const {
  return isNull(column) ? std::nullopt : std::optional<double>(real(column));
}
std::optional<std::int64_t> Statement::optionalInt64(int column) const {
  return isNull(column) ? std::nullopt : std::optional<std::int64_t>(int64(column));
}

Database::Database(const std::filesystem::path& file, bool create) : file_(file) {
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_FULLMUTEX;
  const int rc = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw DbError(rc, "SQLite: cannot open " + file.string() + ": " + message);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 5000);
  // The catalogue is the archive's record: WAL with synchronous=FULL makes every commit durable.
  execute("PRAGMA foreign_keys = ON; PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL;");
}

Database::~Database() { sqlite3_close(db_); }

void Database::execute(std::string_view sql) {
  const std::string text(sql);
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    const std::string message = error != nullptr ? error : sqlite3_errstr(rc);
    sqlite3_free(error);
    throw DbError(sqlite3_extended_errcode(db_), "SQLite: " + message + " [" + text.substr(0, 200) + "]");
  }
}

std::int64_t Database::lastInsertId() const { return sqlite3_last_insert_rowid(db_); }
int Database::changes() const { return sqlite3_changes(db_); }

int Database::userVersion() {
  Statement s(*this, "PRAGMA user_version");
  s.step();
  return s.int32(0);
}

void Database::setUserVersion(int version) {
  execute("PRAGMA user_version = " + std::to_string(version));
}

void Database::afterCommit(std::function<void()> fn) {
  if (depth_ == 0) fn();
  else pendingAfterCommit_.push_back(std::move(fn));
}

Transaction::Transaction(Database& db)
    : db_(db), lock_(db.lock()), level_(db.depth_), pendingMark_(db.pendingAfterCommit_.size()) {
  db_.execute(level_ == 0 ? "BEGIN IMMEDIATE" : "SAVEPOINT sp" + std::to_string(level_));
  ++db_.depth_;
}

void Transaction::commit() {
  RECTO_CHECK(!done_, "Transaction committed twice");
  RECTO_CHECK(db_.depth_ == level_ + 1, "inner transaction still open at commit");
  db_.execute(level_ == 0 ? "COMMIT" : "RELEASE sp" + std::to_string(level_));
  --db_.depth_;
  done_ = true;
  if (level_ == 0) {
    auto pending = std::move(db_.pendingAfterCommit_);
    db_.pendingAfterCommit_.clear();
    for (auto& fn : pending) fn();
  }
}

Transaction::~Transaction() {
  if (done_) return;
  try {
    if (level_ == 0) {
      db_.execute("ROLLBACK");
      db_.pendingAfterCommit_.clear();
    } else {
      db_.execute("ROLLBACK TO sp" + std::to_string(level_) + "; RELEASE sp" + std::to_string(level_));
      db_.pendingAfterCommit_.resize(pendingMark_);
    }
  } catch (const DbError&) {
    // SQLite may already have rolled back (e.g. after SQLITE_FULL); nothing more to undo.
  }
  --db_.depth_;
}

}  // namespace recto::db
