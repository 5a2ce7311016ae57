#include "side_jobs_controller.h"

#include <QCoreApplication>

#include <algorithm>
#include <exception>

#include "book_session.h"
#include "job_manager.h"
#include "qt_text.h"
#include "recto/core/log.h"
#include "recto/jobs/quality_job.h"
#include "recto/jobs/reconstruct_job.h"
#include "thumbnail_store.h"
#if RECTO_HAVE_RESTORE
#include "recto/jobs/restore_job.h"
#endif

namespace recto::ui {
namespace {

/// Longest edge of the restored image shown after a restore (flattened.tif is 600 DPI; a
/// fitted copy keeps the window responsive, the file itself is untouched).
constexpr int kRestoredPreviewEdge = 4096;

/// The job itself, on a worker thread: the headless job function and what to open after it.
SideJobOutcome runSideJob(db::Book& book, const std::string& side, SideJobKind kind,
                          const reconstruct::ReconstructionOptions& reconstruction, double restoreDpi,
                          const JobContext& context) {
  SideJobOutcome outcome;
  switch (kind) {
    case SideJobKind::Reconstruct: {
      auto run = jobs::reconstructSideInBook(book, side, reconstruction, context);
      if (!run)
        outcome.error = run.error();
      else
        outcome.result = run->folder / "texture" / "folio.obj";
      break;
    }
    case SideJobKind::AssessQuality: {
      auto qa = jobs::assessSideQuality(book, side, std::nullopt, context);
      if (!qa)
        outcome.error = qa.error();
      else
        outcome.result = qa->folder;
      break;
    }
    case SideJobKind::Restore: {
#if RECTO_HAVE_RESTORE
      restore::RestoreSideOptions options;
      options.automatic = true;
      options.dpi = restoreDpi;
      auto restored = jobs::restoreSideInBook(book, side, options, context);
      if (!restored) {
        outcome.error = restored.error();
      } else {
        outcome.result = restored->folder / "flattened.tif";
        LoadedImage image = loadPreview(outcome.result, kRestoredPreviewEdge);
        // The restoration is recorded either way; a preview that cannot be decoded only
        // means the window shows the reason instead of the picture.
        if (image.error.isEmpty())
          outcome.image = std::move(image.image);
        else
          recto::log::warning("ui", "cannot show " + outcome.result.string() + ": " + ss(image.error));
      }
#else
      (void)restoreDpi;
      outcome.error = Error{ErrorCode::Internal, "this build of Recto has no restoration module"};
#endif
      break;
    }
  }
  return outcome;
}

}  // namespace

QString sideJobKindName(SideJobKind kind) {
  switch (kind) {
    case SideJobKind::Reconstruct: return QCoreApplication::translate("SideJob", "Reconstruction");
    case SideJobKind::AssessQuality: return QCoreApplication::translate("SideJob", "Quality assessment");
    case SideJobKind::Restore: return QCoreApplication::translate("SideJob", "Restoration");
  }
  return {};
}

QString sideJobStateName(SideJobState state) {
  switch (state) {
    case SideJobState::Running: return QCoreApplication::translate("SideJob", "running");
    case SideJobState::Done: return QCoreApplication::translate("SideJob", "done");
    case SideJobState::Failed: return QCoreApplication::translate("SideJob", "failed");
    case SideJobState::Cancelled: return QCoreApplication::translate("SideJob", "cancelled");
  }
  return {};
}

SideJob::SideJob(db::RowId sideId, QString sideLabel, SideJobKind kind, std::shared_ptr<StopToken> stop,
                 QObject* parent)
    : QObject(parent), sideId_(sideId), sideLabel_(std::move(sideLabel)), kind_(kind), stop_(std::move(stop)) {
  clock_.start();
  connect(&watcher_, &QFutureWatcher<SideJobOutcome>::finished, this, &SideJob::onFinished);
}

SideJob::~SideJob() {
  stop_->requestStop();
  // The worker posts progress to this object: it must be over before this object is gone.
  if (future_.isValid()) future_.waitForFinished();
}

qint64 SideJob::elapsedMs() const {
  return endedMs_ >= 0 ? endedMs_ : clock_.elapsed();
}

void SideJob::cancel() {
  if (isRunning()) stop_->requestStop();
}

void SideJob::onProgress(double fraction, const QString& stage) {
  if (!isRunning()) return;  // a late progress event after the end
  fraction_ = fraction;
  stage_ = stage;
  emit progressChanged(fraction, stage);
}

void SideJob::onFinished() {
  endedMs_ = clock_.elapsed();
  if (future_.isResultReadyAt(0))
    outcome_ = future_.result();
  else
    outcome_.error = Error{ErrorCode::Cancelled, "the job was stopped before it started"};
  if (!outcome_.error) {
    state_ = SideJobState::Done;
    fraction_ = 1.0;
  } else if (outcome_.error->code == ErrorCode::Cancelled || stop_->stopRequested()) {
    state_ = SideJobState::Cancelled;
    message_ = qs(outcome_.error->message);
  } else {
    state_ = SideJobState::Failed;
    message_ = qs(outcome_.error->message);
  }
  emit finished();
}

SideJobsController::SideJobsController(BookSession& session, QObject* parent) : QObject(parent), session_(session) {}

SideJobsController::~SideJobsController() {
  cancelAll();
  // Each job's destructor waits for its worker; delete them here, while the session (and
  // its book) certainly exists.
  qDeleteAll(jobs_);
  jobs_.clear();
}

bool SideJobsController::isBusy(qint64 sideId) const {
  return std::any_of(jobs_.begin(), jobs_.end(),
                     [sideId](const SideJob* job) { return job->isRunning() && job->sideId() == sideId; });
}

int SideJobsController::runningCount() const {
  return int(std::count_if(jobs_.begin(), jobs_.end(), [](const SideJob* job) { return job->isRunning(); }));
}

SideJob* SideJobsController::start(qint64 sideId, SideJobKind kind) {
  const std::optional<db::Side> side = session_.catalogue().side(sideId);
  if (!side || isBusy(sideId)) return nullptr;
  auto* job = new SideJob(sideId, qs(side->label()), kind, session_.jobs().newToken(), this);
  jobs_.push_back(job);
  connect(job, &SideJob::finished, this, [this, job] { onJobFinished(job); });

  db::Book* book = &session_.book();
  const std::string label = side->label();
  job->future_ = session_.jobs().run(job->stop_, [job, book, label, kind, options = reconstruction_, dpi = restoreDpi_,
                                                  stop = job->stop_](const StopToken&) {
    // Progress is posted to the GUI thread; the job's destructor waits for this worker,
    // so `job` outlives every call.
    JobContext context(
        [job](double fraction, std::string_view stage) {
          QMetaObject::invokeMethod(
              job,
              [job, fraction, text = QString::fromUtf8(stage.data(), qsizetype(stage.size()))] {
                job->onProgress(fraction, text);
              },
              Qt::QueuedConnection);
        },
        stop.get());
    if (context.stopRequested()) {
      SideJobOutcome stopped;
      stopped.error = Error{ErrorCode::Cancelled, "the job was cancelled before it started"};
      return stopped;
    }
    try {
      return runSideJob(*book, label, kind, options, dpi, context);
    } catch (const std::exception& e) {
      // A bug or a disk failure inside a job must not take the workstation down.
      SideJobOutcome failed;
      failed.error = Error{ErrorCode::Internal, e.what()};
      return failed;
    }
  });
  job->watcher_.setFuture(job->future_);
  recto::log::info("ui", ss(tr("%1 of %2").arg(sideJobKindName(kind), qs(label))) + " started");
  emit jobStarted(job);
  emit busyChanged();
  return job;
}

void SideJobsController::onJobFinished(SideJob* job) {
  const QString what = tr("%1 of %2").arg(sideJobKindName(job->kind()), job->sideLabel());
  switch (job->state()) {
    case SideJobState::Done:
      recto::log::info("ui", ss(what) + " done in " + std::to_string(job->elapsedMs() / 1000) + " s");
      break;
    case SideJobState::Cancelled:
      // The user asked for it: a line in the log (and the Jobs dock), no message box.
      recto::log::info("ui", ss(what) + " cancelled: " + ss(job->message()));
      break;
    case SideJobState::Failed: session_.reportError(tr("%1 failed").arg(what), *job->outcome().error); break;
    case SideJobState::Running: break;
  }
  emit jobFinished(job);
  emit busyChanged();
}

void SideJobsController::clearFinished() {
  QList<SideJob*> running;
  for (SideJob* job : jobs_) {
    if (job->isRunning())
      running.push_back(job);
    else
      job->deleteLater();
  }
  if (running.size() == jobs_.size()) return;
  jobs_ = running;
  emit finishedCleared();
}

void SideJobsController::cancelAll() {
  for (SideJob* job : jobs_) job->cancel();
}

}  // namespace recto::ui
