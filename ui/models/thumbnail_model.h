#pragma once
/// The masters of one side as a list with thumbnails, for the side view's grid. Thumbnails
/// load in the background through the JobManager and appear as they arrive; the model never
/// blocks the GUI thread on image decoding.
#include <QAbstractListModel>
#include <QHash>
#include <QPixmap>

#include <filesystem>
#include <memory>
#include <vector>

#include "recto/core/job_context.h"
#include "recto/db/records.h"

namespace recto::ui {

class JobManager;

class ThumbnailModel : public QAbstractListModel {
  Q_OBJECT
 public:
  enum Role { ImageIdRole = Qt::UserRole + 1, Sha256Role, LoadedRole };

  ThumbnailModel(JobManager& jobs, std::filesystem::path bookRoot, QObject* parent = nullptr);
  /// Asks its pending loads to stop (the JobManager waits for them).
  ~ThumbnailModel() override;

  /// Shows `images`; thumbnails already loaded (same SHA-256) are kept.
  void setImages(std::vector<db::ImageRecord> images);
  [[nodiscard]] const db::ImageRecord& image(int row) const { return images_.at(std::size_t(row)); }
  [[nodiscard]] int pendingCount() const { return pending_; }
  /// Thumbnails that failed to load, with the reason (by SHA-256).
  [[nodiscard]] const QHash<QString, QString>& failures() const { return failures_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

 signals:
  /// Every requested thumbnail has loaded (or failed).
  void thumbnailsReady();

 private:
  void request(const db::ImageRecord& image);
  void finished(const QString& sha256, const QImage& image, const QString& error);
  [[nodiscard]] QPixmap placeholder() const;

  JobManager& jobs_;
  std::filesystem::path bookRoot_;
  std::shared_ptr<StopToken> stop_;
  std::vector<db::ImageRecord> images_;
  QHash<QString, QPixmap> thumbnails_;  // by SHA-256
  QHash<QString, QString> failures_;
  QHash<QString, bool> requested_;
  int pending_ = 0;
};

}  // namespace recto::ui
