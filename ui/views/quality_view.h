#pragma once
/// The QA view: an MDI document for one quality report folder (quality_files.h's layout).
/// Left, quality.ply in a MeshViewer (DPI field first, anisotropy one choice away); right,
/// the verdict and figures, the area-weighted DPI histogram with marker lines at the book's
/// minimum and ideal DPI, the anisotropy histogram (Qt Charts), and the regions below the
/// minimum. Everything is read from the folder's quality.json, so any report folder opens —
/// one just made by the QA job or one from years ago. "Export PDF…" prints report.html.
#include <QHash>
#include <QString>
#include <QWidget>

#include <filesystem>
#include <vector>

#include "recto/core/result.h"

class QBarSet;
class QChart;
class QChartView;
class QLabel;
class QLineSeries;
class QPushButton;
class QTreeWidget;

namespace recto::ui {

class MeshViewer;

/// An area-weighted histogram as quality.json stores it.
struct QualityHistogram {
  std::vector<double> edges;    ///< bin i covers [edges[i], edges[i+1])
  std::vector<double> areaMm2;  ///< per bin
};

/// One region below the minimum, as quality.json lists it.
struct QualityRegion {
  double areaMm2 = 0, meanDpi = 0, unseenFraction = 0;
  QString kind, place;
};

/// The figures of quality.json's most-weighted camera, and its worst regions.
struct QualityFigures {
  QString verdict;  ///< "pass", "ideal" or "fail"
  double areaMm2 = 0, unseenAreaMm2 = 0;
  double fractionAtMinimum = 0, fractionAtIdeal = 0;
  double percentile5Dpi = 0, medianDpi = 0, medianAnisotropy = 0;
  double minimumDpi = 300, idealDpi = 600, passAreaFraction = 0.95;
  QualityHistogram dpi, anisotropy;
  std::vector<QualityRegion> worst;
  /// Whether the verdict is a pass ("pass" or "ideal").
  [[nodiscard]] bool passed() const { return verdict == QLatin1String("pass") || verdict == QLatin1String("ideal"); }
};

/// Reads `folder`/quality.json; NotFound without it, BadInput naming what is malformed.
Result<QualityFigures> readQualityFigures(const std::filesystem::path& folder);

class QualityView : public QWidget {
  Q_OBJECT
 public:
  explicit QualityView(QWidget* parent = nullptr);

  /// Shows the report in `folder` (quality.json and quality.ply); the error says why not.
  Status load(const std::filesystem::path& folder);
  /// Writes report.html of the shown folder as a one-page PDF (writeReportPdf).
  Status exportPdf(const std::filesystem::path& pdf) const;

  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
  [[nodiscard]] const QualityFigures& figures() const { return figures_; }
  [[nodiscard]] MeshViewer* meshViewer() const { return mesh_; }
  [[nodiscard]] QLabel* verdictLabel() const { return verdict_; }
  [[nodiscard]] QChartView* dpiChartView() const { return dpiChart_; }
  [[nodiscard]] QChartView* anisotropyChartView() const { return anisotropyChart_; }
  /// The bars of the DPI histogram: % of the sheet's area per bin (unseen area counts in the
  /// whole, so the bins at or above the minimum add up to the fraction at the minimum).
  [[nodiscard]] QBarSet* dpiBars() const { return dpiBars_; }
  [[nodiscard]] QBarSet* anisotropyBars() const { return anisotropyBars_; }
  /// The vertical marker lines of the DPI chart (minimum, ideal), in DPI.
  [[nodiscard]] const std::vector<QLineSeries*>& dpiMarkers() const { return dpiMarkers_; }
  [[nodiscard]] QTreeWidget* regions() const { return regions_; }
  /// The figure labels by name: "minimum", "ideal", "percentile5", "median", "area", "anisotropy".
  [[nodiscard]] QLabel* figure(const QString& name) const;

 public slots:
  /// Asks for a file name and exports the PDF there; errors through the ErrorReporter.
  void showExportPdfDialog();

 private:
  void showFigures();
  QChart* histogramChart(const QString& title, const QualityHistogram& histogram, const QString& axisTitle,
                         const QString& labelFormat, double tickInterval, QBarSet** bars,
                         std::vector<QLineSeries*>* markers, const std::vector<std::pair<double, QString>>& lines);

  std::filesystem::path folder_;
  QualityFigures figures_;
  MeshViewer* mesh_;
  QLabel* verdict_;
  QLabel* subtitle_;
  QPushButton* exportPdf_;
  QChartView* dpiChart_;
  QChartView* anisotropyChart_;
  QTreeWidget* regions_;
  QBarSet* dpiBars_ = nullptr;
  QBarSet* anisotropyBars_ = nullptr;
  std::vector<QLineSeries*> dpiMarkers_;
  std::vector<QLineSeries*> noMarkers_;
  QHash<QString, QLabel*> figureLabels_;
  QHash<QString, QLabel*> captionLabels_;
};

}  // namespace recto::ui
