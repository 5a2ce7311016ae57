#include "models/catalogue_model.h"

#include <QFileInfo>
#include <QFont>
#include <QMimeData>
#include <QUrl>

#include <functional>
#include <map>

#include "book_session.h"
#include "models/status_icons.h"
#include "qt_text.h"
#include "recto/db/master_import.h"

namespace recto::ui {

struct CatalogueModel::Node {
  NodeKind kind = NodeKind::Book;
  db::RowId id = 0;
  QString name;
  QString key;
  QString toolTip;
  db::SideStatus status = db::SideStatus::New;
  int imageCount = 0;
  int folioCount = 0;  // book and groups
  bool blank = false;
  Node* parent = nullptr;
  int row = 0;
  std::vector<std::unique_ptr<Node>> children;

  Node* add(std::unique_ptr<Node> child) {
    child->parent = this;
    child->row = int(children.size());
    children.push_back(std::move(child));
    return children.back().get();
  }
};

namespace {

void collectKeys(const auto& node, QStringList& keys) {
  keys << node.key;
  for (const auto& child : node.children) collectKeys(*child, keys);
}

}  // namespace

CatalogueModel::CatalogueModel(QObject* parent)
    : QAbstractItemModel(parent), root_(std::make_unique<Node>()) {}

CatalogueModel::~CatalogueModel() = default;

void CatalogueModel::setSession(BookSession* session) {
  if (session_) disconnect(session_, nullptr, this, nullptr);
  session_ = session;
  if (session_) connect(session_, &BookSession::changed, this, &CatalogueModel::onChange);
  beginResetModel();
  root_ = readTree();
  endResetModel();
  emit refreshed();
}

void CatalogueModel::onChange(const db::Change& change) {
  using T = db::Change::Table;
  if (change.table == T::Event || change.table == T::CaptureSession) return;
  scheduleReload();
}

void CatalogueModel::scheduleReload() {
  // An import notifies once per image; coalesce a burst into one reread.
  if (reloadPending_) return;
  reloadPending_ = true;
  QMetaObject::invokeMethod(
      this,
      [this] {
        reloadPending_ = false;
        reload();
      },
      Qt::QueuedConnection);
}

std::unique_ptr<CatalogueModel::Node> CatalogueModel::readTree() {
  auto root = std::make_unique<Node>();
  if (!session_) return root;
  db::Catalogue& catalogue = session_->catalogue();
  auto bookNode = std::make_unique<Node>();
  bookNode->kind = NodeKind::Book;
  bookNode->name = session_->displayName();
  bookNode->key = QStringLiteral("b");
  const db::BookInfo info = catalogue.bookInfo();
  QStringList about;
  for (const QString& line : {qs(info.institution), qs(info.shelfmark), session_->rootPath()}) {
    if (!line.isEmpty()) about << line;
  }
  bookNode->toolTip = about.join(QLatin1Char('\n'));
  Node* book = root->add(std::move(bookNode));

  std::map<db::RowId, std::vector<db::Side>> sidesByFolio;
  for (db::Side& side : catalogue.sides()) sidesByFolio[side.folioId].push_back(std::move(side));

  std::map<QString, Node*> groups;
  for (const db::Folio& folio : catalogue.folios()) {
    const QString groupName = folio.group.empty() ? tr("(no group)") : qs(folio.group);
    Node*& group = groups[groupName];
    if (group == nullptr) {
      auto node = std::make_unique<Node>();
      node->kind = NodeKind::Group;
      node->name = groupName;
      node->key = QStringLiteral("g:") + qs(folio.group);
      group = book->add(std::move(node));
    }
    auto folioNode = std::make_unique<Node>();
    folioNode->kind = NodeKind::Folio;
    folioNode->id = folio.id;
    folioNode->name = qs(folio.label);
    folioNode->key = QStringLiteral("f:%1").arg(folio.id);
    Node* f = group->add(std::move(folioNode));
    int images = 0;
    for (const db::Side& side : sidesByFolio[folio.id]) {
      auto sideNode = std::make_unique<Node>();
      sideNode->kind = NodeKind::Side;
      sideNode->id = side.id;
      sideNode->name = qs(side.label());  // "A1r": the face is in the name already
      sideNode->key = QStringLiteral("s:%1").arg(side.id);
      sideNode->status = side.status;
      sideNode->imageCount = side.imageCount;
      sideNode->blank = side.blank;
      sideNode->toolTip = tr("%1: %2, %n image(s)", nullptr, side.imageCount)
                              .arg(qs(side.label()) + QLatin1Char(' ') + faceName(side.face), statusName(side.status));
      images += side.imageCount;
      f->add(std::move(sideNode));
    }
    f->imageCount = images;
  }
  for (auto& [name, group] : groups) {
    for (const auto& folio : group->children) group->imageCount += folio->imageCount;
    group->folioCount = int(group->children.size());
    book->imageCount += group->imageCount;
    book->folioCount += group->folioCount;
  }
  return root;
}

void CatalogueModel::reload() {
  std::unique_ptr<Node> fresh = readTree();
  QStringList oldKeys, newKeys;
  collectKeys(*root_, oldKeys);
  collectKeys(*fresh, newKeys);
  if (oldKeys != newKeys) {
    beginResetModel();
    root_ = std::move(fresh);
    endResetModel();
    emit refreshed();
    return;
  }
  // Same rows: copy the values and announce them, so views keep selection and expansion.
  std::function<void(Node&, Node&)> update = [&](Node& old, Node& now) {
    old.name = now.name;
    old.toolTip = now.toolTip;
    old.status = now.status;
    old.imageCount = now.imageCount;
    old.folioCount = now.folioCount;
    old.blank = now.blank;
    for (std::size_t i = 0; i < old.children.size(); ++i) update(*old.children[i], *now.children[i]);
    if (!old.children.empty() && old.parent != nullptr) {
      const QModelIndex parent = indexOfNode(&old, 0);
      emit dataChanged(index(0, 0, parent), index(int(old.children.size()) - 1, ColumnCount - 1, parent));
    }
  };
  update(*root_, *fresh);
  if (!root_->children.empty()) emit dataChanged(index(0, 0), index(0, ColumnCount - 1));
  emit refreshed();
}

CatalogueModel::Node* CatalogueModel::nodeOf(const QModelIndex& index) const {
  return index.isValid() ? static_cast<Node*>(index.internalPointer()) : root_.get();
}

QModelIndex CatalogueModel::indexOfNode(const Node* node, int column) const {
  if (node == nullptr || node->parent == nullptr) return {};
  return createIndex(node->row, column, const_cast<Node*>(node));
}

const CatalogueModel::Node* CatalogueModel::findNode(const QString& key) const {
  std::function<const Node*(const Node&)> find = [&](const Node& node) -> const Node* {
    if (node.key == key) return &node;
    for (const auto& child : node.children) {
      if (const Node* hit = find(*child)) return hit;
    }
    return nullptr;
  };
  return find(*root_);
}

QModelIndex CatalogueModel::indexOfSide(db::RowId sideId, int column) const {
  return indexOfNode(findNode(QStringLiteral("s:%1").arg(sideId)), column);
}

QModelIndex CatalogueModel::indexOfFolio(db::RowId folioId, int column) const {
  return indexOfNode(findNode(QStringLiteral("f:%1").arg(folioId)), column);
}

CatalogueModel::NodeKind CatalogueModel::kindOf(const QModelIndex& index) {
  return static_cast<NodeKind>(index.data(KindRole).toInt());
}

QModelIndex CatalogueModel::index(int row, int column, const QModelIndex& parent) const {
  const Node* node = nodeOf(parent);
  if (row < 0 || column < 0 || column >= ColumnCount || row >= int(node->children.size())) return {};
  return createIndex(row, column, node->children[std::size_t(row)].get());
}

QModelIndex CatalogueModel::parent(const QModelIndex& child) const {
  if (!child.isValid()) return {};
  return indexOfNode(nodeOf(child)->parent, 0);
}

int CatalogueModel::rowCount(const QModelIndex& parent) const {
  if (parent.column() > 0) return 0;
  return int(nodeOf(parent)->children.size());
}

int CatalogueModel::columnCount(const QModelIndex&) const { return ColumnCount; }

QVariant CatalogueModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const Node* node = nodeOf(index);
  const bool isSide = node->kind == NodeKind::Side;
  switch (role) {
    case Qt::DisplayRole:
      if (index.column() == NameColumn) return node->name;
      if (index.column() == StatusColumn) {
        if (isSide) return node->blank ? tr("blank") : statusName(node->status);
        if (node->kind == NodeKind::Folio) return QString();
        return tr("%n folio(s)", nullptr, node->folioCount);
      }
      if (index.column() == ImagesColumn) return node->imageCount;
      return {};
    case Qt::DecorationRole:
      if (index.column() != NameColumn) return {};
      if (isSide) return statusIcon(node->status);
      return {};
    case Qt::ToolTipRole: return node->toolTip.isEmpty() ? QVariant() : QVariant(node->toolTip);
    case Qt::TextAlignmentRole:
      if (index.column() == ImagesColumn) return int(Qt::AlignRight | Qt::AlignVCenter);
      return {};
    case Qt::FontRole:
      if (node->kind == NodeKind::Book || node->kind == NodeKind::Group) {
        QFont font;
        font.setBold(true);
        return font;
      }
      return {};
    case KindRole: return int(node->kind);
    case RowIdRole: return qlonglong(node->id);
    case StatusRole: return isSide ? QVariant(int(node->status)) : QVariant();
    case ImageCountRole: return node->imageCount;
    case KeyRole: return node->key;
    default: return {};
  }
}

