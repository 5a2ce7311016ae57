#include "recto/quality/quality_report.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "recto/mesh/triangle_mesh.h"

namespace recto::quality {
namespace {

Histogram histogram(const std::vector<std::pair<double, double>>& valueArea, double first, double step, int bins) {
  Histogram h;
  for (int i = 0; i <= bins; ++i) h.edges.push_back(first + step * i);
  h.weights.assign(std::size_t(bins), 0.0);
  for (const auto& [value, area] : valueArea) {
    const int bin = std::clamp(int(std::floor((value - first) / step)), 0, bins - 1);
    h.weights[std::size_t(bin)] += area;
  }
  return h;
}

// The value below which `fraction` of the total area lies.
double areaQuantile(std::vector<std::pair<double, double>> valueArea, double fraction, double totalArea) {
  if (valueArea.empty()) return 0.0;
  std::sort(valueArea.begin(), valueArea.end());
  double accumulated = 0;
  for (const auto& [value, area] : valueArea) {
    accumulated += area;
    if (accumulated >= fraction * totalArea) return value;
  }
  return valueArea.back().first;
}

}  // namespace

Status QualityThresholds::Check() const {
  if (!(minimumDpi > 0 && idealDpi >= minimumDpi)) return Error{ErrorCode::BadInput, "thresholds need 0 < minimum ≤ ideal DPI"};
  if (!(passAreaFraction > 0 && passAreaFraction <= 1)) return Error{ErrorCode::BadInput, "pass area fraction must be in (0, 1]"};
  return {};
}

const char* toString(Verdict verdict) {
  switch (verdict) {
    case Verdict::Fail: return "fail";
    case Verdict::Pass: return "pass";
    case Verdict::Ideal: return "ideal";
  }
  return "fail";
}

Eigen::VectorXd vertexAreas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  Eigen::VectorXd area = Eigen::VectorXd::Zero(V.rows());
  const Eigen::VectorXd faces = mesh::faceAreas(V, F);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) area(F(f, k)) += faces(f) / 3.0;
  }
  return area;
}

QualitySummary summarise(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& dpi,
                         const Eigen::VectorXd& anisotropy, const QualityThresholds& thresholds) {
  const Eigen::VectorXd area = vertexAreas(V, F);
  QualitySummary s;
  std::vector<std::pair<double, double>> dpiArea, anisotropyArea;
  double atMinimum = 0, atIdeal = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    if (!std::isfinite(dpi(v))) {
      s.unseenAreaMm2 += area(v);
      continue;
    }
    s.areaMm2 += area(v);
    dpiArea.emplace_back(dpi(v), area(v));
    anisotropyArea.emplace_back(anisotropy(v), area(v));
    if (dpi(v) >= thresholds.minimumDpi) atMinimum += area(v);
    if (dpi(v) >= thresholds.idealDpi) atIdeal += area(v);
  }
  const double total = s.areaMm2 + s.unseenAreaMm2;
  if (total <= 0) return s;
  s.fractionAtMinimum = atMinimum / total;
  s.fractionAtIdeal = atIdeal / total;
  // Unseen area counts as sampled at 0 DPI for the percentile.
  std::vector<std::pair<double, double>> withUnseen = dpiArea;
  if (s.unseenAreaMm2 > 0) withUnseen.emplace_back(0.0, s.unseenAreaMm2);
  s.percentile5Dpi = areaQuantile(withUnseen, 0.05, total);
  s.medianDpi = areaQuantile(dpiArea, 0.5, s.areaMm2);
  s.medianAnisotropy = areaQuantile(anisotropyArea, 0.5, s.areaMm2);
  s.dpiHistogram = histogram(dpiArea, 0.0, 50.0, 24);
  s.anisotropyHistogram = histogram(anisotropyArea, 1.0, 0.25, 16);
  s.verdict = s.fractionAtMinimum < thresholds.passAreaFraction ? Verdict::Fail
              : atIdeal / total >= thresholds.passAreaFraction ? Verdict::Ideal
                                                                : Verdict::Pass;
  return s;
}

}  // namespace recto::quality
