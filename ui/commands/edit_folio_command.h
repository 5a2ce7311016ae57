#pragma once
/// Undo command: change a folio's label, group, position or damage assessment. Holds the
/// folio before and after; consecutive edits of the same folio merge into one undo step.
#include <QCoreApplication>
#include <QString>
#include <QUndoCommand>

#include "recto/db/records.h"

namespace recto::ui {

class BookSession;

class EditFolioCommand : public QUndoCommand {
  Q_DECLARE_TR_FUNCTIONS(EditFolioCommand)
 public:
  /// `before` must be the folio as stored now; `after` the same folio (same id) edited.
  EditFolioCommand(BookSession& session, db::Folio before, db::Folio after);
  void redo() override;
  void undo() override;
  [[nodiscard]] int id() const override { return 0x464f4c; }
  bool mergeWith(const QUndoCommand* other) override;

  [[nodiscard]] const db::Folio& before() const { return before_; }
  [[nodiscard]] const db::Folio& after() const { return after_; }

 private:
  void apply(const db::Folio& folio);
  BookSession& session_;
  db::Folio before_;
  db::Folio after_;
  bool firstRedo_ = true;
};

}  // namespace recto::ui