QVariant CatalogueModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case NameColumn: return tr("Name");
    case StatusColumn: return tr("Status");
    case ImagesColumn: return tr("Images");
    default: return {};
  }
}

Qt::ItemFlags CatalogueModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (nodeOf(index)->kind == NodeKind::Side) f |= Qt::ItemIsDropEnabled;
  return f;
}

QStringList CatalogueModel::mimeTypes() const { return {QStringLiteral("text/uri-list")}; }

Qt::DropActions CatalogueModel::supportedDropActions() const { return Qt::CopyAction; }

QStringList CatalogueModel::droppedImageFiles(const QMimeData* data) {
  QStringList files;
  if (data == nullptr || !data->hasUrls()) return files;
  for (const QUrl& url : data->urls()) {
    if (!url.isLocalFile()) continue;
    const QString file = url.toLocalFile();
    if (QFileInfo(file).isDir() || capture::looksLikeImageFile(toPath(file))) files << file;
  }
  return files;
}

bool CatalogueModel::canDropMimeData(const QMimeData* data, Qt::DropAction, int, int,
                                     const QModelIndex& parent) const {
  return parent.isValid() && nodeOf(parent)->kind == NodeKind::Side && !droppedImageFiles(data).isEmpty();
}

bool CatalogueModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                                  const QModelIndex& parent) {
  if (!canDropMimeData(data, action, row, column, parent)) return false;
  emit importRequested(qint64(nodeOf(parent)->id), droppedImageFiles(data));
  // The files are copied by the import, not moved by the view.
  return false;
}

}  // namespace recto::ui
