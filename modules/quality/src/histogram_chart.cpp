#include "recto/quality/histogram_chart.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace recto::quality {
namespace {

void fill(HeatMapImage& img, int x0, int y0, int x1, int y1, const std::array<std::uint8_t, 3>& colour) {
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      std::copy(colour.begin(), colour.end(), img.rgb.begin() + (std::ptrdiff_t(y) * img.width + x) * 3);
    }
  }
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

HeatMapImage renderHistogramChart(const Histogram& histogram, const HistogramChartOptions& options) {
  HeatMapImage img;
  img.width = options.width;
  img.height = options.height;
  img.rgb.assign(std::size_t(img.width) * img.height * 3, 255);
  const int left = 70, right = img.width - 20, top = 40, bottom = img.height - 50;
  img.labels.push_back({left, 24, options.title});
  const std::size_t bins = histogram.weights.size();
  if (bins == 0 || histogram.edges.size() != bins + 1) return img;
  // Bars over value; the open last bin is drawn one bin wide past the last edge.
  const double lo = histogram.edges.front();
  const double step = histogram.edges[1] - histogram.edges[0];
  const double hi = histogram.edges.back() + step;
  const auto xOf = [&](double v) { return left + int(std::lround((v - lo) / (hi - lo) * (right - left))); };
  const double peak = std::max(1e-9, *std::max_element(histogram.weights.begin(), histogram.weights.end()));
  const double peakCm2 = peak / 100.0;
  for (std::size_t b = 0; b < bins; ++b) {
    const double from = histogram.edges[b];
    const double to = b + 1 < bins ? histogram.edges[b + 1] : histogram.edges[b] + step;
    const int h = int(std::lround(histogram.weights[b] / peak * (bottom - top)));
    const double t = ((from + to) / 2 - options.colourMinimum) / (options.colourMaximum - options.colourMinimum);
    fill(img, xOf(from) + 1, bottom - h, xOf(to), bottom, colourMap(t));
  }
  fill(img, left, bottom, right, bottom + 1, {0, 0, 0});  // value axis
  fill(img, left - 1, top, left, bottom, {0, 0, 0});      // area axis
  for (double mark : options.marks) {
    if (mark < lo || mark > hi) continue;
    fill(img, xOf(mark) - 1, top, xOf(mark) + 1, bottom, {200, 30, 30});
    img.labels.push_back({xOf(mark) + 4, top + 14, number(mark)});
  }
  for (double v = lo; v <= hi + 1e-9; v += (hi - lo) / 6) {
    img.labels.push_back({xOf(v) - 10, bottom + 22, number(std::round(v * 100) / 100)});
  }
  img.labels.push_back({right - 60, bottom + 44, options.unit});
  img.labels.push_back({4, top + 10, number(std::round(peakCm2 * 10) / 10)});
  img.labels.push_back({4, top + 30, "cm²"});
  img.labels.push_back({4, bottom, "0"});
  return img;
}

}  // namespace recto::quality
