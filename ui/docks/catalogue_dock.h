#pragma once
/// The Catalogue dock: the book's tree (book → group → folio → side) with a filter box,
/// a context menu (add folio, import images, open side, the side jobs) and drops of image
/// files on sides.
#include <QDockWidget>
#include <QSet>

#include <optional>

#include "recto/db/records.h"

class QAction;
class QLineEdit;
class QSortFilterProxyModel;
class QTreeView;

namespace recto::ui {

class BookSession;
class CatalogueModel;

class CatalogueDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit CatalogueDock(QWidget* parent = nullptr);

  void setSession(BookSession* session);
  /// Actions on the current side (Reconstruct, Assess Quality, Restore) that the context menu
  /// of a side offers; right-clicking a side makes it current first, so they apply to it.
  void setSideActions(const QList<QAction*>& actions) { sideActions_ = actions; }
  [[nodiscard]] CatalogueModel* model() const { return model_; }
  [[nodiscard]] QSortFilterProxyModel* proxy() const { return proxy_; }
  [[nodiscard]] QTreeView* view() const { return view_; }
  [[nodiscard]] QLineEdit* filterEdit() const { return filter_; }

  /// The selected side, if a side is selected.
  [[nodiscard]] std::optional<db::RowId> currentSide() const;
  /// The selected folio, or the folio of the selected side.
  [[nodiscard]] std::optional<db::RowId> currentFolio() const;
  /// The group of the selection (to put a new folio next to it).
  [[nodiscard]] QString currentGroup() const;

 public slots:
  void selectSide(qint64 sideId);
  void selectFolio(qint64 folioId);
  void refresh();

 signals:
  /// The selection moved; an id is 0 when no folio / side is selected.
  void selectionChanged(qint64 folioId, qint64 sideId);
  /// A side was double-clicked (or "Open side" chosen).
  void sideActivated(qint64 sideId);
  void addFolioRequested(const QString& group);
  /// Import into `sideId`; `files` empty means "ask the user which".
  void importRequested(qint64 sideId, const QStringList& files);

 private:
  void showContextMenu(const QPoint& pos);
  void onCurrentChanged();
  void rememberExpansion();
  void restoreExpansion();
  void select(const QModelIndex& sourceIndex);

  CatalogueModel* model_;
  QSortFilterProxyModel* proxy_;
  QTreeView* view_;
  QLineEdit* filter_;
  QList<QAction*> sideActions_;
  QSet<QString> expanded_;
  QSet<QString> seen_;
  QString currentKey_;
  bool firstFill_ = true;
};

}  // namespace recto::ui
