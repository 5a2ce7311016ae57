#include "book_session.h"

#include <QUndoStack>

#include "job_manager.h"
#include "qt_text.h"

namespace recto::ui {

namespace {
db::BookOpenOptions guiOptions() {
  db::BookOpenOptions options;
  options.holder = "recto (workstation)";
  return options;
}
}  // namespace

Result<std::unique_ptr<BookSession>> BookSession::open(const std::filesystem::path& folder) {
  auto book = db::Book::open(folder, guiOptions());
  if (!book) return book.error();
  return std::unique_ptr<BookSession>(new BookSession(std::move(book).value()));
}

Result<std::unique_ptr<BookSession>> BookSession::create(const std::filesystem::path& folder,
                                                         const db::BookInfo& info) {
  auto book = db::Book::create(folder, info, guiOptions());
  if (!book) return book.error();
  return std::unique_ptr<BookSession>(new BookSession(std::move(book).value()));
}

BookSession::BookSession(std::unique_ptr<db::Book> book)
    : book_(std::move(book)), jobs_(std::make_unique<JobManager>()) {
  undoStack_ = new QUndoStack(this);
  qRegisterMetaType<recto::db::Change>("recto::db::Change");
  // Called on whichever thread committed the change, under the connection's lock; only
  // queue it here. unsubscribe() in the destructor takes the same lock, so no call is in
  // flight once it returns, and events still queued die with this object.
  subscription_ = catalogue().subscribe([this](const db::Change& change) {
    QMetaObject::invokeMethod(
        this, [this, change] { emit changed(change); }, Qt::QueuedConnection);
  });
}

BookSession::~BookSession() {
  catalogue().unsubscribe(subscription_);
  jobs_->shutdown();
  delete undoStack_;  // commands refer to this session
  undoStack_ = nullptr;
  jobs_.reset();
}

QString BookSession::rootPath() const { return qs(book_->root()); }

QString BookSession::displayName() {
  const QString title = qs(catalogue().bookInfo().title);
  return title.isEmpty() ? qs(book_->root().filename()) : title;
}

void BookSession::reportError(const QString& what, const Error& error) {
  emit errorOccurred(what, qs(error.message));
}

}  // namespace recto::ui
