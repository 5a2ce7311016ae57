#include "models/paradata_model.h"

#include <QBrush>
#include <QDateTime>

#include "book_session.h"
#include "models/status_icons.h"
#include "qt_text.h"

namespace recto::ui {

ParadataModel::ParadataModel(QObject* parent) : QAbstractTableModel(parent) {}

void ParadataModel::setSession(BookSession* session) {
  if (session_) disconnect(session_, nullptr, this, nullptr);
  session_ = session;
  folioId_.reset();
  sideId_.reset();
  if (session_) {
    connect(session_, &BookSession::changed, this, [this](const db::Change& change) {
      if (change.table != db::Change::Table::Event || reloadPending_) return;
      reloadPending_ = true;
      QMetaObject::invokeMethod(
          this,
          [this] {
            reloadPending_ = false;
            reload();
          },
          Qt::QueuedConnection);
    });
  }
  reload();
}

void ParadataModel::setScope(std::optional<db::RowId> folioId, std::optional<db::RowId> sideId) {
  if (folioId == folioId_ && sideId == sideId_) return;
  folioId_ = folioId;
  sideId_ = sideId;
  reload();
}

void ParadataModel::reload() {
  beginResetModel();
  events_.clear();
  if (session_) {
    db::EventFilter filter;
    if (sideId_) filter.sideId = sideId_;
    else if (folioId_) filter.folioId = folioId_;
    events_ = session_->catalogue().events(filter);
  }
  endResetModel();
  emit refreshed();
}

int ParadataModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : int(events_.size());
}

int ParadataModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant ParadataModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= int(events_.size())) return {};
  const db::Event& e = events_[std::size_t(index.row())];
  if (role == Qt::DisplayRole || role == Qt::ToolTipRole) {
    switch (index.column()) {
      case TypeColumn: return qs(e.type);
      case TimeColumn: {
        const QDateTime utc = QDateTime::fromString(qs(e.utc), Qt::ISODate);
        if (!utc.isValid()) return qs(e.utc);
        return QLocale().toString(utc.toLocalTime(), QLocale::ShortFormat);
      }
      case AgentColumn: return qs(e.agent);
      case OutcomeColumn: return outcomeName(e.outcome);
      case MessageColumn: return qs(e.message);
      default: return {};
    }
  }
  if (role == Qt::ForegroundRole && index.column() == OutcomeColumn) {
    if (e.outcome == db::Outcome::Failure) return QBrush(QColor(0xc8, 0x32, 0x2b));
    if (e.outcome == db::Outcome::Partial) return QBrush(QColor(0xb0, 0x70, 0x10));
  }
  return {};
}

QVariant ParadataModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case TypeColumn: return tr("Type");
    case TimeColumn: return tr("Time");
    case AgentColumn: return tr("Agent");
    case OutcomeColumn: return tr("Outcome");
    case MessageColumn: return tr("Message");
    default: return {};
  }
}

}  // namespace recto::ui
