#pragma once
/// The Log dock: warnings and errors from every part of Recto (the logger facade's records),
/// so a failure the user dismissed can be read again.
#include <QDockWidget>

class QPlainTextEdit;

namespace recto::ui {

class LogDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit LogDock(QWidget* parent = nullptr);
  /// Removes its log sink.
  ~LogDock() override;
  [[nodiscard]] int lineCount() const { return lines_; }

 public slots:
  /// Adds a line, e.g. "Warning  db: ...".
  void append(int level, const QString& module, const QString& message);

 private:
  QPlainTextEdit* text_;
  int sink_ = 0;
  int lines_ = 0;
};

}  // namespace recto::ui
