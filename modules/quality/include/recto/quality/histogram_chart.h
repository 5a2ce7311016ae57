#pragma once
/// A histogram as a bar chart image (area per bin, in cm²), bars coloured on the heat maps'
/// fixed scale and the thresholds drawn as vertical lines, for the report and the CLI.
#include <string>
#include <vector>

#include "recto/quality/heat_map.h"
#include "recto/quality/quality_report.h"

namespace recto::quality {

struct HistogramChartOptions {
  double colourMinimum = 0.0;    ///< value at the bottom of the colour scale (as the heat map)
  double colourMaximum = 900.0;  ///< value at its top
  std::vector<double> marks = {300.0, 600.0};  ///< threshold lines
  std::string title = "Area by effective DPI";
  std::string unit = "DPI";
  int width = 900;
  int height = 360;
};

/// Renders `histogram` (its last bin is open above and drawn as one more bar).
HeatMapImage renderHistogramChart(const Histogram& histogram, const HistogramChartOptions& options);

}  // namespace recto::quality
