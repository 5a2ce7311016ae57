#pragma once
/// The Paradata dock: the event log of the selected folio or side (type, time, agent,
/// outcome, message), filterable by text.
#include <QDockWidget>

class QLabel;
class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace recto::ui {

class BookSession;
class ParadataModel;

class ParadataDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ParadataDock(QWidget* parent = nullptr);
  void setSession(BookSession* session);
  [[nodiscard]] ParadataModel* model() const { return model_; }
  [[nodiscard]] QSortFilterProxyModel* proxy() const { return proxy_; }

 public slots:
  /// Shows the events of `sideId` (when not 0), else of `folioId` (when not 0), else the book's.
  void setScope(qint64 folioId, qint64 sideId, const QString& label);

 private:
  ParadataModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* view_;
  QLineEdit* filter_;
  QLabel* scope_;
};

}  // namespace recto::ui
