#pragma once
/// One import of photographs into a side, run in the background through the JobManager with
/// a cancellable QProgressDialog, ending with a summary (imported / duplicates / rejected).
#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/db/master_import.h"

class QProgressDialog;
class QWidget;

namespace recto::ui {

class BookSession;

/// What the background import produced: a report, or the error that stopped it.
struct ImportOutcome {
  std::optional<db::ImportReport> report;
  std::optional<Error> error;
};

class ImportController : public QObject {
  Q_OBJECT
 public:
  /// Prepares an import of `files` (files or folders) into side `sideLabel`; dialogs are
  /// parented to `dialogParent`. Call start().
  ImportController(BookSession& session, QString sideLabel, QStringList files,
                   db::ImportOptions options, QWidget* dialogParent);
  /// Asks the import to stop and waits for it (it keeps what it has copied).
  ~ImportController() override;

  void start();
  /// Asks the running import to stop after the current file.
  void cancel();
  [[nodiscard]] bool isRunning() const { return running_; }
  [[nodiscard]] const ImportOutcome& outcome() const { return outcome_; }
  [[nodiscard]] const QString& sideLabel() const { return sideLabel_; }

  /// Whether finishing shows the summary box (on by default; tests read outcome()).
  void setShowSummary(bool show) { showSummary_ = show; }

 signals:
  void progressChanged(double fraction, const QString& stage);
  /// The import ended (done, cancelled or failed); outcome() holds the result.
  void finished();

 private:
  void onProgress(double fraction, const QString& stage);
  void onFinished();
  void showSummary();

  BookSession& session_;
  QString sideLabel_;
  QStringList files_;
  db::ImportOptions options_;
  QPointer<QWidget> dialogParent_;
  std::shared_ptr<StopToken> stop_;
  QFutureWatcher<ImportOutcome> watcher_;
  QFuture<ImportOutcome> future_;
  QPointer<QProgressDialog> progress_;
  ImportOutcome outcome_;
  bool running_ = false;
  bool showSummary_ = true;
};

}  // namespace recto::ui
