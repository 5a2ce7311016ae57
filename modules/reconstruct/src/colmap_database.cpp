#include "recto/reconstruct/colmap_database.h"

#include <cstring>
#include <memory>
#include <set>

#include "recto/db/sqlite.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;
namespace {

// COLMAP numbers an image pair (i < j) as i · kMaxImages + j.
constexpr std::int64_t kMaxImages = 2147483647;

Result<std::unique_ptr<db::Database>> open(const fs::path& database) {
  std::error_code ec;
  if (!fs::is_regular_file(database, ec)) return Error{ErrorCode::NotFound, "no COLMAP database " + database.string()};
  try {
    return std::make_unique<db::Database>(database, /*create=*/false);
  } catch (const db::DbError& e) {
    return Error{ErrorCode::Corrupt, e.what()};
  }
}

}  // namespace

Result<std::map<std::string, int>> readColmapImageIds(const fs::path& database) {
  auto connection = open(database);
  if (!connection) return connection.error();
  try {
    std::map<std::string, int> ids;
    auto select = (*connection)->prepare("SELECT image_id, name FROM images");
    while (select.step()) ids[select.text(1)] = select.int32(0);
    return ids;
  } catch (const db::DbError& e) {
    return Error{ErrorCode::Corrupt, database.string() + " is not a COLMAP database: " + e.what()};
  }
}

Result<bool> colmapFocalLengthsFromExif(const fs::path& database) {
  auto connection = open(database);
  if (!connection) return connection.error();
  try {
    auto select = (*connection)->prepare("SELECT COUNT(*), COALESCE(SUM(prior_focal_length != 0), 0) FROM cameras");
    select.step();
    return select.int64(0) > 0 && select.int64(0) == select.int64(1);
  } catch (const db::DbError& e) {
    return Error{ErrorCode::Corrupt, database.string() + " is not a COLMAP database: " + e.what()};
  }
}

Result<int> setColmapFocalPriors(const fs::path& database, const std::map<std::string, double>& focalPixels) {
  auto connection = open(database);
  if (!connection) return connection.error();
  db::Database& d = **connection;
  try {
    db::Transaction tx(d);
    auto select = d.prepare("SELECT cameras.camera_id, cameras.params FROM images JOIN cameras ON "
                            "images.camera_id = cameras.camera_id WHERE images.name = ?1");
    auto update = d.prepare("UPDATE cameras SET params = ?2, prior_focal_length = 1 WHERE camera_id = ?1");
    std::set<int> changed;
    for (const auto& [name, focal] : focalPixels) {
      select.reset();
      select.bind(1, name);
      if (!select.step()) continue;
      const int camera = select.int32(0);
      std::vector<std::uint8_t> params = select.blob(1);
      if (params.size() < sizeof(double) || changed.contains(camera)) continue;
      std::memcpy(params.data(), &focal, sizeof(double));
      update.reset();
      update.bind(1, camera);
      update.bindBlob(2, params.data(), params.size());
      update.run();
      changed.insert(camera);
    }
    tx.commit();
    return int(changed.size());
  } catch (const db::DbError& e) {
    return Error{ErrorCode::Corrupt, database.string() + " is not a COLMAP database: " + e.what()};
  }
}

Status replaceColmapFeatures(const fs::path& database, int imageId, const ColmapFeatures& features) {
  RECTO_CHECK(features.frames.rows() == features.descriptors.rows(), "one descriptor per keypoint");
  auto connection = open(database);
  if (!connection) return connection.error();
  db::Database& d = **connection;
  try {
    db::Transaction transaction(d);
    const auto rows = std::int64_t(features.frames.rows());
    auto keypoints = d.prepare("UPDATE keypoints SET rows = ?2, cols = 6, data = ?3 WHERE image_id = ?1");
    keypoints.bind(1, imageId).bind(2, rows).bindBlob(3, features.frames.data(), std::size_t(features.frames.size()) * sizeof(float));
    keypoints.run();
    if (d.changes() != 1) return Error{ErrorCode::NotFound, "image " + std::to_string(imageId) + " has no keypoints in " + database.string()};
    auto descriptors = d.prepare("UPDATE descriptors SET rows = ?2, cols = 128, data = ?3 WHERE image_id = ?1");
    descriptors.bind(1, imageId).bind(2, rows).bindBlob(3, features.descriptors.data(), std::size_t(features.descriptors.size()));
    descriptors.run();
    for (const char* table : {"matches", "two_view_geometries"}) {
      auto forget = d.prepare(std::string("DELETE FROM ") + table + " WHERE pair_id / ?2 = ?1 OR pair_id % ?2 = ?1");
      forget.bind(1, imageId).bind(2, kMaxImages);
      forget.run();
    }
    transaction.commit();
    return {};
  } catch (const db::DbError& e) {
    // 13 is SQLITE_FULL: the disk, not the database, is at fault.
    return Error{(e.code() & 0xff) == 13 ? ErrorCode::Io : ErrorCode::Corrupt,
                 "cannot replace the features of image " + std::to_string(imageId) + " in " + database.string() + ": " + e.what()};
  }
}

}  // namespace recto::reconstruct
