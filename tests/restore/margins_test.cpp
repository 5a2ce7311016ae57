// Margins from line ends against constructed truths: the ink ends of a drawn line are where
// its ink begins and ends, unless the ink runs on or the sheet stops there; aligned line ends
// chain into one vertical, a drop cap or ragged ends do not.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "recto/restore/margins.h"

namespace recto::restore {
namespace {

constexpr int kWidth = 600, kHeight = 100, kBaseline = 60, kXHeight = 20;

// Bare parchment with "letters" (12 × x-height ink boxes, 4 px apart, 30 px between words of
// four letters) standing on the baseline from x = first to x = last.
GreyImage writtenLine(int first, int last) {
  GreyImage image;
  image.width = kWidth;
  image.height = kHeight;
  image.value.assign(std::size_t(kWidth) * kHeight, 1.f);
  image.mask.assign(image.value.size(), 1);
  int x = first, letter = 0;
  while (x < last) {
    for (int c = x; c < std::min(x + 12, last); ++c) {
      for (int r = kBaseline - kXHeight; r < kBaseline; ++r) image.value[std::size_t(r) * kWidth + c] = 0.1f;
    }
    x += 12 + (++letter % 4 == 0 ? 30 : 4);
  }
  return image;
}

TracedBaseline tracedLine(int from, int to) {
  TracedBaseline line;
  for (int x = from; x <= to; x += 6) line.points.emplace_back(x, kBaseline);
  return line;
}

const WritingScale kScale{100.0, double(kXHeight)};

TEST(Margins, InkEndsAreWhereTheWritingBeginsAndEnds) {
  // The first letter starts at 110; the last one ends where the writing stops.
  const GreyImage image = writtenLine(110, 490);
  int lastInk = 0;
  for (int x = 0; x < kWidth; ++x) {
    if (image.at(x, kBaseline - 1) < 0.5f) lastInk = x;
  }
  const LineInkEnds ends = lineInkEnds(image, tracedLine(100, 500), kScale);
  ASSERT_TRUE(ends.start && ends.end);
  EXPECT_DOUBLE_EQ(ends.start->x(), 110.0);
  EXPECT_DOUBLE_EQ(ends.end->x(), lastInk + 1.0);
  EXPECT_DOUBLE_EQ(ends.start->y(), kBaseline);
  // A tracer that stopped a little short of either end changes nothing.
  const LineInkEnds shorter = lineInkEnds(image, tracedLine(130, 470), kScale);
  ASSERT_TRUE(shorter.start && shorter.end);
  EXPECT_DOUBLE_EQ(shorter.start->x(), 110.0);
  EXPECT_DOUBLE_EQ(shorter.end->x(), lastInk + 1.0);
}

TEST(Margins, InkRunningOnOrASheetEdgeIsNoEnd) {
  // The writing goes on past the traced end (a line the tracer split): no end there.
  const LineInkEnds runsOn = lineInkEnds(writtenLine(110, kWidth), tracedLine(100, 400), kScale);
  EXPECT_TRUE(runsOn.start);
  EXPECT_FALSE(runsOn.end);
  // The sheet stops right after the last letter (a burnt edge): no bare parchment, no end.
  GreyImage burnt = writtenLine(110, 490);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 495; x < kWidth; ++x) burnt.mask[std::size_t(y) * kWidth + x] = 0;
  }
  const LineInkEnds edge = lineInkEnds(burnt, tracedLine(100, 490), kScale);
  EXPECT_TRUE(edge.start);
  EXPECT_FALSE(edge.end);
}

// A 300 × 400 mm page of two triangles with uv = the page, and a surface point at (u, v).
struct Page {
  Eigen::MatrixX3i F{{0, 1, 2}, {0, 2, 3}};
  Eigen::MatrixX2d uv{{0, 0}, {300, 0}, {300, 400}, {0, 400}};
  SurfacePoint at(double u, double v) const {
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector2d a = uv.row(F(f, 0)).transpose();
      Eigen::Matrix2d D;
      D << (uv.row(F(f, 1)).transpose() - a), (uv.row(F(f, 2)).transpose() - a);
      const Eigen::Vector2d w = D.inverse() * (Eigen::Vector2d(u, v) - a);
      if (w.minCoeff() >= -1e-12 && w.sum() <= 1 + 1e-12) return {f, Eigen::Vector3d(1 - w.sum(), w.x(), w.y())};
    }
    ADD_FAILURE() << "off the page";
    return {};
  }
};

