#include "recto/capture/image_thumbnail.h"

#include <gtest/gtest.h>

#include "recto/capture/image_probe.h"
#include "test_support.h"

namespace recto::capture {
namespace {

TEST(ImageThumbnail, FitsWithinTheEdgeKeepingAspect) {
  test::TempDir dir;
  test::writePhoto(dir / "a.jpg", 1200, 800, 7);
  auto thumb = readThumbnail(dir / "a.jpg", 240);
  ASSERT_TRUE(thumb.isOk()) << thumb.error().message;
  EXPECT_EQ(thumb->width, 240);
  EXPECT_EQ(thumb->height, 160);
  EXPECT_EQ(thumb->pixels.size(), 240u * 160u * 3u);
  // The generated photo's green channel rises left to right (30 + 150 u): a filtered
  // thumbnail keeps that gradient.
  auto green = [&](int x, int y) { return int(thumb->pixels[(std::size_t(y) * 240 + x) * 3 + 1]); };
  EXPECT_NEAR(green(2, 80), 30, 6);
  EXPECT_NEAR(green(237, 80), 178, 6);
}

TEST(ImageThumbnail, NeverEnlargesAndRoundTripsThroughPng) {
  test::TempDir dir;
  test::writePhoto(dir / "small.png", 100, 50, 8);
  auto thumb = readThumbnail(dir / "small.png", 400);
  ASSERT_TRUE(thumb.isOk());
  EXPECT_EQ(thumb->width, 100);
  EXPECT_EQ(thumb->height, 50);
  ASSERT_TRUE(writeRgbImage(dir / "t.png", *thumb).isOk());
  auto info = probeImage(dir / "t.png");
  ASSERT_TRUE(info.isOk());
  EXPECT_EQ(info->width, 100);
  auto back = readThumbnail(dir / "t.png", 400);
  ASSERT_TRUE(back.isOk());
  EXPECT_EQ(back->pixels, thumb->pixels);
}

TEST(ImageThumbnail, CorruptFileIsAnError) {
  test::TempDir dir;
  test::writeFile(dir / "x.jpg", "not an image");
  EXPECT_FALSE(readThumbnail(dir / "x.jpg", 100).isOk());
}

}  // namespace
}  // namespace recto::capture
