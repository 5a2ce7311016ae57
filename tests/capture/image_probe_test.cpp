#include "recto/capture/image_probe.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace recto::capture {
namespace {
namespace fs = std::filesystem;

TEST(ImageProbe, ReadsSizeAndExifOfAJpeg) {
  test::TempDir dir;
  test::PhotoExif exif;
  exif.focalLengthMm = 35.0;
  exif.iso = 400;
  test::writePhoto(dir / "a.jpg", 640, 480, 1, exif);
  auto info = probeImage(dir / "a.jpg");
  ASSERT_TRUE(info.isOk()) << info.error().message;
  EXPECT_EQ(info->format, "jpeg");
  EXPECT_EQ(info->width, 640);
  EXPECT_EQ(info->height, 480);
  EXPECT_EQ(info->bytes, fs::file_size(dir / "a.jpg"));
  EXPECT_EQ(info->exif.make, "Canon");
  EXPECT_EQ(info->exif.model, "Canon EOS 5D Mark III");
  EXPECT_EQ(info->exif.lens, "EF24-105mm f/4L IS USM");
  ASSERT_TRUE(info->exif.focalLengthMm.has_value());
  EXPECT_NEAR(*info->exif.focalLengthMm, 35.0, 1e-6);
  ASSERT_TRUE(info->exif.exposureTimeS.has_value());
  EXPECT_NEAR(*info->exif.exposureTimeS, 1.0 / 125.0, 1e-6);
  EXPECT_EQ(info->exif.iso.value_or(0), 400);
  EXPECT_EQ(info->exif.timestamp, "2026:12:14 09:30:00");
}

TEST(ImageProbe, ReadsARealCameraPhotograph) {
  auto data = test::sharedData();
  if (!data) GTEST_SKIP() << "../shared/data is absent";
  auto info = probeImage(*data / "multiview/sceaux-castle/images/100_7100.JPG");
  ASSERT_TRUE(info.isOk()) << info.error().message;
  EXPECT_EQ(info->width, 2832);
  EXPECT_EQ(info->height, 2128);
  EXPECT_FALSE(info->exif.make.empty());
  EXPECT_TRUE(info->exif.focalLengthMm.has_value());
}

TEST(ImageProbe, AcceptsTiffAndPng) {
  test::TempDir dir;
  test::writePhoto(dir / "a.tif", 300, 200, 2);
  test::writePhoto(dir / "a.png", 300, 200, 3);
  for (const char* name : {"a.tif", "a.png"}) {
    auto info = probeImage(dir / name);
    ASSERT_TRUE(info.isOk()) << name << ": " << info.error().message;
    EXPECT_EQ(info->width, 300);
    EXPECT_EQ(info->height, 200);
  }
}

void expectBadInput(const fs::path& path, const std::string& fragment, ProbeOptions options = {}) {
  auto info = probeImage(path, options);
  ASSERT_FALSE(info.isOk()) << path << " was accepted";
  EXPECT_NE(info.error().message.find(fragment), std::string::npos) << info.error().message;
  EXPECT_NE(info.error().message.find(path.filename().string()), std::string::npos) << "message names the file";
}

TEST(ImageProbe, RejectsMissingEmptyAndNonImageFiles) {
  test::TempDir dir;
  EXPECT_EQ(probeImage(dir / "none.jpg").error().code, ErrorCode::NotFound);
  test::writeFile(dir / "empty.jpg", "");
  expectBadInput(dir / "empty.jpg", "0 bytes");
  test::writeFile(dir / "notes.jpg", "These are a cataloguer's notes, not a photograph.\n");
  expectBadInput(dir / "notes.jpg", "not a readable image");
  fs::create_directory(dir / "folder.jpg");
  expectBadInput(dir / "folder.jpg", "not a regular file");
}

TEST(ImageProbe, RejectsTruncatedJpegAtEveryCut) {
  test::TempDir dir;
  test::writePhoto(dir / "whole.jpg", 800, 600, 4);
  const std::string bytes = test::readFile(dir / "whole.jpg");
  ASSERT_TRUE(probeImage(dir / "whole.jpg").isOk());
  for (double fraction : {0.02, 0.3, 0.6, 0.95, 0.999}) {
    const fs::path cut = dir / ("cut" + std::to_string(int(fraction * 1000)) + ".jpg");
    test::writeFile(cut, bytes.substr(0, std::size_t(double(bytes.size()) * fraction)));
    auto info = probeImage(cut);
    EXPECT_FALSE(info.isOk()) << "accepted a JPEG cut at " << fraction;
  }
}

TEST(ImageProbe, RejectsTruncatedTiff) {
  test::TempDir dir;
  test::writePhoto(dir / "whole.tif", 800, 600, 5);
  const std::string bytes = test::readFile(dir / "whole.tif");
  ASSERT_TRUE(probeImage(dir / "whole.tif").isOk());
  test::writeFile(dir / "cut.tif", bytes.substr(0, bytes.size() / 2));
  EXPECT_FALSE(probeImage(dir / "cut.tif").isOk());
}

TEST(ImageProbe, FullDecodeCatchesDamageInsideTheData) {
  test::TempDir dir;
  test::writePhoto(dir / "whole.jpg", 800, 600, 6);
  std::string bytes = test::readFile(dir / "whole.jpg");
  // Replace the middle of the entropy-coded data by a run of markers that are invalid there,
  // keeping the end-of-image marker: the cheap structure check cannot see this.
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; i += 2) {
    bytes[i] = char(0xFF);
    bytes[i + 1] = char(0xC8);
  }
  test::writeFile(dir / "damaged.jpg", bytes);
  EXPECT_TRUE(probeImage(dir / "damaged.jpg").isOk());
  expectBadInput(dir / "damaged.jpg", "damaged", {IntegrityCheck::FullDecode});
}

}  // namespace
}  // namespace recto::capture

