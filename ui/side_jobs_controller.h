#pragma once
/// Side jobs in the workstation: reconstruct, assess quality or restore one side of the open
/// book in the background (the headless jobs of recto::jobs on the JobManager), with their
/// progress, cancellation and outcome tracked per job for the Jobs dock and the main window.
/// At most one job runs on a side at a time; jobs on different sides run side by side.
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QImage>
#include <QList>
#include <QObject>
#include <QString>

#include <filesystem>
#include <memory>
#include <optional>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/db/records.h"
#include "recto/reconstruct/reconstruction_pipeline.h"

namespace recto::ui {

class BookSession;

/// What a side job does.
enum class SideJobKind { Reconstruct, AssessQuality, Restore };
/// Where a side job is: running, or how it ended.
enum class SideJobState { Running, Done, Failed, Cancelled };

/// Translated name of a kind ("Reconstruction", "Quality assessment", "Restoration").
QString sideJobKindName(SideJobKind kind);
/// Translated name of a state ("running", "done", "failed", "cancelled").
QString sideJobStateName(SideJobState state);

/// What the background part of a side job hands back to the GUI thread.
struct SideJobOutcome {
  std::optional<Error> error;
  /// What to open: texture/folio.obj, the quality folder, or flattened.tif.
  std::filesystem::path result;
  /// Restore: flattened.tif decoded (fitted to 4096 px) off the GUI thread.
  QImage image;
};

/// One side job: its identity, live progress and, once over, its outcome. Owned by the
/// SideJobsController; progress arrives queued on the GUI thread.
class SideJob : public QObject {
  Q_OBJECT
 public:
  /// Asks the job to stop and waits for its worker (which posts to this object).
  ~SideJob() override;

  [[nodiscard]] db::RowId sideId() const { return sideId_; }
  [[nodiscard]] const QString& sideLabel() const { return sideLabel_; }
  [[nodiscard]] SideJobKind kind() const { return kind_; }
  [[nodiscard]] SideJobState state() const { return state_; }
  [[nodiscard]] bool isRunning() const { return state_ == SideJobState::Running; }
  /// Last reported fraction in [0, 1] and the step it named.
  [[nodiscard]] double fraction() const { return fraction_; }
  [[nodiscard]] const QString& stage() const { return stage_; }
  /// Milliseconds since the start; frozen when the job ends.
  [[nodiscard]] qint64 elapsedMs() const;
  /// Why it failed or stopped (empty when done).
  [[nodiscard]] const QString& message() const { return message_; }
  /// The outcome (meaningful once the job has ended).
  [[nodiscard]] const SideJobOutcome& outcome() const { return outcome_; }
  /// Whether cancel() was called.
  [[nodiscard]] bool cancelRequested() const { return stop_->stopRequested(); }

 public slots:
  /// Trips the job's StopToken; the job ends at its next check, as cancelled.
  void cancel();

 signals:
  void progressChanged(double fraction, const QString& stage);
  /// The job ended (done, failed or cancelled); state() and outcome() say how.
  void finished();

 private:
  friend class SideJobsController;
  SideJob(db::RowId sideId, QString sideLabel, SideJobKind kind, std::shared_ptr<StopToken> stop, QObject* parent);
  void onProgress(double fraction, const QString& stage);
  void onFinished();

  db::RowId sideId_;
  QString sideLabel_;
  SideJobKind kind_;
  std::shared_ptr<StopToken> stop_;
  SideJobState state_ = SideJobState::Running;
  double fraction_ = 0.0;
  QString stage_;
  QString message_;
  QElapsedTimer clock_;
  qint64 endedMs_ = -1;
  SideJobOutcome outcome_;
  QFuture<SideJobOutcome> future_;
  QFutureWatcher<SideJobOutcome> watcher_;
};

/// Starts, tracks and cancels the side jobs of one BookSession. Reports failures through the
/// session (the ErrorReporter); the catalogue changes the jobs commit reach the models through
/// the session's change notifications.
class SideJobsController : public QObject {
  Q_OBJECT
 public:
  explicit SideJobsController(BookSession& session, QObject* parent = nullptr);
  /// Cancels every running job and waits for them.
  ~SideJobsController() override;

  /// Starts `kind` on side `sideId`; null when the side does not exist or a job already runs
  /// on it.
  SideJob* start(qint64 sideId, SideJobKind kind);
  /// Whether a job runs on side `sideId`.
  [[nodiscard]] bool isBusy(qint64 sideId) const;
  /// Every job since the last clearFinished(), oldest first.
  [[nodiscard]] const QList<SideJob*>& jobs() const { return jobs_; }
  [[nodiscard]] int runningCount() const;

  /// Options of the jobs started from now on (defaults: the modules' defaults; restore with
  /// automatic constraints).
  void setReconstructionOptions(const reconstruct::ReconstructionOptions& options) { reconstruction_ = options; }
  /// Resolution of flattened.tif for restorations started from now on (default 600 DPI).
  void setRestoreDpi(double dpi) { restoreDpi_ = dpi; }

 public slots:
  /// Forgets the jobs that have ended.
  void clearFinished();
  /// Cancels every running job (they end as cancelled, or done when they finish first).
  void cancelAll();

 signals:
  void jobStarted(recto::ui::SideJob* job);
  /// `job` ended; emitted after failures were reported.
  void jobFinished(recto::ui::SideJob* job);
  /// Ended jobs were removed by clearFinished() (their objects are deleted later).
  void finishedCleared();
  /// A side became busy or free (for enabling the Side actions).
  void busyChanged();

 private:
  void onJobFinished(SideJob* job);

  BookSession& session_;
  QList<SideJob*> jobs_;
  reconstruct::ReconstructionOptions reconstruction_;
  double restoreDpi_ = 600.0;
};

}  // namespace recto::ui
