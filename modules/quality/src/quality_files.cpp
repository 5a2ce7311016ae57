#include "recto/quality/quality_files.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

#include "recto/core/durable_file.h"
#include "recto/mesh/mesh_io.h"
#include "recto/quality/effective_dpi.h"
#include "recto/quality/heat_map.h"
#include "recto/quality/histogram_chart.h"

namespace recto::quality {
namespace fs = std::filesystem;
namespace {

nlohmann::json histogramJson(const Histogram& h) { return {{"edges", h.edges}, {"area_mm2", h.weights}}; }

nlohmann::json summaryJson(const QualitySummary& s, const QualityThresholds& t) {
  return {{"area_mm2", s.areaMm2},
          {"unseen_area_mm2", s.unseenAreaMm2},
          {"fraction_at_minimum", s.fractionAtMinimum},
          {"fraction_at_ideal", s.fractionAtIdeal},
          {"percentile5_dpi", s.percentile5Dpi},
          {"median_dpi", s.medianDpi},
          {"median_anisotropy", s.medianAnisotropy},
          {"verdict", toString(s.verdict)},
          {"thresholds", {{"minimum_dpi", t.minimumDpi}, {"ideal_dpi", t.idealDpi}, {"pass_area_fraction", t.passAreaFraction}}},
          {"dpi_histogram", histogramJson(s.dpiHistogram)},
          {"anisotropy_histogram", histogramJson(s.anisotropyHistogram)}};
}

nlohmann::json regionsJson(const std::vector<WorstRegion>& regions) {
  nlohmann::json out = nlohmann::json::array();
  for (const WorstRegion& r : regions) {
    out.push_back({{"area_mm2", r.areaMm2},
                   {"mean_dpi", r.meanDpi},
                   {"unseen_fraction", r.unseenFraction},
                   {"centre_mm", {r.centre.x(), r.centre.y(), r.centre.z()}},
                   {"kind", r.kind},
                   {"place", r.place}});
  }
  return out;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string percent(double fraction) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << fraction * 100.0 << " %";
  return out.str();
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

// One self-contained page (images beside it in the folder) that prints on A4.
std::string reportHtml(const QualityFiles& q, const QualityThresholds& t, const ReportHeader& h) {
  const QualitySummary& s = q.weighted;
  const char* colour = s.verdict == Verdict::Fail ? "#b00020" : s.verdict == Verdict::Ideal ? "#1b5e20" : "#2e7d32";
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escape(h.title) << " — "
       << escape(h.subject) << "</title>\n<style>body{font-family:'DejaVu Sans',sans-serif;margin:2em;max-width:60em}"
       << "table{border-collapse:collapse}td,th{padding:2px 10px;text-align:left;border-bottom:1px solid #ddd}"
       << ".verdict{font-size:1.4em;font-weight:bold;color:" << colour << "}img{max-width:100%}</style></head><body>\n"
       << "<h1>" << escape(h.title) << "</h1>\n<p>" << escape(h.subject) << "<br>Source: " << escape(h.source)
       << "<br>Created " << escape(h.createdUtc) << " by " << escape(h.agent) << "</p>\n"
       << "<p class=\"verdict\">" << (s.verdict == Verdict::Fail ? "FAIL" : s.verdict == Verdict::Ideal ? "PASS (ideal)" : "PASS")
       << "</p>\n<p>A side passes when at least " << percent(t.passAreaFraction) << " of its area is sampled at "
       << fixed(t.minimumDpi, 0) << " DPI or more; it is ideal at " << fixed(t.idealDpi, 0) << " DPI.</p>\n"
       << "<table><tr><th></th><th>most-weighted camera</th><th>best-resolution camera</th></tr>\n"
       << "<tr><td>sheet area</td><td>" << fixed(s.areaMm2 / 100.0, 1) << " cm²</td><td>"
       << fixed(q.sharpest.areaMm2 / 100.0, 1) << " cm²</td></tr>\n"
       << "<tr><td>area no camera sees</td><td>" << fixed(s.unseenAreaMm2 / 100.0, 1) << " cm²</td><td>"
       << fixed(q.sharpest.unseenAreaMm2 / 100.0, 1) << " cm²</td></tr>\n"
       << "<tr><td>area ≥ " << fixed(t.minimumDpi, 0) << " DPI</td><td>" << percent(s.fractionAtMinimum) << "</td><td>"
       << percent(q.sharpest.fractionAtMinimum) << "</td></tr>\n"
       << "<tr><td>area ≥ " << fixed(t.idealDpi, 0) << " DPI</td><td>" << percent(s.fractionAtIdeal) << "</td><td>"
       << percent(q.sharpest.fractionAtIdeal) << "</td></tr>\n"
       << "<tr><td>5th percentile</td><td>" << fixed(s.percentile5Dpi, 0) << " DPI</td><td>"
       << fixed(q.sharpest.percentile5Dpi, 0) << " DPI</td></tr>\n"
       << "<tr><td>median</td><td>" << fixed(s.medianDpi, 0) << " DPI</td><td>" << fixed(q.sharpest.medianDpi, 0)
       << " DPI</td></tr>\n<tr><td>median anisotropy</td><td>" << fixed(s.medianAnisotropy, 2) << "</td><td>"
       << fixed(q.sharpest.medianAnisotropy, 2) << "</td></tr></table>\n";
  html << "<h2>Below " << fixed(t.minimumDpi, 0) << " DPI</h2>\n";
  if (q.worst.empty()) {
    html << "<p>No region of the sheet is below the minimum.</p>\n";
  } else {
    html << "<table><tr><th>where</th><th>kind</th><th>area</th><th>mean DPI</th><th>unseen</th></tr>\n";
    for (const WorstRegion& r : q.worst) {
      html << "<tr><td>" << escape(r.place) << "</td><td>" << escape(r.kind) << "</td><td>" << fixed(r.areaMm2 / 100.0, 1)
           << " cm²</td><td>" << fixed(r.meanDpi, 0) << "</td><td>" << percent(r.unseenFraction) << "</td></tr>\n";
    }
    html << "</table>\n<p>Places refer to the top-down views below; retake close-ups there.</p>\n";
  }
  html << "<h2>Maps</h2>\n<p><img src=\"dpi.png\" alt=\"effective DPI\"></p>\n"
       << "<p><img src=\"anisotropy.png\" alt=\"anisotropy\"></p>\n<h2>Histograms</h2>\n"
       << "<p><img src=\"dpi-histogram.png\" alt=\"DPI histogram\"></p>\n"
       << "<p><img src=\"anisotropy-histogram.png\" alt=\"anisotropy histogram\"></p>\n</body></html>\n";
  return html.str();
}

}  // namespace

Result<QualityFiles> writeQualityFiles(const mesh::TriangleMesh& mesh, const reconstruct::SparseModel& model,
                                       const reconstruct::SeenSheet& seen, double mmPerUnit,
                                       const QualityThresholds& thresholds, const ReportHeader& header,
                                       const fs::path& folder) {
  if (auto s = thresholds.Check(); !s) return s.error();
  if (!(mmPerUnit > 0)) return Error{ErrorCode::BadInput, "millimetres per model unit must be positive"};
  const DpiMaps maps = computeDpiMaps(mesh.V, seen.normals, model.cameras, seen.visibility, seen.views, mmPerUnit);
  const Eigen::MatrixX3d Vmm = mesh.V * mmPerUnit;
  QualityFiles q;
  q.weighted = summarise(Vmm, mesh.F, maps.dpi, maps.anisotropy, thresholds);
  q.sharpest = summarise(Vmm, mesh.F, maps.bestDpi, maps.bestAnisotropy, thresholds);
  q.worst = worstRegions(Vmm, mesh.F, seen.normals, maps.dpi, thresholds.minimumDpi);

  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + folder.string() + ": " + ec.message()};
  mesh::TriangleMesh result;
  result.V = mesh.V;
  result.F = mesh.F;
  result.vertexScalars["dpi"] = maps.dpi;
  result.vertexScalars["anisotropy"] = maps.anisotropy;
  result.vertexScalars["best_dpi"] = maps.bestDpi;
  // COLMAP image id of the most-weighted camera (0 = unseen), as synth's dpi.ply names it.
  Eigen::VectorXd bestImage = Eigen::VectorXd::Zero(mesh.V.rows());
  for (Eigen::Index v = 0; v < bestImage.rows(); ++v) {
    if (maps.camera(v) >= 0) bestImage(v) = model.cameras[std::size_t(maps.camera(v))].imageId;
  }
  result.vertexScalars["best_image"] = bestImage;
  if (auto s = mesh::writePly(folder / "quality.ply", result); !s) return s.error();

