#include "import_controller.h"

#include <QMessageBox>
#include <QProgressDialog>

#include "book_session.h"
#include "job_manager.h"
#include "qt_text.h"

namespace recto::ui {

ImportController::ImportController(BookSession& session, QString sideLabel, QStringList files,
                                   db::ImportOptions options, QWidget* dialogParent)
    : QObject(&session),
      session_(session),
      sideLabel_(std::move(sideLabel)),
      files_(std::move(files)),
      options_(std::move(options)),
      dialogParent_(dialogParent),
      stop_(session.jobs().newToken()) {
  connect(&watcher_, &QFutureWatcher<ImportOutcome>::finished, this, &ImportController::onFinished);
}

ImportController::~ImportController() {
  stop_->requestStop();
  // The job posts progress to this object: it must be over before this object is gone.
  if (future_.isValid()) future_.waitForFinished();
  delete progress_;
}

void ImportController::start() {
  if (running_) return;
  running_ = true;
  progress_ = new QProgressDialog(tr("Importing images into %1…").arg(sideLabel_), tr("Cancel"), 0, 1000,
                                  dialogParent_);
  progress_->setObjectName(QStringLiteral("importProgress"));
  progress_->setWindowTitle(tr("Import images"));
  progress_->setWindowModality(Qt::WindowModal);
  progress_->setMinimumDuration(400);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  progress_->setValue(0);
  connect(progress_, &QProgressDialog::canceled, this, &ImportController::cancel);

  std::vector<std::filesystem::path> sources;
  for (const QString& file : files_) sources.push_back(toPath(file));
  db::Book* book = &session_.book();
  const std::string side = ss(sideLabel_);
  future_ = session_.jobs().run(
      stop_, [this, book, side, sources, options = options_, stop = stop_](const StopToken&) {
        ImportOutcome outcome;
        auto files = db::expandImportSources(sources);
        if (!files) {
          outcome.error = files.error();
          return outcome;
        }
        // Progress is posted to the GUI thread; the destructor waits for this job, so
        // `this` outlives every call.
        JobContext context(
            [this](double fraction, std::string_view stage) {
              QMetaObject::invokeMethod(
                  this, [this, fraction, text = QString::fromUtf8(stage.data(), qsizetype(stage.size()))] {
                    onProgress(fraction, text);
                  },
                  Qt::QueuedConnection);
            },
            stop.get());
        try {
          auto report = db::importMasters(*book, side, *files, options, context);
          if (report) outcome.report = std::move(report).value();
          else outcome.error = report.error();
        } catch (const std::exception& e) {
          // A bug or a disk failure inside the import must not take the workstation down.
          outcome.error = Error{ErrorCode::Internal, e.what()};
        }
        return outcome;
      });
  watcher_.setFuture(future_);
}

void ImportController::cancel() {
  stop_->requestStop();
  if (progress_) progress_->setLabelText(tr("Cancelling after the current file…"));
}

void ImportController::onProgress(double fraction, const QString& stage) {
  if (progress_ && !stop_->stopRequested()) {
    progress_->setValue(int(fraction * 1000.0));
    progress_->setLabelText(tr("Importing images into %1…").arg(sideLabel_) + QLatin1Char('\n') + stage);
  }
  emit progressChanged(fraction, stage);
}

void ImportController::onFinished() {
  running_ = false;
  if (future_.isResultReadyAt(0)) outcome_ = future_.result();
  else outcome_.error = Error{ErrorCode::Cancelled, "the import was stopped"};
  if (progress_) {
    progress_->reset();
    progress_->hide();
  }
  if (outcome_.error) {
    session_.reportError(tr("Import into %1 failed").arg(sideLabel_), *outcome_.error);
  } else if (showSummary_) {
    showSummary();
  }
  emit finished();
}

void ImportController::showSummary() {
  const db::ImportReport& report = *outcome_.report;
  QString text = tr("%n image(s) imported into %1.", nullptr, report.imported).arg(sideLabel_);
  if (report.cancelled) text += QLatin1Char(' ') + tr("The import was cancelled.");
  QString informative = tr("%n duplicate(s) skipped, ", nullptr, report.duplicates) +
                        tr("%n file(s) rejected.", nullptr, report.rejected);
  QStringList details;
  for (const db::ImportItem& item : report.items) {
    if (item.kind == db::ImportItem::Kind::Rejected) {
      details << tr("Rejected %1: %2").arg(qs(item.source.filename()), qs(item.message));
    } else if (item.kind == db::ImportItem::Kind::Duplicate) {
      details << tr("Duplicate %1: %2").arg(qs(item.source.filename()), qs(item.message));
    }
  }
  auto* box = new QMessageBox(report.rejected > 0 ? QMessageBox::Warning : QMessageBox::Information,
                              tr("Import finished"), text, QMessageBox::Ok, dialogParent_);
  box->setObjectName(QStringLiteral("importSummary"));
  box->setInformativeText(informative);
  if (!details.isEmpty()) box->setDetailedText(details.join(QLatin1Char('\n')));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace recto::ui
