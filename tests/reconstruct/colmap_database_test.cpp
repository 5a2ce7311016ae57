// Recto's edits of COLMAP's database, checked with COLMAP itself: features replaced for one
// image are stored as given, its matches are gone, and COLMAP's matcher redoes just those pairs.
#include "recto/reconstruct/colmap_database.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "recto/core/child_process.h"
#include "recto/db/sqlite.h"
#include "recto/reconstruct/affine_features.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {
namespace fs = std::filesystem;

void colmap(const std::vector<std::string>& arguments, const fs::path& log) {
  ChildProcessOptions child;
  child.program = "colmap";
  child.arguments = arguments;
  child.environment["QT_QPA_PLATFORM"] = "offscreen";
  child.logFile = log;
  auto result = runChildProcess(child, nullptr, JobContext::none());
  ASSERT_TRUE(result.isOk()) << result.error().message;
  ASSERT_EQ(result->exitCode, 0) << result->lastLines;
}

// Verified matches per pair as (smaller image id, larger image id) → inlier count.
std::map<std::pair<int, int>, int> verifiedPairs(const fs::path& database) {
  db::Database d(database, false);
  std::map<std::pair<int, int>, int> pairs;
  auto select = d.prepare("SELECT pair_id, rows FROM two_view_geometries");
  while (select.step()) {
    const std::int64_t id = select.int64(0);
    pairs[{int(id / 2147483647), int(id % 2147483647)}] = select.int32(1);
  }
  return pairs;
}

// The row of `table` (keypoints or descriptors) for `imageId` holds `matrix`: its shape and bytes.
template <typename Matrix>
void expectStored(const fs::path& database, const std::string& table, int imageId, const Matrix& matrix) {
  db::Database d(database, false);
  auto select = d.prepare("SELECT rows, cols, data FROM " + table + " WHERE image_id = ?1");
  select.bind(1, imageId);
  ASSERT_TRUE(select.step()) << table;
  EXPECT_EQ(select.int64(0), matrix.rows()) << table;
  EXPECT_EQ(select.int64(1), matrix.cols()) << table;
  const auto bytes = select.blob(2);
  ASSERT_EQ(bytes.size(), std::size_t(matrix.size()) * sizeof(typename Matrix::Scalar)) << table;
  EXPECT_EQ(std::memcmp(bytes.data(), matrix.data(), bytes.size()), 0) << table;
}

class ColmapDatabase : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!programAvailable("colmap")) GTEST_SKIP() << "colmap is not installed";
    auto data = test::sharedData();
    if (!data) GTEST_SKIP() << "../shared/data is absent";
    fs::create_directories(dir / "images");
    for (const char* name : {"kermit000.jpg", "kermit001.jpg", "kermit002.jpg"}) {
      fs::copy_file(*data / "multiview/kermit/images" / name, dir / "images" / name);
    }
    database = dir / "colmap.db";
    colmap({"feature_extractor", "--database_path", database.string(), "--image_path", (dir / "images").string(),
            "--SiftExtraction.use_gpu", "0"},
           dir / "colmap.log");
    colmap({"exhaustive_matcher", "--database_path", database.string(), "--SiftMatching.use_gpu", "0"},
           dir / "colmap.log");
  }
  test::TempDir dir;
  fs::path database;
};

TEST_F(ColmapDatabase, ReplacedFeaturesAreStoredAndRematchedByColmap) {
  auto ids = readColmapImageIds(database);
  ASSERT_TRUE(ids.isOk()) << ids.error().message;
  ASSERT_EQ(ids->size(), 3u);
  const int id = ids->at("kermit001.jpg");
  ASSERT_EQ(verifiedPairs(database).size(), 3u);

  auto features = detectAffineFeatures(dir / "images" / "kermit001.jpg", {}, JobContext::none());
  ASSERT_TRUE(features.isOk()) << features.error().message;
  ASSERT_TRUE(replaceColmapFeatures(database, id, *features).isOk());

  expectStored(database, "keypoints", id, features->frames);
  expectStored(database, "descriptors", id, features->descriptors);
  // Only the pair without the replaced image keeps its matches.
  const auto kept = verifiedPairs(database);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NE(kept.begin()->first.first, id);
  EXPECT_NE(kept.begin()->first.second, id);

  // COLMAP reads the new features and verifies matches with them: its descriptors and ours agree.
  colmap({"exhaustive_matcher", "--database_path", database.string(), "--SiftMatching.use_gpu", "0"},
         dir / "colmap.log");
  const auto again = verifiedPairs(database);
  ASSERT_EQ(again.size(), 3u);
  for (const auto& [pair, inliers] : again) {
    if (pair.first == id || pair.second == id) {
      EXPECT_GE(inliers, 100) << pair.first << "–" << pair.second;
    }
  }
}

