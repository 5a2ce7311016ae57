// COLMAP really runs: the kermit set (11 photos, 640×480) against the reference Bundler
// reconstruction that ships with it, and the failure cases users meet.
#include "recto/reconstruct/colmap_sfm.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "recto/capture/image_probe.h"
#include "recto/core/child_process.h"
#include "test_support.h"

namespace recto::reconstruct {
namespace {
namespace fs = std::filesystem;

// Camera centres of a Bundler v0.3 file, by camera index; unregistered cameras (f = 0) left out.
std::map<int, Eigen::Vector3d> bundlerCentres(const fs::path& file) {
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  int cameras = 0, points = 0;
  in >> cameras >> points;
  std::map<int, Eigen::Vector3d> centres;
  for (int i = 0; i < cameras; ++i) {
    double f, k1, k2;
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    in >> f >> k1 >> k2;
    for (int r = 0; r < 3; ++r) in >> R(r, 0) >> R(r, 1) >> R(r, 2);
    in >> t(0) >> t(1) >> t(2);
    if (f > 0) centres[i] = -R.transpose() * t;
  }
  return centres;
}

// Each photograph's EXIF focal length in pixels, by file name.
std::map<std::string, double> exifFocalLengths(const fs::path& images) {
  std::map<std::string, double> exif;
  for (const auto& entry : fs::directory_iterator(images)) {
    auto info = capture::probeImage(entry.path());
    EXPECT_TRUE(info.isOk()) << entry.path();
    if (!info) continue;
    if (auto f = capture::focalLengthPixels(info->exif, info->width)) exif[entry.path().filename().string()] = *f;
  }
  return exif;
}

class ColmapSfm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!programAvailable("colmap")) GTEST_SKIP() << "colmap is not installed";
    data = test::sharedData();
  }
  std::optional<fs::path> data;
  test::TempDir dir;
};

