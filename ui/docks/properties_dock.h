#pragma once
/// The Properties dock: a folio's label, group, position and damage assessment (planar
/// distortion, shrinking, tears, calcite, ink loss 0–3, gelatinisation G0–G3, notes). Each
/// change is pushed as an EditFolioCommand, so it is undoable and saved at once.
#include <QDockWidget>
#include <QPointer>

#include <optional>

#include "recto/db/records.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QSpinBox;
class QTimer;

namespace recto::ui {

class BookSession;

class PropertiesDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit PropertiesDock(QWidget* parent = nullptr);
  void setSession(BookSession* session);
  [[nodiscard]] std::optional<db::RowId> folioId() const { return folioId_; }

 public slots:
  /// Shows folio `folioId` (0: none).
  void setFolio(qint64 folioId);
  /// Pushes the fields' state as an edit of the shown folio, when it differs from the db.
  void commit();

 private:
  void load();
  [[nodiscard]] QComboBox* gradeBox(const char* name, bool gelatinisation);
  void setEditable(bool editable);

  QPointer<BookSession> session_;
  std::optional<db::RowId> folioId_;
  QLabel* title_;
  QLabel* sides_;
  QLineEdit* label_;
  QLineEdit* group_;
  QSpinBox* position_;
  QComboBox* planarDistortion_;
  QComboBox* shrinking_;
  QComboBox* tears_;
  QComboBox* calcite_;
  QComboBox* inkLoss_;
  QComboBox* gelatinisation_;
  QPlainTextEdit* notes_;
  QTimer* notesTimer_;
  bool loading_ = false;
};

}  // namespace recto::ui
