#pragma once
/// Thumbnails and previews of master photographs, for the side view. Thumbnails are cached
/// as BOOK/derived/thumbnails/<sha256>.png, so a book opens fast the second time. Both
/// functions are safe to call on worker threads (they return QImage, never QPixmap).
#include <QImage>
#include <QString>

#include <filesystem>

#include "recto/capture/image_thumbnail.h"
#include "recto/db/records.h"

namespace recto::ui {

/// Longest edge of a cached thumbnail, pixels.
inline constexpr int kThumbnailEdge = 256;

/// What a background load returns: an image, or why there is none.
struct LoadedImage {
  QImage image;
  QString error;  ///< empty on success
};

/// Where the cached thumbnail of the master with hash `sha256` lives.
std::filesystem::path thumbnailCachePath(const std::filesystem::path& bookRoot, const std::string& sha256);

/// The cached thumbnail of `image`, generating (and caching) it from the master when absent.
LoadedImage loadThumbnail(const std::filesystem::path& bookRoot, const db::ImageRecord& image);

/// The master at `path` scaled to fit maxEdge × maxEdge pixels (not cached).
LoadedImage loadPreview(const std::filesystem::path& path, int maxEdge);

/// A deep copy of an 8-bit RGB image as QImage.
QImage toQImage(const capture::RgbImage& image);

}  // namespace recto::ui