TEST_F(ColmapSfm, KermitRegistersEveryImageAndMatchesTheReference) {
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  std::vector<double> fractions;
  JobContext context([&](double f, std::string_view) { fractions.push_back(f); });
  SfmOptions options;
  options.threads = 2;
  auto sfm = runColmapSfm(*data / "multiview/kermit/images", dir / "run", options, context);
  ASSERT_TRUE(sfm.isOk()) << sfm.error().message;
  EXPECT_EQ(sfm->inputImages, 11);
  EXPECT_EQ(sfm->registeredImages, 11);
  EXPECT_GT(sfm->model.points.size(), 500u);
  EXPECT_LT(sfm->model.meanReprojectionError(), 1.5);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end())) << "progress never goes back";
  EXPECT_GT(fractions.size(), 20u) << "progress was parsed from COLMAP's output";
  EXPECT_TRUE(fs::exists(dir / "run" / "log" / "colmap.log"));
  // COLMAP's own glog files (the mapper's solver reports) are kept with the run, not in /tmp.
  int glogFiles = 0;
  for (const auto& entry : fs::directory_iterator(dir / "run" / "log")) {
    glogFiles += entry.path().filename().string().rfind("colmap.", 0) == 0 && entry.path().filename() != "colmap.log";
  }
  EXPECT_GT(glogFiles, 0);

  // Camera centres agree with the reference reconstruction up to a similarity.
  const auto reference = bundlerCentres(*data / "multiview/kermit/reference/bundle.out");
  Eigen::Matrix3Xd ours(3, 0), theirs(3, 0);
  for (const Camera& c : sfm->model.cameras) {
    const int index = std::stoi(c.imageName.substr(6, 3));  // kermitNNN.jpg
    if (!reference.count(index)) continue;
    ours.conservativeResize(3, ours.cols() + 1);
    theirs.conservativeResize(3, theirs.cols() + 1);
    ours.col(ours.cols() - 1) = c.centre();
    theirs.col(theirs.cols() - 1) = reference.at(index);
  }
  ASSERT_EQ(std::size_t(ours.cols()), reference.size()) << "every camera the reference registered is compared";
  ASSERT_GE(ours.cols(), 8);
  const Eigen::Matrix4d T = Eigen::umeyama(ours, theirs, true);
  const Eigen::Matrix3Xd aligned = (T.topLeftCorner<3, 3>() * ours).colwise() + T.topRightCorner<3, 1>();
  const double rms = std::sqrt((aligned - theirs).colwise().squaredNorm().mean());
  const double extent = (theirs.colwise() - theirs.rowwise().mean()).colwise().norm().maxCoeff();
  // The reference is Bundler's own solve (its two-term radial model, other features), so
  // agreement is a few percent of the camera spread, evenly over the cameras (~3 % seen).
  EXPECT_LT(rms / extent, 0.05) << "RMS " << rms << " over an extent of " << extent << "; residuals "
                                << (aligned - theirs).colwise().norm();
  // Control: pairing each camera with its neighbour's reference centre must fit far worse,
  // so the comparison above can fail.
  Eigen::Matrix3Xd shifted(3, theirs.cols());
  for (Eigen::Index i = 0; i < theirs.cols(); ++i) shifted.col(i) = theirs.col((i + 1) % theirs.cols());
  const Eigen::Matrix4d S = Eigen::umeyama(ours, shifted, true);
  const Eigen::Matrix3Xd wrong = (S.topLeftCorner<3, 3>() * ours).colwise() + S.topRightCorner<3, 1>();
  EXPECT_GT(std::sqrt((wrong - shifted).colwise().squaredNorm().mean()), 4 * rms);

  // Our binary reader agrees with COLMAP's own conversion of the model to text.
  ChildProcessOptions convert;
  convert.program = "colmap";
  convert.arguments = {"model_converter", "--input_path", sfm->modelFolder.string(), "--output_path",
                       (dir / "text").string(), "--output_type", "TXT"};
  convert.environment["QT_QPA_PLATFORM"] = "offscreen";
  convert.logFile = dir / "convert.log";
  fs::create_directories(dir / "text");
  auto converted = runChildProcess(convert, nullptr, JobContext::none());
  ASSERT_TRUE(converted.isOk() && converted->exitCode == 0);
  auto text = readColmapModel(dir / "text");
  ASSERT_TRUE(text.isOk()) << text.error().message;
  ASSERT_EQ(text->cameras.size(), sfm->model.cameras.size());
  for (std::size_t i = 0; i < text->cameras.size(); ++i) {
    EXPECT_EQ(text->cameras[i].imageName, sfm->model.cameras[i].imageName);
    EXPECT_TRUE(text->cameras[i].centre().isApprox(sfm->model.cameras[i].centre(), 1e-9));
    ASSERT_EQ(text->cameras[i].intrinsics.params.size(), sfm->model.cameras[i].intrinsics.params.size());
    for (std::size_t k = 0; k < text->cameras[i].intrinsics.params.size(); ++k) {
      EXPECT_NEAR(text->cameras[i].intrinsics.params[k], sfm->model.cameras[i].intrinsics.params[k], 1e-9);
    }
  }
  ASSERT_EQ(text->points.size(), sfm->model.points.size());
  // Both encodings give every point its track: the images that observe it, at least two.
  std::set<int> imageIds;
  for (const Camera& c : sfm->model.cameras) imageIds.insert(c.imageId);
  std::map<std::int64_t, std::vector<int>> textTracks;
  for (const SparsePoint& p : text->points) textTracks[p.id] = p.trackImageIds;
  for (const SparsePoint& p : sfm->model.points) {
    ASSERT_GE(p.trackImageIds.size(), 2u) << "point " << p.id;
    for (int id : p.trackImageIds) EXPECT_TRUE(imageIds.count(id)) << "point " << p.id << " names image " << id;
    EXPECT_EQ(textTracks[p.id], p.trackImageIds) << "point " << p.id;
  }
  for (std::size_t i = 0; i < text->cameras.size(); ++i) {
    ASSERT_EQ(text->cameras[i].observations.size(), sfm->model.cameras[i].observations.size());
  }

  // The model Recto writes is one COLMAP reads back whole: observations and tracks.
  ASSERT_TRUE(writeColmapModelText(dir / "recto", sfm->model).isOk());
  convert.arguments = {"model_converter", "--input_path", (dir / "recto").string(), "--output_path",
                       (dir / "recto-bin").string(), "--output_type", "BIN"};
  fs::create_directories(dir / "recto-bin");
  converted = runChildProcess(convert, nullptr, JobContext::none());
  ASSERT_TRUE(converted.isOk() && converted->exitCode == 0);
  auto again = readColmapModel(dir / "recto-bin");
  ASSERT_TRUE(again.isOk()) << again.error().message;
  ASSERT_EQ(again->cameras.size(), sfm->model.cameras.size());
  std::size_t observed = 0;
  for (std::size_t i = 0; i < again->cameras.size(); ++i) {
    const auto& a = again->cameras[i].observations;
    const auto& b = sfm->model.cameras[i].observations;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].pointId, b[k].pointId);
      EXPECT_LT((a[k].pixel - b[k].pixel).norm(), 1e-9);
      observed += b[k].pointId >= 0;
    }
  }
  EXPECT_GT(observed, 1000u);
  std::map<std::int64_t, std::vector<int>> againTracks;
  for (const SparsePoint& p : again->points) againTracks[p.id] = p.trackImageIds;
  for (const SparsePoint& p : sfm->model.points) {
    std::vector<int> expected = p.trackImageIds, got = againTracks[p.id];
    std::sort(expected.begin(), expected.end());
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << "point " << p.id;
  }
}

