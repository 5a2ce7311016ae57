#pragma once
/// The view of one folio side in the MDI area: its masters as a thumbnail grid and a large
/// preview of the selected photograph with its EXIF, size, role and SHA-256. Accepts image
/// files dropped onto it (emitted as importRequested).
#include <QFutureWatcher>
#include <QPixmap>
#include <QPointer>
#include <QWidget>

#include <memory>

#include "recto/core/job_context.h"
#include "recto/db/records.h"
#include "thumbnail_store.h"

class QFormLayout;
class QLabel;
class QListView;

namespace recto::ui {

class BookSession;
class ThumbnailModel;

class SideView : public QWidget {
  Q_OBJECT
 public:
  SideView(BookSession& session, db::RowId sideId, QWidget* parent = nullptr);
  ~SideView() override;

  [[nodiscard]] db::RowId sideId() const { return sideId_; }
  [[nodiscard]] ThumbnailModel* thumbnailModel() const { return model_; }
  [[nodiscard]] QListView* thumbnailView() const { return grid_; }
  /// The SHA-256 of the image the preview shows ("" when none).
  [[nodiscard]] const QString& previewSha256() const { return previewSha_; }
  /// Text of a metadata field by its name ("camera", "lens", "iso", "sha256", ...), as shown
  /// but without line breaks.
  [[nodiscard]] QString field(const QString& name) const;

 public slots:
  /// Selects the image in `row` and loads its preview.
  void selectImage(int row);
  /// Rereads the side's images from the catalogue.
  void reload();

 signals:
  void importRequested(qint64 sideId, const QStringList& files);
  /// The preview of the selected image is on screen.
  void previewShown();

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void showImage(const QModelIndex& current);
  void showPreview();
  void setField(const QString& name, const QString& value);
  void updateTitle();

  BookSession& session_;
  db::RowId sideId_;
  ThumbnailModel* model_;
  QListView* grid_;
  QLabel* preview_;
  QLabel* caption_;
  QFormLayout* form_;
  QHash<QString, QLabel*> fields_;
  QPixmap previewPixmap_;
  QString previewSha_;
  QString wantedSha_;
  std::shared_ptr<StopToken> stop_;
  std::unique_ptr<QFutureWatcher<LoadedImage>> previewWatcher_;
};

}  // namespace recto::ui
