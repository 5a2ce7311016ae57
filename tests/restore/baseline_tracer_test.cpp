// joinPiecesOfOneLine on lines whose truth is known: pieces of one sloping line across a gap
// are joined, the next row's piece and pieces too far apart are not.
#include "recto/restore/baseline_tracer.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace recto::restore
