#include "commands/edit_folio_command.h"

#include "book_session.h"
#include "qt_text.h"
#include "recto/core/check.h"

namespace recto::ui {

EditFolioCommand::EditFolioCommand(BookSession& session, db::Folio before, db::Folio after)
    : session_(session), before_(std::move(before)), after_(std::move(after)) {
  RECTO_CHECK(before_.id == after_.id, "EditFolioCommand needs two states of one folio");
  setText(tr("Edit folio %1").arg(qs(before_.label)));
}

void EditFolioCommand::apply(const db::Folio& folio) {
  if (auto status = session_.catalogue().updateFolio(folio); !status) {
    session_.reportError(tr("Cannot change folio %1").arg(qs(before_.label)), status.error());
    // A rejected first edit leaves nothing to undo.
    if (firstRedo_) setObsolete(true);
  }
}

void EditFolioCommand::redo() {
  apply(after_);
  firstRedo_ = false;
}

void EditFolioCommand::undo() { apply(before_); }

bool EditFolioCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = dynamic_cast<const EditFolioCommand*>(other);
  if (edit == nullptr || edit->after_.id != after_.id || edit->isObsolete()) return false;
  after_ = edit->after_;
  // Edits that add up to nothing leave no undo step.
  if (after_ == before_) setObsolete(true);
  return true;
}

}  // namespace recto::ui