TEST_F(ColmapDatabase, FocalLengthsFromExifAreTold) {
  // The kermit photographs carry EXIF focal lengths of a camera in COLMAP's sensor list.
  auto fromExif = colmapFocalLengthsFromExif(database);
  ASSERT_TRUE(fromExif.isOk()) << fromExif.error().message;
  EXPECT_TRUE(*fromExif);
  // Photographs without EXIF get COLMAP's guess (1.2 × the longer side), not a prior.
  fs::create_directories(dir / "plain");
  for (int i = 0; i < 3; ++i) test::writeUniformImage(dir / "plain" / ("p" + std::to_string(i) + ".png"), 64, 48, 90);
  colmap({"feature_extractor", "--database_path", (dir / "plain.db").string(), "--image_path",
          (dir / "plain").string(), "--SiftExtraction.use_gpu", "0"},
         dir / "colmap.log");
  auto guessed = colmapFocalLengthsFromExif(dir / "plain.db");
  ASSERT_TRUE(guessed.isOk()) << guessed.error().message;
  EXPECT_FALSE(*guessed);
}

TEST_F(ColmapDatabase, FocalPriorsReplaceColmapsOwnGuess) {
  // The first camera parameter of each named image's camera becomes the given focal length
  // (pixels) and a prior; the other parameters and the images not named stay as they were.
  auto ids = readColmapImageIds(database);
  ASSERT_TRUE(ids.isOk()) << ids.error().message;
  const auto params = [&](const std::string& name) {
    db::Database d(database, false);
    auto select = d.prepare("SELECT cameras.params, cameras.prior_focal_length FROM images JOIN cameras ON "
                            "images.camera_id = cameras.camera_id WHERE images.name = ?1");
    select.bind(1, name);
    EXPECT_TRUE(select.step()) << name;
    const auto bytes = select.blob(0);
    std::vector<double> values(bytes.size() / sizeof(double));
    std::memcpy(values.data(), bytes.data(), values.size() * sizeof(double));
    return std::pair{values, select.int32(1)};
  };
  const auto before0 = params("kermit000.jpg"), before2 = params("kermit002.jpg");
  auto changed = setColmapFocalPriors(database, {{"kermit000.jpg", 1234.5}, {"absent.jpg", 99.0}});
  ASSERT_TRUE(changed.isOk()) << changed.error().message;
  EXPECT_EQ(*changed, 1);
  const auto after0 = params("kermit000.jpg");
  ASSERT_EQ(after0.first.size(), before0.first.size());
  EXPECT_EQ(after0.first[0], 1234.5);
  EXPECT_EQ(after0.second, 1);
  for (std::size_t k = 1; k < after0.first.size(); ++k) EXPECT_EQ(after0.first[k], before0.first[k]) << k;
  if (before2.first != before0.first) {
    EXPECT_EQ(params("kermit002.jpg").first, before2.first);  // a camera of its own: untouched
  }
}

TEST_F(ColmapDatabase, AMissingImageIsNotFound) {
  ColmapFeatures none;
  auto s = replaceColmapFeatures(database, 99, none);
  ASSERT_FALSE(s.isOk());
  EXPECT_EQ(s.error().code, ErrorCode::NotFound);
  EXPECT_EQ(verifiedPairs(database).size(), 3u);  // nothing forgotten
}

TEST(ColmapDatabaseFile, MissingOrForeignFilesSaySo) {
  test::TempDir dir;
  auto missing = readColmapImageIds(dir / "none.db");
  ASSERT_FALSE(missing.isOk());
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  std::ofstream(dir / "text.db") << "not a database";
  auto foreign = readColmapImageIds(dir / "text.db");
  ASSERT_FALSE(foreign.isOk());
  EXPECT_EQ(foreign.error().code, ErrorCode::Corrupt);
}

}  // namespace
}  // namespace recto::reconstruct
