#pragma once
/// Per-side figures an archivist reads: area-weighted DPI and anisotropy histograms, the share
/// of the sheet at or above 300 and 600 DPI, the 5th-percentile DPI, and a pass/fail verdict
/// against thresholds the book sets.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::quality {

/// Thresholds of the verdict (per book).
struct QualityThresholds {
  double minimumDpi = 300.0;         ///< archival minimum
  double idealDpi = 600.0;           ///< archival ideal
  double passAreaFraction = 0.95;    ///< share of area that must reach minimumDpi to pass
  [[nodiscard]] Status Check() const;
};

/// A histogram over fixed bins, weighted by area (mm²).
struct Histogram {
  std::vector<double> edges;   ///< bins[i] covers [edges[i], edges[i+1]); last bin open above
  std::vector<double> weights; ///< area per bin, mm²
};

enum class Verdict { Fail, Pass, Ideal };
const char* toString(Verdict verdict);

struct QualitySummary {
  double areaMm2 = 0.0;          ///< sheet area with a camera
  double unseenAreaMm2 = 0.0;    ///< area no camera sees
  double fractionAtMinimum = 0;  ///< share of the whole area ≥ minimumDpi (unseen counts as below)
  double fractionAtIdeal = 0;    ///< share ≥ idealDpi
  double percentile5Dpi = 0;     ///< 5 % of the area is sampled below this
  double medianDpi = 0;
  double medianAnisotropy = 0;
  Histogram dpiHistogram;          ///< 50-DPI bins from 0 to 1200
  Histogram anisotropyHistogram;   ///< 0.25 bins from 1 to 5
  Verdict verdict = Verdict::Fail;
};

/// Summarises per-vertex DPI and anisotropy (NaN = unseen) over a mesh, weighting each vertex
/// by a third of its incident triangles' area (V in mm).
QualitySummary summarise(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& dpi,
                         const Eigen::VectorXd& anisotropy, const QualityThresholds& thresholds);

/// Area per vertex: a third of the area of each incident triangle.
Eigen::VectorXd vertexAreas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

}  // namespace recto::quality
