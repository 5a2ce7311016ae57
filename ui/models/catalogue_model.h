#pragma once
/// The book as a tree for the Catalogue dock: book → group → folio → side, with a status
/// icon and image count per side. Fed by the catalogue's change notifications; accepts image
/// files dropped onto a side (emitted as importRequested).
#include <QAbstractItemModel>
#include <QPointer>
#include <QStringList>

#include <memory>
#include <vector>

#include "recto/db/records.h"

namespace recto::ui {

class BookSession;

class CatalogueModel : public QAbstractItemModel {
  Q_OBJECT
 public:
  enum class NodeKind { Book, Group, Folio, Side };
  enum Role {
    KindRole = Qt::UserRole + 1,  ///< NodeKind as int
    RowIdRole,                    ///< folio or side id (qlonglong), 0 for book and groups
    StatusRole,                   ///< SideStatus as int (sides)
    ImageCountRole,               ///< masters recorded (sides)
    KeyRole,                      ///< stable key across reloads ("s:12", "f:3", "g:Weavers")
  };
  enum Column { NameColumn, StatusColumn, ImagesColumn, ColumnCount };

  explicit CatalogueModel(QObject* parent = nullptr);
  ~CatalogueModel() override;

  /// Shows `session`'s book (nullptr: empty) and follows its changes.
  void setSession(BookSession* session);
  /// Rereads the catalogue now. Rows keep their identity when only values changed.
  void reload();

  [[nodiscard]] QModelIndex indexOfSide(db::RowId sideId, int column = NameColumn) const;
  [[nodiscard]] QModelIndex indexOfFolio(db::RowId folioId, int column = NameColumn) const;
  [[nodiscard]] static NodeKind kindOf(const QModelIndex& index);

  QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

  QStringList mimeTypes() const override;
  Qt::DropActions supportedDropActions() const override;
  bool canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                       const QModelIndex& parent) const override;
  bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                    const QModelIndex& parent) override;

 signals:
  /// Image files were dropped onto side `sideId`.
  void importRequested(qint64 sideId, const QStringList& files);
  /// A reload finished (after reset or in-place update).
  void refreshed();

 private:
  struct Node;
  void onChange(const db::Change& change);
  void scheduleReload();
  [[nodiscard]] std::unique_ptr<Node> readTree();
  [[nodiscard]] Node* nodeOf(const QModelIndex& index) const;
  [[nodiscard]] QModelIndex indexOfNode(const Node* node, int column) const;
  [[nodiscard]] const Node* findNode(const QString& key) const;
  static QStringList droppedImageFiles(const QMimeData* data);

  QPointer<BookSession> session_;
  std::unique_ptr<Node> root_;  // invisible root; its one child is the book
  bool reloadPending_ = false;
};

}  // namespace recto::ui
