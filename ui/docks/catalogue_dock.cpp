#include "docks/catalogue_dock.h"

#include <QAction>
#include <QHeaderView>
#include <QLineEdit>
#include <QMenu>
#include <QSortFilterProxyModel>
#include <QTreeView>
#include <QVBoxLayout>

#include <functional>

#include "models/catalogue_model.h"

namespace recto::ui {

CatalogueDock::CatalogueDock(QWidget* parent)
    : QDockWidget(tr("Catalogue"), parent),
      model_(new CatalogueModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      view_(new QTreeView),
      filter_(new QLineEdit) {
  setObjectName(QStringLiteral("CatalogueDock"));
  proxy_->setSourceModel(model_);
  proxy_->setRecursiveFilteringEnabled(true);
  proxy_->setAutoAcceptChildRows(true);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  proxy_->setFilterKeyColumn(CatalogueModel::NameColumn);

  filter_->setPlaceholderText(tr("Filter folios and sides…"));
  filter_->setClearButtonEnabled(true);
  filter_->setObjectName(QStringLiteral("catalogueFilter"));
  connect(filter_, &QLineEdit::textChanged, this, [this](const QString& text) {
    // Filtering drops and re-adds rows, which come back collapsed: keep the unfiltered tree's
    // expansion and return to it when the filter is cleared.
    const bool wasFiltered = !proxy_->filterRegularExpression().pattern().isEmpty();
    if (!wasFiltered && !text.isEmpty()) rememberExpansion();
    proxy_->setFilterFixedString(text);
    if (!text.isEmpty()) view_->expandAll();
    else if (wasFiltered) restoreExpansion();
  });

  view_->setModel(proxy_);
  view_->setObjectName(QStringLiteral("catalogueTree"));
  view_->setUniformRowHeights(true);
  view_->setIndentation(14);
  view_->setAlternatingRowColors(true);
  view_->setContextMenuPolicy(Qt::CustomContextMenu);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->setDragDropMode(QAbstractItemView::DropOnly);
  view_->setDropIndicatorShown(true);
  view_->setAcceptDrops(true);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->header()->setStretchLastSection(false);
  view_->header()->setSectionResizeMode(CatalogueModel::NameColumn, QHeaderView::Stretch);
  view_->header()->setSectionResizeMode(CatalogueModel::StatusColumn, QHeaderView::Interactive);
  view_->header()->setSectionResizeMode(CatalogueModel::ImagesColumn, QHeaderView::Fixed);
  view_->header()->resizeSection(CatalogueModel::StatusColumn, view_->fontMetrics().horizontalAdvance(QStringLiteral("images captured")) + 16);
  view_->header()->resizeSection(CatalogueModel::ImagesColumn, view_->fontMetrics().horizontalAdvance(QStringLiteral("Images")) + 16);

  connect(view_, &QTreeView::customContextMenuRequested, this, &CatalogueDock::showContextMenu);
  connect(view_, &QTreeView::activated, this, [this](const QModelIndex& index) {
    const QModelIndex source = proxy_->mapToSource(index);
    if (CatalogueModel::kindOf(source) == CatalogueModel::NodeKind::Side) {
      emit sideActivated(source.data(CatalogueModel::RowIdRole).toLongLong());
    }
  });
  connect(view_->selectionModel(), &QItemSelectionModel::currentChanged, this, &CatalogueDock::onCurrentChanged);
  connect(model_, &CatalogueModel::modelAboutToBeReset, this, &CatalogueDock::rememberExpansion);
  connect(model_, &CatalogueModel::modelReset, this, &CatalogueDock::restoreExpansion);
  connect(model_, &CatalogueModel::importRequested, this, &CatalogueDock::importRequested);

  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  layout->addWidget(filter_);
  layout->addWidget(view_);
  setWidget(body);
}

void CatalogueDock::setSession(BookSession* session) {
  firstFill_ = true;
  expanded_.clear();
  currentKey_.clear();
  model_->setSession(session);
}

void CatalogueDock::refresh() { model_->reload(); }

void CatalogueDock::rememberExpansion() {
  expanded_.clear();
  seen_.clear();
  std::function<void(const QModelIndex&)> walk = [&](const QModelIndex& parent) {
    for (int row = 0; row < proxy_->rowCount(parent); ++row) {
      const QModelIndex index = proxy_->index(row, 0, parent);
      seen_.insert(index.data(CatalogueModel::KeyRole).toString());
      if (view_->isExpanded(index)) expanded_.insert(index.data(CatalogueModel::KeyRole).toString());
      walk(index);
    }
  };
  walk({});
  currentKey_ = view_->currentIndex().data(CatalogueModel::KeyRole).toString();
}

void CatalogueDock::restoreExpansion() {
  QModelIndex current;
  std::function<void(const QModelIndex&)> walk = [&](const QModelIndex& parent) {
    for (int row = 0; row < proxy_->rowCount(parent); ++row) {
      const QModelIndex index = proxy_->index(row, 0, parent);
      const QString key = index.data(CatalogueModel::KeyRole).toString();
      // New rows (and everything on the first fill) open, so an added folio is visible.
      const bool known = !firstFill_ && expanded_.contains(key);
      const bool isNew = !firstFill_ && !seen_.contains(key) &&
                         CatalogueModel::kindOf(proxy_->mapToSource(index)) != CatalogueModel::NodeKind::Side;
      if (firstFill_ || known || isNew) view_->expand(index);
      if (key == currentKey_) current = index;
      walk(index);
    }
  };
  walk({});
  firstFill_ = false;
  if (current.isValid()) view_->setCurrentIndex(current);
}

void CatalogueDock::select(const QModelIndex& sourceIndex) {
  const QModelIndex index = proxy_->mapFromSource(sourceIndex);
  if (!index.isValid()) return;
  view_->scrollTo(index);
  view_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void CatalogueDock::selectSide(qint64 sideId) { select(model_->indexOfSide(sideId)); }

void CatalogueDock::selectFolio(qint64 folioId) { select(model_->indexOfFolio(folioId)); }

std::optional<db::RowId> CatalogueDock::currentSide() const {
  const QModelIndex source = proxy_->mapToSource(view_->currentIndex());
  if (!source.isValid() || CatalogueModel::kindOf(source) != CatalogueModel::NodeKind::Side) return std::nullopt;
  return source.data(CatalogueModel::RowIdRole).toLongLong();
}

std::optional<db::RowId> CatalogueDock::currentFolio() const {
  QModelIndex source = proxy_->mapToSource(view_->currentIndex());
  if (!source.isValid()) return std::nullopt;
  if (CatalogueModel::kindOf(source) == CatalogueModel::NodeKind::Side) source = source.parent();
  if (CatalogueModel::kindOf(source) != CatalogueModel::NodeKind::Folio) return std::nullopt;
  return source.data(CatalogueModel::RowIdRole).toLongLong();
}

QString CatalogueDock::currentGroup() const {
  QModelIndex source = proxy_->mapToSource(view_->currentIndex()).siblingAtColumn(0);
  while (source.isValid() && CatalogueModel::kindOf(source) != CatalogueModel::NodeKind::Group) source = source.parent();
  if (!source.isValid()) return {};
  return source.data(CatalogueModel::KeyRole).toString().mid(2);  // "g:NAME"
}

void CatalogueDock::onCurrentChanged() {
  const std::optional<db::RowId> side = currentSide();
  const std::optional<db::RowId> folio = currentFolio();
  emit selectionChanged(folio.value_or(0), side.value_or(0));
}

void CatalogueDock::showContextMenu(const QPoint& pos) {
  const QModelIndex source = proxy_->mapToSource(view_->indexAt(pos));
  QMenu menu(this);
  const QString group = currentGroup();
  menu.addAction(tr("Add folio…"), this, [this, group] { emit addFolioRequested(group); });
  if (source.isValid() && CatalogueModel::kindOf(source) == CatalogueModel::NodeKind::Side) {
    const qint64 sideId = source.data(CatalogueModel::RowIdRole).toLongLong();
    menu.addSeparator();
    menu.addAction(tr("Open side"), this, [this, sideId] { emit sideActivated(sideId); });
    menu.addAction(tr("Import images…"), this, [this, sideId] { emit importRequested(sideId, {}); });
    if (!sideActions_.isEmpty()) {
      // The side actions work on the current side and update their enabled state when it
      // changes: make the clicked side current before the menu shows them.
      select(source.siblingAtColumn(0));
      menu.addSeparator();
      menu.addActions(sideActions_);
    }
  }
  menu.addSeparator();
  menu.addAction(tr("Expand all"), view_, &QTreeView::expandAll);
  menu.addAction(tr("Collapse all"), view_, &QTreeView::collapseAll);
  menu.exec(view_->viewport()->mapToGlobal(pos));
}

}  // namespace recto::ui
