#pragma once
/// An open book as the workstation holds it: the db::Book, its undo stack, the job manager
/// that runs work on it, and the catalogue's change notifications re-emitted on the GUI thread.
#include <QMetaType>
#include <QObject>
#include <QString>

#include <filesystem>
#include <memory>

#include "recto/core/result.h"
#include "recto/db/book.h"
#include "recto/db/records.h"

class QUndoStack;

namespace recto::ui {

class JobManager;

class BookSession : public QObject {
  Q_OBJECT
 public:
  /// Opens an existing book (NAME.recto); the error says why not (missing, locked, corrupt).
  static Result<std::unique_ptr<BookSession>> open(const std::filesystem::path& folder);
  /// Creates a new book at `folder` (".recto" appended when missing) and opens it.
  static Result<std::unique_ptr<BookSession>> create(const std::filesystem::path& folder,
                                                     const db::BookInfo& info);
  /// Stops and waits for every job, then closes the book.
  ~BookSession() override;

  [[nodiscard]] db::Book& book() { return *book_; }
  [[nodiscard]] db::Catalogue& catalogue() { return book_->catalogue(); }
  [[nodiscard]] QUndoStack* undoStack() { return undoStack_; }
  [[nodiscard]] JobManager& jobs() { return *jobs_; }
  /// The book's folder, e.g. /archive/GPB.recto.
  [[nodiscard]] QString rootPath() const;
  /// Title for the window: the book's title, or its folder name.
  [[nodiscard]] QString displayName();

  /// Shows a data-caused failure to the user (through errorOccurred).
  void reportError(const QString& what, const Error& error);

 signals:
  /// A committed catalogue change, always delivered on the GUI thread.
  void changed(const recto::db::Change& change);
  /// A failure a user should see: what was attempted and why it failed.
  void errorOccurred(const QString& what, const QString& message);

 private:
  explicit BookSession(std::unique_ptr<db::Book> book);
  std::unique_ptr<db::Book> book_;
  std::unique_ptr<JobManager> jobs_;  // destroyed (waited for) before book_
  QUndoStack* undoStack_ = nullptr;
  int subscription_ = 0;
};

}  // namespace recto::ui

Q_DECLARE_METATYPE(recto::db::Change)
