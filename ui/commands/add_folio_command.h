#pragma once
/// Undo command: add a folio (with its recto and verso) to the catalogue. Undo removes it
/// again, which the catalogue refuses once images were imported into it (masters are never
/// deleted by an edit); the command then stays on the stack and the error is shown.
#include <QCoreApplication>
#include <QString>
#include <QUndoCommand>

#include <optional>

#include "recto/db/records.h"

namespace recto::ui {

class BookSession;

class AddFolioCommand : public QUndoCommand {
  Q_DECLARE_TR_FUNCTIONS(AddFolioCommand)
 public:
  AddFolioCommand(BookSession& session, QString label, QString group);
  void redo() override;
  void undo() override;
  /// The folio redo() added, if it succeeded.
  [[nodiscard]] const std::optional<db::Folio>& folio() const { return folio_; }

 private:
  BookSession& session_;
  QString label_;
  QString group_;
  std::optional<db::Folio> folio_;
};

}  // namespace recto::ui
