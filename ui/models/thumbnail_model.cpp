#include "models/thumbnail_model.h"

#include <QFutureWatcher>
#include <QIcon>
#include <QLocale>
#include <QPainter>

#include "job_manager.h"
#include "models/status_icons.h"
#include "qt_text.h"
#include "thumbnail_store.h"

namespace recto::ui {

ThumbnailModel::ThumbnailModel(JobManager& jobs, std::filesystem::path bookRoot, QObject* parent)
    : QAbstractListModel(parent), jobs_(jobs), bookRoot_(std::move(bookRoot)), stop_(jobs.newToken()) {}

ThumbnailModel::~ThumbnailModel() { stop_->requestStop(); }

void ThumbnailModel::setImages(std::vector<db::ImageRecord> images) {
  beginResetModel();
  images_ = std::move(images);
  endResetModel();
  for (const db::ImageRecord& image : images_) request(image);
  if (pending_ == 0) emit thumbnailsReady();
}

void ThumbnailModel::request(const db::ImageRecord& image) {
  const QString sha = qs(image.sha256);
  if (requested_.contains(sha)) return;
  requested_.insert(sha, true);
  ++pending_;
  auto* watcher = new QFutureWatcher<LoadedImage>(this);
  connect(watcher, &QFutureWatcher<LoadedImage>::finished, this, [this, watcher, sha] {
    const LoadedImage loaded = watcher->future().isResultReadyAt(0) ? watcher->result() : LoadedImage{};
    watcher->deleteLater();
    finished(sha, loaded.image, loaded.error);
  });
  watcher->setFuture(jobs_.run(stop_, [root = bookRoot_, image](const StopToken& stop) {
    if (stop.stopRequested()) return LoadedImage{QImage(), QStringLiteral("cancelled")};
    return loadThumbnail(root, image);
  }));
}

void ThumbnailModel::finished(const QString& sha256, const QImage& image, const QString& error) {
  --pending_;
  if (image.isNull()) failures_.insert(sha256, error);
  else thumbnails_.insert(sha256, QPixmap::fromImage(image));
  for (std::size_t row = 0; row < images_.size(); ++row) {
    if (qs(images_[row].sha256) == sha256) {
      const QModelIndex changed = index(int(row));
      emit dataChanged(changed, changed, {Qt::DecorationRole, LoadedRole});
    }
  }
  if (pending_ == 0) emit thumbnailsReady();
}

QPixmap ThumbnailModel::placeholder() const {
  static QPixmap pixmap = [] {
    QPixmap p(kThumbnailEdge * 3 / 4, kThumbnailEdge / 2);
    p.fill(QColor(0xe4, 0xe0, 0xd8));
    QPainter painter(&p);
    painter.setPen(QColor(0xa0, 0x9a, 0x90));
    painter.drawText(p.rect(), Qt::AlignCenter, QStringLiteral("…"));
    return p;
  }();
  return pixmap;
}

int ThumbnailModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : int(images_.size());
}

QVariant ThumbnailModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= int(images_.size())) return {};
  const db::ImageRecord& image = images_[std::size_t(index.row())];
  const QString sha = qs(image.sha256);
  switch (role) {
    case Qt::DisplayRole: return qs(image.originalName.empty() ? image.path : image.originalName);
    case Qt::DecorationRole: {
      // A QIcon, not a QPixmap: the view scales icons to its iconSize, pixmaps it would not.
      auto it = thumbnails_.find(sha);
      return QIcon(it != thumbnails_.end() ? *it : placeholder());
    }
    case Qt::ToolTipRole: {
      QString tip = tr("%1\n%2 × %3 px, %4, %5")
                        .arg(qs(image.originalName))
                        .arg(image.width)
                        .arg(image.height)
                        .arg(QLocale().formattedDataSize(image.bytes), roleName(image.role));
      if (failures_.contains(sha)) tip += QLatin1Char('\n') + tr("No thumbnail: %1").arg(failures_.value(sha));
      return tip;
    }
    case ImageIdRole: return qlonglong(image.id);
    case Sha256Role: return sha;
    case LoadedRole: return thumbnails_.contains(sha);
    default: return {};
  }
}

}  // namespace recto::ui