TEST(Margins, AlignedStartsChainIntoOneVerticalWithoutTheDropCap) {
  const Page page;
  const double xh = 3.4;
  LineEndPoints starts;
  // Ten lines 10 mm apart whose starts drift by 0.1 mm a line (what a first restoration leaves
  // of the shear); the third starts 14 mm in, beside a drop cap; the seventh has no start.
  for (int i = 0; i < 10; ++i) {
    if (i == 6) {
      starts.push_back(std::nullopt);
      continue;
    }
    starts.push_back(page.at(i == 2 ? 54.0 : 40.0 + 0.1 * i, 350.0 - 10.0 * i));
  }
  auto margins = chainAlignedEnds(starts, page.F, page.uv, xh, "m");
  ASSERT_TRUE(margins.isOk()) << margins.error().message;
  ASSERT_EQ(margins->size(), 1u);
  const Vertical& v = margins->front();
  EXPECT_EQ(v.id, "m-1");
  EXPECT_EQ(v.origin, Origin::Automatic);
  ASSERT_EQ(v.points.size(), 8u);
  for (std::size_t k = 0; k < v.points.size(); ++k) {
    const Eigen::Vector2d p = flatPosition(v.points[k], page.F, page.uv);
    EXPECT_TRUE(p.x() > 40.0 - 1e-9 && p.x() < 41.0) << p.x() << ": not one of the margin's starts";
    if (k > 0) {
      EXPECT_LT(p.y(), flatPosition(v.points[k - 1], page.F, page.uv).y()) << "top to bottom";
    }
  }
}

TEST(Margins, AMarginCutByLinesWithoutStartsIsOneVerticalButASlantedRunJoinsNothing) {
  const Page page;
  const double xh = 3.4;  // lines 10 mm apart; single linkage bridges 7 x-heights (one missed line)
  LineEndPoints starts;
  // Twelve lines on one margin, the sixth to eighth without a start (30 mm: three lines).
  for (int i = 0; i < 12; ++i) {
    if (i >= 5 && i <= 7) continue;
    starts.push_back(page.at(40.0 + 0.05 * i, 350.0 - 10.0 * i));
  }
  // Below, three line ends that chain (1.5 mm apart in u, within the tolerance) on a straight
  // line slanted 3 : 20 (a paragraph's ragged last lines), 30 mm under the margin's last start.
  for (int i = 0; i < 3; ++i) starts.push_back(page.at(41.5 + 1.5 * i, 210.0 - 10.0 * i));
  auto margins = chainAlignedEnds(starts, page.F, page.uv, xh, "m");
  ASSERT_TRUE(margins.isOk()) << margins.error().message;
  ASSERT_EQ(margins->size(), 1u);
  ASSERT_EQ(margins->front().points.size(), 9u);
  for (const auto& p : margins->front().points) EXPECT_LT(flatPosition(p, page.F, page.uv).x(), 41.0);
  // Without the bridge, the two pieces of the margin stand alone.
  MarginOptions noBridge;
  noBridge.maxBridge = 0;
  auto pieces = chainAlignedEnds(starts, page.F, page.uv, xh, "m", noBridge);
  ASSERT_TRUE(pieces.isOk());
  EXPECT_EQ(pieces->size(), 2u);
}

TEST(Margins, RaggedEndsAndShortRunsMakeNoMargin) {
  const Page page;
  LineEndPoints ends;
  const double ragged[] = {200, 212, 203, 221, 208, 230, 214, 199};
  for (int i = 0; i < 8; ++i) ends.push_back(page.at(ragged[i], 350.0 - 10.0 * i));
  // Three aligned ends are fewer than a margin needs.
  for (int i = 0; i < 3; ++i) ends.push_back(page.at(250.0, 200.0 - 10.0 * i));
  auto margins = chainAlignedEnds(ends, page.F, page.uv, 3.4, "m");
  ASSERT_TRUE(margins.isOk());
  EXPECT_TRUE(margins->empty());
  EXPECT_EQ(chainAlignedEnds(ends, page.F, page.uv, 0.0, "m").error().code, ErrorCode::BadInput);
  MarginOptions bad;
  bad.minLines = 1;
  EXPECT_EQ(chainAlignedEnds(ends, page.F, page.uv, 3.4, "m", bad).error().code, ErrorCode::BadInput);
}

}  // namespace
}  // namespace recto::restore
