#include "job_manager.h"

#include <QThread>
#include <algorithm>

namespace recto::ui {

JobManager::JobManager(int maxThreads, QObject* parent) : QObject(parent) {
  if (maxThreads <= 0) maxThreads = std::max(2, QThread::idealThreadCount() - 1);
  pool_.setMaxThreadCount(maxThreads);
  pool_.setObjectName(QStringLiteral("recto-jobs"));
}

JobManager::~JobManager() { shutdown(); }

std::shared_ptr<StopToken> JobManager::newToken() {
  auto token = std::make_shared<StopToken>();
  std::lock_guard lock(mutex_);
  std::erase_if(tokens_, [](const std::weak_ptr<StopToken>& t) { return t.expired(); });
  tokens_.push_back(token);
  return token;
}

void JobManager::shutdown() {
  {
    std::lock_guard lock(mutex_);
    for (auto& weak : tokens_) {
      if (auto token = weak.lock()) token->requestStop();
    }
  }
  // Queued jobs are not cleared: they start, see the stop request and return at once, so
  // every future finishes and no watcher waits forever.
  pool_.waitForDone();
}

void JobManager::waitForIdle() { pool_.waitForDone(); }

}  // namespace recto::ui
