// The tracer's line handling on lines whose truth is known: pieces of one sloping line across
// a gap are joined, the next row's piece and pieces too far apart are not; a line that curves
// up is followed to its end.
#include "recto/restore/baseline_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace recto::restore {
namespace {

// Points every 8 px on y = y0 + slope · x for x in [x0, x1].
TracedBaseline piece(double x0, double x1, double y0, double slope) {
  TracedBaseline l;
  for (double x = x0; x <= x1; x += 8) l.points.emplace_back(x, y0 + slope * x);
  l.meanResponse = 1;
  return l;
}

TEST(JoinPiecesOfOneLine, PiecesOfOneSlopingLineAcrossAHoleBecomeOne) {
  constexpr double xh = 30, slope = 0.08;  // a line tilted 4.6° in the image
  // Left piece, the right piece after a 250 px hole, and the next row's piece 90 px below.
  auto lines = joinPiecesOfOneLine({piece(0, 600, 100, slope), piece(850, 1400, 100, slope), piece(850, 1400, 190, slope)},
                                   12 * xh, 0.3 * xh, 6 * xh);
  ASSERT_EQ(lines.size(), 2u);
  const TracedBaseline& joined = lines[0].points.size() > lines[1].points.size() ? lines[0] : lines[1];
  EXPECT_DOUBLE_EQ(joined.points.front().x(), 0);
  EXPECT_GT(joined.points.back().x(), 1390);  // the right piece's last point
  // In the gap the row is the line's own.
  EXPECT_NEAR(baselineRowAt(joined, 700), 100 + slope * 700, 1e-9);
}

TEST(JoinPiecesOfOneLine, AGapLongerThanTheReachOrAnotherCourseStaysApart) {
  constexpr double xh = 30;
  EXPECT_EQ(joinPiecesOfOneLine({piece(0, 600, 100, 0), piece(1000, 1400, 100, 0)}, 12 * xh, 0.3 * xh, 6 * xh).size(), 2u);
  // Same gap as the joined case, but the second piece bends away by 0.5 x-height.
  EXPECT_EQ(joinPiecesOfOneLine({piece(0, 600, 100, 0), piece(850, 1400, 115, 0)}, 12 * xh, 0.3 * xh, 6 * xh).size(), 2u);
}

// A band of ink one x-height tall above a line that runs straight for 500 px and then curves
// up, y = 150 + k (x − 600)² beyond x = 600, to 11° at x = 1100: the automatic trace follows
// it to its end within a quarter x-height. (At 17° it still lags by 0.4 x-height.)
TEST(BaselineTracer, ALineThatCurvesUpIsFollowedToItsEnd) {
  constexpr double k = 0.0002, xh = 30;
  const auto baseline = [&](double x) { return x <= 600 ? 150.0 : 150 + k * (x - 600) * (x - 600); };
  GreyImage image;
  image.width = 1200;
  image.height = 360;
  image.value.assign(std::size_t(image.width) * image.height, 1.0f);
  image.mask.assign(image.value.size(), 1);
  for (int x = 100; x <= 1100; ++x) {
    if (x % 24 >= 18) continue;  // gaps between "letters"
    for (int y = int(baseline(x) - xh); y < int(baseline(x)); ++y) image.value[std::size_t(y) * image.width + x] = 0.1f;
  }
  BaselineTracer tracer(image, WritingScale{90, xh});
  auto lines = tracer.traceAll();
  ASSERT_TRUE(lines.isOk()) << lines.error().message;
  ASSERT_EQ(lines->size(), 1u);
  const auto& points = lines->front().points;
  EXPECT_LT(points.front().x(), 110);
  // To the last letter's ink (column 1097): the dynamic programme alone, whose one-row steps
  // climb at most 7.6° here, stops 0.3 x-height short of it (at 1087.5), where the end is
  // carried on along the line's course.
  EXPECT_GT(points.back().x(), 1097 - 0.1 * xh);
  double worst = 0;
  for (const auto& p : points) worst = std::max(worst, std::abs(p.y() - baseline(p.x())));
  EXPECT_LT(worst, 0.25 * xh);
}

}  // namespace
}  // namespace recto::restore