  HeatMapOptions dpiScale;
  dpiScale.marks = {thresholds.minimumDpi, thresholds.idealDpi};
  HeatMapOptions anisotropyScale;
  anisotropyScale.minimum = 1.0;
  anisotropyScale.maximum = 4.0;
  anisotropyScale.marks = {2.0};
  anisotropyScale.unit = "";
  HistogramChartOptions dpiChart;
  dpiChart.marks = dpiScale.marks;
  HistogramChartOptions anisotropyChart;
  anisotropyChart.colourMinimum = 1.0;
  anisotropyChart.colourMaximum = 4.0;
  anisotropyChart.marks = {};
  anisotropyChart.title = "Area by anisotropy";
  anisotropyChart.unit = "κ";
  const std::pair<const char*, HeatMapImage> images[] = {
      {"dpi.png", renderHeatMap(mesh.V, mesh.F, seen.normals, maps.dpi, dpiScale)},
      {"anisotropy.png", renderHeatMap(mesh.V, mesh.F, seen.normals, maps.anisotropy, anisotropyScale)},
      {"dpi-histogram.png", renderHistogramChart(q.weighted.dpiHistogram, dpiChart)},
      {"anisotropy-histogram.png", renderHistogramChart(q.weighted.anisotropyHistogram, anisotropyChart)}};
  for (const auto& [name, image] : images) {
    if (auto s = writeHeatMap(folder / name, image); !s) return s.error();
  }

  const nlohmann::json report = {{"source", header.source},
                                 {"cameras", model.cameras.size()},
                                 {"vertices", mesh.V.rows()},
                                 {"mm_per_unit", mmPerUnit},
                                 {"most_weighted_camera", summaryJson(q.weighted, thresholds)},
                                 {"best_resolution_camera", summaryJson(q.sharpest, thresholds)},
                                 {"worst_regions", regionsJson(q.worst)}};
  q.json = report.dump(2);
  if (auto s = writeFileDurably(folder / "quality.json", q.json); !s) return s.error();
  if (auto s = writeFileDurably(folder / "report.html", reportHtml(q, thresholds, header)); !s) return s.error();
  return q;
}

}  // namespace recto::quality
