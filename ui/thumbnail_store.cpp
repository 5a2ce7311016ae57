#include "thumbnail_store.h"

#include <system_error>

#include "qt_text.h"
#include "recto/core/log.h"

namespace recto::ui {

namespace fs = std::filesystem;

fs::path thumbnailCachePath(const fs::path& bookRoot, const std::string& sha256) {
  return bookRoot / "derived" / "thumbnails" / (sha256 + ".png");
}

QImage toQImage(const capture::RgbImage& image) {
  QImage out(image.width, image.height, QImage::Format_RGB888);
  const std::size_t rowBytes = std::size_t(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    std::copy_n(image.pixels.data() + rowBytes * std::size_t(y), rowBytes, out.scanLine(y));
  }
  return out;
}

LoadedImage loadThumbnail(const fs::path& bookRoot, const db::ImageRecord& image) {
  const fs::path cached = thumbnailCachePath(bookRoot, image.sha256);
  std::error_code ec;
  if (fs::exists(cached, ec)) {
    QImage png(qs(cached));
    if (!png.isNull()) return {png, {}};
    // An unreadable cache file is regenerated below.
  }
  auto thumb = capture::readThumbnail(bookRoot / image.path, kThumbnailEdge);
  if (!thumb) return {QImage(), qs(thumb.error().message)};
  fs::create_directories(cached.parent_path(), ec);
  if (auto written = capture::writeRgbImage(cached, *thumb); !written) {
    // The thumbnail is still shown; only the cache is missing.
    recto::log::warning("ui", "cannot cache thumbnail: " + written.error().message);
  }
  return {toQImage(*thumb), {}};
}

LoadedImage loadPreview(const fs::path& path, int maxEdge) {
  auto preview = capture::readThumbnail(path, maxEdge);
  if (!preview) return {QImage(), qs(preview.error().message)};
  return {toQImage(*preview), {}};
}

}  // namespace recto::ui
