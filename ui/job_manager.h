#pragma once
/// The one place where the workstation runs work off the GUI thread: QtConcurrent on a
/// dedicated QThreadPool. Each job gets a StopToken; shutdown() asks every job to stop and
/// waits for all of them, so nothing a job touches (the open book) goes away under it.
#include <QObject>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "recto/core/job_context.h"

namespace recto::ui {

class JobManager : public QObject {
  Q_OBJECT
 public:
  /// A pool of `maxThreads` workers (at least 1; 0 picks ideal thread count − 1, at least 2).
  explicit JobManager(int maxThreads = 0, QObject* parent = nullptr);
  /// Calls shutdown().
  ~JobManager() override;

  /// A new stop token that shutdown() will trip; share it with a cancel button.
  std::shared_ptr<StopToken> newToken();

  /// Runs `fn(const StopToken&)` on the pool with a fresh token; returns its future.
  template <typename Fn>
  auto run(Fn fn) {
    return run(newToken(), std::move(fn));
  }
  /// Runs `fn(const StopToken&)` on the pool with `token` (from newToken()).
  template <typename Fn>
  auto run(std::shared_ptr<StopToken> token, Fn fn) {
    return QtConcurrent::run(&pool_, [token = std::move(token), fn = std::move(fn)]() mutable {
      return fn(static_cast<const StopToken&>(*token));
    });
  }

  /// Requests every job to stop and blocks until the pool is idle. Idempotent.
  void shutdown();
  /// Blocks until the pool is idle without asking jobs to stop (tests, orderly close).
  void waitForIdle();
  [[nodiscard]] int activeJobs() const { return pool_.activeThreadCount(); }

 private:
  QThreadPool pool_;
  std::mutex mutex_;
  std::vector<std::weak_ptr<StopToken>> tokens_;
};

}  // namespace recto::ui
