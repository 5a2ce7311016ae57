#include "commands/add_folio_command.h"

#include "book_session.h"
#include "qt_text.h"

namespace recto::ui {

AddFolioCommand::AddFolioCommand(BookSession& session, QString label, QString group)
    : session_(session), label_(std::move(label)), group_(std::move(group)) {
  setText(tr("Add folio %1").arg(label_));
}

void AddFolioCommand::redo() {
  auto added = session_.catalogue().addFolio(ss(label_), ss(group_));
  if (!added) {
    session_.reportError(tr("Cannot add folio %1").arg(label_), added.error());
    setObsolete(true);  // nothing was done, so there is nothing to undo
  } else {
    folio_ = *added;
    db::Event event;
    event.type = "folio-add";
    event.folioId = folio_->id;
    event.message = "added folio " + folio_->label + (folio_->group.empty() ? "" : " to " + folio_->group);
    session_.catalogue().recordEvent(std::move(event));
  }
}

void AddFolioCommand::undo() {
  if (!folio_) return;
  db::Transaction tx(session_.catalogue().database());
  if (auto removed = session_.catalogue().removeFolio(folio_->id); !removed) {
    session_.reportError(tr("Cannot undo adding folio %1").arg(label_), removed.error());
    return;
  }
  db::Event event;
  event.type = "folio-remove";
  event.message = "removed folio " + folio_->label + " (undo of adding it)";
  session_.catalogue().recordEvent(std::move(event));
  tx.commit();
  folio_.reset();
}

}  // namespace recto::ui
