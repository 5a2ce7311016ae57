#include "docks/jobs_dock.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "side_jobs_controller.h"

namespace recto::ui {
namespace {

/// "0:07", "12:45", "1:02:09".
QString formatElapsed(qint64 ms) {
  const qint64 s = ms / 1000;
  if (s < 3600) return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
  return QStringLiteral("%1:%2:%3")
      .arg(s / 3600)
      .arg((s / 60) % 60, 2, 10, QLatin1Char('0'))
      .arg(s % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

JobsDock::JobsDock(QWidget* parent)
    : QDockWidget(tr("Jobs"), parent),
      tree_(new QTreeWidget),
      clear_(new QPushButton(tr("Clear finished"))),
      ticker_(new QTimer(this)) {
  setObjectName(QStringLiteral("JobsDock"));
  tree_->setObjectName(QStringLiteral("jobsTree"));
  tree_->setColumnCount(ColumnCount);
  tree_->setHeaderLabels({tr("Side"), tr("Job"), tr("Status"), tr("Progress"), tr("Step"), tr("Elapsed"), QString()});
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->setSelectionMode(QAbstractItemView::NoSelection);
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(StepColumn, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(ProgressColumn, QHeaderView::Fixed);
  tree_->header()->resizeSection(ProgressColumn, 140);
  for (Column c : {SideColumn, KindColumn, StatusColumn, ElapsedColumn, CancelColumn}) {
    tree_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  }
  clear_->setObjectName(QStringLiteral("clearFinishedJobs"));
  clear_->setEnabled(false);

  auto* bar = new QHBoxLayout;
  bar->addStretch(1);
  bar->addWidget(clear_);
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  layout->addWidget(tree_);
  layout->addLayout(bar);
  setWidget(body);

  ticker_->setInterval(1000);
  connect(ticker_, &QTimer::timeout, this, &JobsDock::updateElapsed);
  connect(clear_, &QPushButton::clicked, this, [this] {
    if (controller_) controller_->clearFinished();
  });
}

void JobsDock::setController(SideJobsController* controller) {
  if (controller_) disconnect(controller_, nullptr, this, nullptr);
  controller_ = controller;
  if (controller_) {
    connect(controller_, &SideJobsController::jobStarted, this, &JobsDock::addRow);
    connect(controller_, &SideJobsController::finishedCleared, this, &JobsDock::rebuild);
  }
  rebuild();
}

void JobsDock::rebuild() {
  tree_->clear();
  rows_.clear();
  if (controller_) {
    for (SideJob* job : controller_->jobs()) addRow(job);
  }
  updateElapsed();
}

void JobsDock::addRow(SideJob* job) {
  auto* item = new QTreeWidgetItem(tree_);
  item->setText(SideColumn, job->sideLabel());
  item->setText(KindColumn, sideJobKindName(job->kind()));
  rows_.insert(job, item);
  auto* progress = new QProgressBar;
  progress->setRange(0, 1000);
  progress->setTextVisible(true);
  progress->setMaximumHeight(tree_->fontMetrics().height() + 4);
  tree_->setItemWidget(item, ProgressColumn, progress);
  auto* cancel = new QPushButton(tr("Cancel"));
  cancel->setObjectName(QStringLiteral("cancelJob"));
  cancel->setToolTip(tr("Stop this job at its next check"));
  tree_->setItemWidget(item, CancelColumn, cancel);
  connect(cancel, &QPushButton::clicked, job, &SideJob::cancel);
  connect(cancel, &QPushButton::clicked, this, [this, job] { updateRow(job); });
  connect(job, &SideJob::progressChanged, this, [this, job] { updateRow(job); });
  connect(job, &SideJob::finished, this, [this, job] {
    updateRow(job);
    updateElapsed();
  });
  connect(job, &QObject::destroyed, this, [this, job] { rows_.remove(job); });
  updateRow(job);
  if (!ticker_->isActive()) ticker_->start();
}

void JobsDock::updateRow(SideJob* job) {
  QTreeWidgetItem* item = rows_.value(job);
  if (!item) return;
  const bool running = job->isRunning();
  QString status = sideJobStateName(job->state());
  if (running && job->cancelRequested()) status = tr("cancelling…");
  item->setText(StatusColumn, status);
  item->setText(StepColumn, running || job->message().isEmpty() ? job->stage() : job->message());
  item->setToolTip(StepColumn, item->text(StepColumn));
  item->setText(ElapsedColumn, formatElapsed(job->elapsedMs()));
  QColor colour;
  if (job->state() == SideJobState::Failed)
    colour = QColor(0xb0, 0x00, 0x20);
  else if (job->state() == SideJobState::Done)
    colour = QColor(0x2e, 0x7d, 0x32);
  item->setForeground(StatusColumn, colour.isValid() ? QBrush(colour) : QBrush());
  if (auto* progress = qobject_cast<QProgressBar*>(tree_->itemWidget(item, ProgressColumn))) {
    progress->setValue(int(job->fraction() * 1000.0));
    progress->setFormat(running ? QStringLiteral("%p%") : status);
  }
  if (auto* cancel = qobject_cast<QPushButton*>(tree_->itemWidget(item, CancelColumn))) {
    cancel->setEnabled(running && !job->cancelRequested());
  }
}

void JobsDock::updateElapsed() {
  bool anyRunning = false, anyEnded = false;
  for (auto it = rows_.begin(); it != rows_.end(); ++it) {
    auto* job = const_cast<SideJob*>(it.key());
    if (job->isRunning()) {
      anyRunning = true;
      it.value()->setText(ElapsedColumn, formatElapsed(job->elapsedMs()));
    } else {
      anyEnded = true;
    }
  }
  clear_->setEnabled(anyEnded);
  if (!anyRunning) ticker_->stop();
}

int JobsDock::rowCount() const {
  return tree_->topLevelItemCount();
}

int JobsDock::rowOf(const SideJob* job) const {
  QTreeWidgetItem* item = rows_.value(job);
  return item ? tree_->indexOfTopLevelItem(item) : -1;
}

QString JobsDock::text(int row, Column column) const {
  const QTreeWidgetItem* item = tree_->topLevelItem(row);
  return item ? item->text(column) : QString();
}

QProgressBar* JobsDock::progressBar(int row) const {
  QTreeWidgetItem* item = tree_->topLevelItem(row);
  return item ? qobject_cast<QProgressBar*>(tree_->itemWidget(item, ProgressColumn)) : nullptr;
}

QPushButton* JobsDock::cancelButton(int row) const {
  QTreeWidgetItem* item = tree_->topLevelItem(row);
  return item ? qobject_cast<QPushButton*>(tree_->itemWidget(item, CancelColumn)) : nullptr;
}

}  // namespace recto::ui