// The focal-drift guard, made to act on every camera (a drift limit of 1e-6): each camera is
// set back to its photograph's EXIF focal length and no distortion and keeps both through the
// second bundle adjustment, every image stays registered, and the reprojection error stays
// that of a sound model.
TEST_F(ColmapSfm, TheFocalDriftGuardHoldsCamerasAtTheirExifFocalLength) {
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  const fs::path images = *data / "multiview/kermit/images";
  const std::map<std::string, double> exif = exifFocalLengths(images);
  ASSERT_EQ(exif.size(), 11u) << "the kermit photographs carry their focal length in EXIF";
  SfmOptions options;
  options.threads = 2;
  options.maxFocalDrift = 1e-6;
  auto sfm = runColmapSfm(images, dir / "run", options, JobContext::none());
  ASSERT_TRUE(sfm.isOk()) << sfm.error().message;
  EXPECT_EQ(sfm->registeredImages, 11);
  EXPECT_GE(sfm->focalResets, 1);
  EXPECT_EQ(sfm->modelFolder.filename(), "sparse-guarded");
  for (const Camera& c : sfm->model.cameras) {
    EXPECT_NEAR(c.intrinsics.focalLength() / exif.at(c.imageName), 1.0, 1e-9) << c.imageName;
    // Its distortion was set to none with the focal length and held there.
    ASSERT_EQ(c.intrinsics.model, CameraModel::SimpleRadial);
    EXPECT_EQ(c.intrinsics.params[3], 0.0) << c.imageName;
  }
  EXPECT_LT(sfm->model.meanReprojectionError(), 1.5);
  // With the default limit the same photographs keep COLMAP's refinement: kermit's focal
  // lengths do not drift by 10 %.
  SfmOptions defaults;
  defaults.threads = 2;
  auto refined = runColmapSfm(images, dir / "run-default", defaults, JobContext::none());
  ASSERT_TRUE(refined.isOk()) << refined.error().message;
  EXPECT_EQ(refined->focalResets, 0);
  bool moved = false;
  for (const Camera& c : refined->model.cameras) moved |= std::abs(c.intrinsics.focalLength() / exif.at(c.imageName) - 1) > 1e-6;
  EXPECT_TRUE(moved) << "COLMAP refined no focal length, so the guard's effect above proves nothing";
}

// Focal lengths held at EXIF while mapping and freed in one bundle adjustment afterwards: the
// mapper's model (EXIF focal lengths exactly) is replaced by the refined one, whose focal
// lengths moved off their priors, with every image registered and a sound reprojection error.
TEST_F(ColmapSfm, FocalLengthsHeldWhileMappingAreRefinedAfterwards) {
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  const fs::path images = *data / "multiview/kermit/images";
  const std::map<std::string, double> exif = exifFocalLengths(images);
  SfmOptions options;
  options.threads = 2;
  options.refineFocalAfterMapping = true;
  auto sfm = runColmapSfm(images, dir / "run", options, JobContext::none());
  ASSERT_TRUE(sfm.isOk()) << sfm.error().message;
  EXPECT_EQ(sfm->registeredImages, 11);
  EXPECT_FALSE(sfm->focalLengthsKept);
  EXPECT_EQ(sfm->modelFolder.filename(), "sparse-refined");
  EXPECT_LT(sfm->model.meanReprojectionError(), 1.5);
  // The mapper's own model kept the EXIF focal lengths; the final adjustment moved them.
  auto mapped = readColmapModel(dir / "run" / "sparse" / "0");
  ASSERT_TRUE(mapped.isOk()) << mapped.error().message;
  for (const Camera& c : mapped->cameras) EXPECT_NEAR(c.intrinsics.focalLength() / exif.at(c.imageName), 1.0, 1e-9);
  bool moved = false;
  for (const Camera& c : sfm->model.cameras) moved |= std::abs(c.intrinsics.focalLength() / exif.at(c.imageName) - 1) > 1e-6;
  EXPECT_TRUE(moved);
}

