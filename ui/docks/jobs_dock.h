#pragma once
/// The Jobs dock: one row per side job (side, kind, progress bar, current step, elapsed time,
/// Cancel), ended rows marked done / failed / cancelled until "Clear finished" removes them.
#include <QDockWidget>
#include <QHash>
#include <QPointer>

class QProgressBar;
class QPushButton;
class QTimer;
class QTreeWidget;
class QTreeWidgetItem;

namespace recto::ui {

class SideJob;
class SideJobsController;

class JobsDock : public QDockWidget {
  Q_OBJECT
 public:
  enum Column {
    SideColumn,
    KindColumn,
    StatusColumn,
    ProgressColumn,
    StepColumn,
    ElapsedColumn,
    CancelColumn,
    ColumnCount
  };

  explicit JobsDock(QWidget* parent = nullptr);

  /// Shows `controller`'s jobs (nullptr: none) and follows it.
  void setController(SideJobsController* controller);
  [[nodiscard]] QTreeWidget* tree() const { return tree_; }
  [[nodiscard]] QPushButton* clearButton() const { return clear_; }
  [[nodiscard]] int rowCount() const;
  /// The row of `job`, or -1.
  [[nodiscard]] int rowOf(const SideJob* job) const;
  /// Text of a cell, e.g. statusText(row) is "running", "done", "failed" or "cancelled".
  [[nodiscard]] QString text(int row, Column column) const;
  [[nodiscard]] QProgressBar* progressBar(int row) const;
  [[nodiscard]] QPushButton* cancelButton(int row) const;

 private:
  void rebuild();
  void addRow(SideJob* job);
  void updateRow(SideJob* job);
  void updateElapsed();

  QTreeWidget* tree_;
  QPushButton* clear_;
  QTimer* ticker_;
  QPointer<SideJobsController> controller_;
  QHash<const SideJob*, QTreeWidgetItem*> rows_;
};

}  // namespace recto::ui
