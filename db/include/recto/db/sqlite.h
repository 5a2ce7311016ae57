#pragma once
/// A thin RAII layer over the sqlite3 C API: a connection, prepared statements with typed
/// binding and columns, and transactions that nest through savepoints. Every failure throws
/// DbError carrying SQLite's message and the SQL it came from.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace recto::db {

/// An SQLite failure, with the SQL text that caused it in what().
class DbError : public std::runtime_error {
 public:
  DbError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  /// SQLite's extended result code (SQLITE_CONSTRAINT_UNIQUE, SQLITE_FULL, ...).
  [[nodiscard]] int code() const { return code_; }
  [[nodiscard]] bool isConstraintViolation() const;

 private:
  int code_;
};

class Database;

/// One prepared statement. Bind with 1-based indices, step(), read columns 0-based.
class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&& other) noexcept;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, std::int64_t(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
  Statement& bind(int index, const std::string& value) { return bind(index, std::string_view(value)); }
  Statement& bindNull(int index);
  /// Binds raw bytes (a BLOB), copied.
  Statement& bindBlob(int index, const void* data, std::size_t bytes);
  template <typename T>
  Statement& bind(int index, const std::optional<T>& value) {
    return value ? bind(index, *value) : bindNull(index);
  }

  /// Advances to the next row; false when done.
  bool step();
  /// Runs a statement that returns no rows.
  void run();
  /// Clears bindings and rewinds, so the statement can run again.
  void reset();

  [[nodiscard]] bool isNull(int column) const;
  [[nodiscard]] std::int64_t int64(int column) const;
  [[nodiscard]] int int32(int column) const { return static_cast<int>(int64(column)); }
  [[nodiscard]] double real(int column) const;
  [[nodiscard]] std::string text(int column) const;
  /// A BLOB column's bytes (empty for NULL).
  [[nodiscard]] std::vector<std::uint8_t> blob(int column) const;
  [[nodiscard]] std::optional<double> optionalReal(int column) const;
  [[nodiscard]] std::optional<std::int64_t> optionalInt64(int column) const;

 private:
  void check(int rc, const char* what) const;
  Database* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

/// One connection, opened with foreign keys on, WAL journal and full fsync on commit.
/// Thread use: every caller holds lock() around a group of statements (the Catalogue and
/// Transaction do so), so a background import and the GUI can share one book.
class Database {
 public:
  /// Opens (creating if `create`) the database file.
  Database(const std::filesystem::path& file, bool create);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs one or more statements without parameters (schema, pragmas).
  void execute(std::string_view sql);
  /// Prepares a statement on this connection.
  Statement prepare(std::string_view sql) { return Statement(*this, sql); }
  [[nodiscard]] std::int64_t lastInsertId() const;
  [[nodiscard]] int changes() const;
  [[nodiscard]] int userVersion();
  void setUserVersion(int version);
  [[nodiscard]] sqlite3* handle() const { return db_; }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

  /// Serialises use of the connection across threads; recursive, so API calls nest.
  [[nodiscard]] std::unique_lock<std::recursive_mutex> lock() { return std::unique_lock(mutex_); }

  /// Depth of open transactions (0 outside any).
  [[nodiscard]] int transactionDepth() const { return depth_; }
  /// Calls `fn` once the outermost transaction commits (at once outside a transaction);
  /// dropped if it rolls back. Used to publish change notifications only for durable data.
  void afterCommit(std::function<void()> fn);

 private:
  friend class Transaction;
  std::filesystem::path file_;
  std::recursive_mutex mutex_;
  sqlite3* db_ = nullptr;
  int depth_ = 0;
  std::vector<std::function<void()>> pendingAfterCommit_;
};

/// A transaction: BEGIN IMMEDIATE at the outermost level, a savepoint inside another.
/// Rolls back on destruction unless commit() was called.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  std::unique_lock<std::recursive_mutex> lock_;  // held for the transaction's lifetime
  int level_;
  std::size_t pendingMark_;  // afterCommit callbacks registered before this transaction
  bool done_ = false;
};

}  // namespace recto::db