TEST_F(ColmapSfm, APhotographOfAnotherSceneIsLeftOutAfterTheRescueTriedIt) {
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  fs::create_directories(dir / "images");
  for (const auto& e : fs::directory_iterator(*data / "multiview/kermit/images")) {
    fs::copy_file(e.path(), dir / "images" / e.path().filename());
  }
  test::writePhoto(dir / "images" / "stranger.jpg", 640, 480, 5);
  SfmOptions options;
  options.threads = 2;
  auto sfm = runColmapSfm(dir / "images", dir / "run", options, JobContext::none());
  ASSERT_TRUE(sfm.isOk()) << sfm.error().message;
  EXPECT_EQ(sfm->inputImages, 12);
  EXPECT_EQ(sfm->registeredImages, 11);
  // The mapper left the stranger out; the rescue gave it affine features and ran every COLMAP
  // step (matching, registration, bundle adjustment) without an error, and found nothing to add.
  EXPECT_GE(sfm->affineImages, 1);
  EXPECT_TRUE(sfm->rescueRan);
  EXPECT_EQ(sfm->rescueProblem, "");
  EXPECT_EQ(sfm->rescuedImages, 0);
  EXPECT_TRUE(fs::exists(dir / "run" / "sparse-rescued" / "images.bin"));
  for (const Camera& c : sfm->model.cameras) EXPECT_NE(c.imageName, "stranger.jpg");
}

TEST_F(ColmapSfm, TooFewPhotographsIsBadInput) {
  fs::create_directories(dir / "two");
  test::writePhoto(dir / "two" / "a.jpg", 320, 240, 1);
  test::writePhoto(dir / "two" / "b.jpg", 320, 240, 2);
  auto sfm = runColmapSfm(dir / "two", dir / "run", {}, JobContext::none());
  ASSERT_FALSE(sfm.isOk());
  EXPECT_EQ(sfm.error().code, ErrorCode::BadInput);
  EXPECT_NE(sfm.error().message.find("at least 3"), std::string::npos);
}

TEST_F(ColmapSfm, MissingColmapSaysSo) {
  fs::create_directories(dir / "imgs");
  for (int i = 0; i < 3; ++i) test::writePhoto(dir / "imgs" / ("p" + std::to_string(i) + ".jpg"), 320, 240, 1 + i);
  SfmOptions options;
  options.colmapExecutable = "/nonexistent/colmap";
  auto sfm = runColmapSfm(dir / "imgs", dir / "run", options, JobContext::none());
  ASSERT_FALSE(sfm.isOk());
  EXPECT_EQ(sfm.error().code, ErrorCode::NotFound);
  EXPECT_NE(sfm.error().message.find("COLMAP is not available"), std::string::npos) << sfm.error().message;
}

TEST_F(ColmapSfm, FeaturelessImagesFailWithTheLogNamed) {
  fs::create_directories(dir / "black");
  for (int i = 0; i < 4; ++i) test::writeUniformImage(dir / "black" / ("black" + std::to_string(i) + ".png"), 320, 240, 0);
  auto sfm = runColmapSfm(dir / "black", dir / "run", {}, JobContext::none());
  ASSERT_FALSE(sfm.isOk());
  EXPECT_NE(sfm.error().message.find("colmap.log"), std::string::npos) << sfm.error().message;
}

TEST_F(ColmapSfm, StoppingCancels) {
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  StopToken stop;
  JobContext context([&](double f, std::string_view) {
    if (f > 0.05) stop.requestStop();
  }, &stop);
  auto sfm = runColmapSfm(*data / "multiview/kermit/images", dir / "run", {}, context);
  ASSERT_FALSE(sfm.isOk());
  EXPECT_EQ(sfm.error().code, ErrorCode::Cancelled);
}

}  // namespace
}  // namespace recto::reconstruct