namespace recto::capture {
namespace {

TEST(FocalLengthPixels, FromTheFocalPlaneResolution) {
  // A full-frame camera (36 mm wide) writing 1600 px: 1600 / 36 px per mm, in inches as Canon does.
  ExifData exif;
  exif.focalLengthMm = 43.0;
  exif.focalPlaneXResolution = 1600.0 / (36.0 / 25.4);
  exif.focalPlaneResolutionUnit = 2;
  exif.focalLength35mm = 43.0;
  ASSERT_TRUE(focalLengthPixels(exif, 1600).has_value());
  EXPECT_NEAR(*focalLengthPixels(exif, 1600), 43.0 * 1600 / 36.0, 1e-9);
  exif.focalPlaneXResolution = 1600.0 / 36.0;  // per millimetre
  exif.focalPlaneResolutionUnit = 4;
  EXPECT_NEAR(*focalLengthPixels(exif, 1600), 43.0 * 1600 / 36.0, 1e-9);
}

TEST(FocalLengthPixels, FromThe35mmEquivalentOverA36mmFrame) {
  // An APS-C body (crop 1.6): 30 mm is 48 mm equivalent, over 36 mm not COLMAP's 35.
  ExifData exif;
  exif.focalLength35mm = 48.0;
  EXPECT_NEAR(*focalLengthPixels(exif, 6000), 48.0 / 36.0 * 6000, 1e-9);
  // A resized photograph keeps the sensor's focal-plane resolution, which then disagrees with
  // the 35 mm equivalent by far more than 10 %: the equivalent wins.
  exif.focalLengthMm = 30.0;
  exif.focalPlaneXResolution = 6000.0 / 22.5;  // the sensor's, per mm
  exif.focalPlaneResolutionUnit = 4;
  EXPECT_NEAR(*focalLengthPixels(exif, 1500), 48.0 / 36.0 * 1500, 1e-9);
  EXPECT_NEAR(*focalLengthPixels(exif, 6000), 30.0 * 6000 / 22.5, 1e-9);  // agrees within 10 %
}

TEST(FocalLengthPixels, NothingToGoOnIsEmpty) {
  EXPECT_FALSE(focalLengthPixels(ExifData{}, 1600).has_value());
  ExifData exif;
  exif.focalLengthMm = 50.0;  // without a focal-plane resolution or 35 mm equivalent
  EXPECT_FALSE(focalLengthPixels(exif, 1600).has_value());
  exif.focalLength35mm = 50.0;
  EXPECT_FALSE(focalLengthPixels(exif, 0).has_value());
}

}  // namespace
}  // namespace recto::capture
