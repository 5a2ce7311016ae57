#pragma once
/// Pictures of per-vertex quality values: a top-down raster of the sheet coloured by value on
/// a fixed scale (so sides are comparable), with a legend, using a perceptually ordered colour
/// map (lightness rising linearly in CIELAB from dark blue through green to pale yellow).
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::quality {

/// sRGB colour of t ∈ [0, 1] on Recto's colour map; values outside are clamped.
std::array<std::uint8_t, 3> colourMap(double t);

/// Options of renderHeatMap.
struct HeatMapOptions {
  double minimum = 0.0;      ///< value at the bottom of the scale (default 0 DPI)
  double maximum = 900.0;    ///< value at the top (default 900 DPI)
  std::vector<double> marks = {300.0, 600.0};  ///< values marked on the legend (thresholds)
  std::string unit = "DPI";  ///< legend unit
  int longSide = 1200;       ///< pixels along the sheet's longer side
  [[nodiscard]] Status Check() const;
};

/// An RGB raster, rows top to bottom.
struct HeatMapImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width × height × 3
  /// Legend labels to draw when written: pixel position (x, baseline y) and text.
  struct Label {
    int x = 0, y = 0;
    std::string text;
  };
  std::vector<Label> labels;
};

/// Rasterises the mesh seen from above its best-fit plane (the side the normals N face), each
/// pixel coloured by the barycentric interpolation of `values` (NaN = unseen, drawn grey); the
/// surface nearest the viewer wins where the sheet overlaps itself. A legend strip with the
/// scale and marks is drawn below.
HeatMapImage renderHeatMap(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& N,
                           const Eigen::VectorXd& values, const HeatMapOptions& options);

/// Writes a heat map as PNG (through a temporary file), with its legend labels in DejaVu Sans
/// (fonts-dejavu-core); without that font the labels are left out and the ramp stays.
Status writeHeatMap(const std::filesystem::path& path, const HeatMapImage& image);

}  // namespace recto::quality
