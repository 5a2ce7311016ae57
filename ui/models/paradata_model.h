#pragma once
/// The paradata (event log) of one folio or side, newest first, as a table:
/// type, time, agent, outcome, message. Follows the catalogue's Event notifications.
#include <QAbstractTableModel>
#include <QPointer>

#include <optional>
#include <vector>

#include "recto/db/records.h"

namespace recto::ui {

class BookSession;

class ParadataModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { TypeColumn, TimeColumn, AgentColumn, OutcomeColumn, MessageColumn, ColumnCount };

  explicit ParadataModel(QObject* parent = nullptr);

  void setSession(BookSession* session);
  /// Events of `sideId` when given, else of `folioId` and its sides, else of the whole book.
  void setScope(std::optional<db::RowId> folioId, std::optional<db::RowId> sideId);
  void reload();
  [[nodiscard]] const db::Event& event(int row) const { return events_.at(std::size_t(row)); }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 signals:
  void refreshed();

 private:
  QPointer<BookSession> session_;
  std::optional<db::RowId> folioId_;
  std::optional<db::RowId> sideId_;
  std::vector<db::Event> events_;
  bool reloadPending_ = false;
};

}  // namespace recto::ui
