#include "views/quality_view.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineSeries>
#include <QLocale>
#include <QPushButton>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <numeric>

#include "error_reporter.h"
#include "qt_text.h"
#include "report_pdf.h"
#include "views/mesh_viewer.h"

namespace recto::ui {
namespace {

namespace fs = std::filesystem;

Result<QualityHistogram> readHistogram(const QJsonObject& summary, const char* key) {
  const QJsonObject h = summary.value(QLatin1String(key)).toObject();
  QualityHistogram out;
  for (const QJsonValue& v : h.value(QLatin1String("edges")).toArray()) out.edges.push_back(v.toDouble());
  for (const QJsonValue& v : h.value(QLatin1String("area_mm2")).toArray()) out.areaMm2.push_back(v.toDouble());
  // Bins need uniform edges on both sides: n bins have n + 1 edges.
  if (out.areaMm2.empty() || out.edges.size() != out.areaMm2.size() + 1) {
    return Error{ErrorCode::BadInput, std::string("quality.json: ") + key + " needs one more edge than bins"};
  }
  return out;
}

}  // namespace

Result<QualityFigures> readQualityFigures(const fs::path& folder) {
  const fs::path path = folder / "quality.json";
  QFile file(qs(path));
  if (!file.exists()) return Error{ErrorCode::NotFound, "there is no quality.json in " + folder.string()};
  if (!file.open(QIODevice::ReadOnly))
    return Error{ErrorCode::Io, "cannot read " + path.string() + ": " + ss(file.errorString())};
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
  if (doc.isNull()) return Error{ErrorCode::BadInput, path.string() + " is not JSON: " + ss(parseError.errorString())};
  const QJsonObject root = doc.object();
  const QJsonObject s = root.value(QLatin1String("most_weighted_camera")).toObject();
  if (s.isEmpty()) return Error{ErrorCode::BadInput, path.string() + " has no most_weighted_camera figures"};

  QualityFigures f;
  f.verdict = s.value(QLatin1String("verdict")).toString();
  f.areaMm2 = s.value(QLatin1String("area_mm2")).toDouble();
  f.unseenAreaMm2 = s.value(QLatin1String("unseen_area_mm2")).toDouble();
  f.fractionAtMinimum = s.value(QLatin1String("fraction_at_minimum")).toDouble();
  f.fractionAtIdeal = s.value(QLatin1String("fraction_at_ideal")).toDouble();
  f.percentile5Dpi = s.value(QLatin1String("percentile5_dpi")).toDouble();
  f.medianDpi = s.value(QLatin1String("median_dpi")).toDouble();
  f.medianAnisotropy = s.value(QLatin1String("median_anisotropy")).toDouble();
  const QJsonObject t = s.value(QLatin1String("thresholds")).toObject();
  f.minimumDpi = t.value(QLatin1String("minimum_dpi")).toDouble(300.0);
  f.idealDpi = t.value(QLatin1String("ideal_dpi")).toDouble(600.0);
  f.passAreaFraction = t.value(QLatin1String("pass_area_fraction")).toDouble(0.95);
  auto dpi = readHistogram(s, "dpi_histogram");
  if (!dpi) return dpi.error();
  auto anisotropy = readHistogram(s, "anisotropy_histogram");
  if (!anisotropy) return anisotropy.error();
  f.dpi = std::move(dpi).value();
  f.anisotropy = std::move(anisotropy).value();
  for (const QJsonValue& v : root.value(QLatin1String("worst_regions")).toArray()) {
    const QJsonObject r = v.toObject();
    QualityRegion region;
    region.areaMm2 = r.value(QLatin1String("area_mm2")).toDouble();
    region.meanDpi = r.value(QLatin1String("mean_dpi")).toDouble();
    region.unseenFraction = r.value(QLatin1String("unseen_fraction")).toDouble();
    region.kind = r.value(QLatin1String("kind")).toString();
    region.place = r.value(QLatin1String("place")).toString();
    f.worst.push_back(region);
  }
  return f;
}

QualityView::QualityView(QWidget* parent)
    : QWidget(parent),
      mesh_(new MeshViewer),
      verdict_(new QLabel),
      subtitle_(new QLabel),
      exportPdf_(new QPushButton(tr("Export PDF…"))),
      dpiChart_(new QChartView),
      anisotropyChart_(new QChartView),
      regions_(new QTreeWidget) {
  setObjectName(QStringLiteral("QualityView"));
  verdict_->setObjectName(QStringLiteral("verdict"));
  QFont big = verdict_->font();
  big.setPointSizeF(big.pointSizeF() * 1.8);
  big.setBold(true);
  verdict_->setFont(big);
  subtitle_->setWordWrap(true);
  subtitle_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  exportPdf_->setObjectName(QStringLiteral("exportPdf"));
  exportPdf_->setToolTip(tr("Print report.html as one A4 page"));
  connect(exportPdf_, &QPushButton::clicked, this, &QualityView::showExportPdfDialog);

  auto* head = new QHBoxLayout;
  head->addWidget(verdict_);
  head->addWidget(subtitle_, 1);
  head->addWidget(exportPdf_, 0, Qt::AlignTop);

  auto* form = new QFormLayout;
  form->setLabelAlignment(Qt::AlignRight);
  form->setHorizontalSpacing(12);
  form->setVerticalSpacing(2);
  for (const char* name : {"minimum", "ideal", "percentile5", "median", "anisotropy", "area"}) {
    auto* value = new QLabel;
    value->setObjectName(QLatin1String(name));
    figureLabels_.insert(QLatin1String(name), value);
  }
  // Row captions carry the thresholds, so they are set in showFigures().
  for (const char* name : {"minimum", "ideal", "percentile5", "median", "anisotropy", "area"}) {
    auto* caption = new QLabel;
    captionLabels_.insert(QLatin1String(name), caption);
    form->addRow(caption, figureLabels_.value(QLatin1String(name)));
  }

  for (QChartView* view : {dpiChart_, anisotropyChart_}) {
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(230);
  }
  dpiChart_->setObjectName(QStringLiteral("dpiChart"));
  anisotropyChart_->setObjectName(QStringLiteral("anisotropyChart"));

  regions_->setObjectName(QStringLiteral("worstRegions"));
  regions_->setColumnCount(5);
  regions_->setHeaderLabels({tr("Where"), tr("Kind"), tr("Area"), tr("Mean DPI"), tr("Unseen")});
  regions_->setRootIsDecorated(false);
  regions_->setUniformRowHeights(true);
  regions_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  regions_->header()->setStretchLastSection(false);
  regions_->setMinimumHeight(90);

  auto* regionsTitle = new QLabel;
  regionsTitle->setObjectName(QStringLiteral("regionsTitle"));
  auto* right = new QWidget;
  auto* column = new QVBoxLayout(right);
  column->setContentsMargins(6, 4, 4, 4);
  column->addLayout(head);
  column->addLayout(form);
  column->addWidget(dpiChart_, 3);
  column->addWidget(anisotropyChart_, 2);
  column->addWidget(regionsTitle);
  column->addWidget(regions_, 1);

  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(mesh_);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setChildrenCollapsible(false);
  right->setMinimumWidth(480);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);
}

QLabel* QualityView::figure(const QString& name) const {
  return figureLabels_.value(name);
}

Status QualityView::load(const fs::path& folder) {
  auto figures = readQualityFigures(folder);
  if (!figures) return figures.error();
  if (auto loaded = mesh_->load(folder / "quality.ply"); !loaded) return loaded;
  folder_ = folder;
  figures_ = std::move(figures).value();
  showFigures();
  setWindowTitle(tr("Quality report %1").arg(qs(folder.filename())));
  return {};
}

void QualityView::showFigures() {
  const QualityFigures& f = figures_;
  const QLocale locale;
  const auto percent = [&](double fraction) {
    return locale.toString(fraction * 100.0, 'f', 1) + QStringLiteral(" %");
  };
  const auto dpi = [&](double value) { return tr("%1 DPI").arg(locale.toString(value, 'f', 0)); };

  QString verdict;
  QColor colour;
  if (f.verdict == QLatin1String("ideal")) {
    verdict = tr("PASS (ideal)");
    colour = QColor(0x1b, 0x5e, 0x20);
  } else if (f.verdict == QLatin1String("pass")) {
    verdict = tr("PASS");
    colour = QColor(0x2e, 0x7d, 0x32);
  } else {
    verdict = tr("FAIL");
    colour = QColor(0xb0, 0x00, 0x20);
  }
  verdict_->setText(verdict);
  verdict_->setStyleSheet(QStringLiteral("color: %1").arg(colour.name()));
  subtitle_->setText(tr("A side passes when at least %1 of its area is sampled at %2 or more; it is ideal at %3.")
                         .arg(percent(f.passAreaFraction), dpi(f.minimumDpi), dpi(f.idealDpi)) +
                     QLatin1Char('\n') + QDir::toNativeSeparators(qs(folder_)));

  const auto caption = [&](const QString& name, const QString& text) { captionLabels_.value(name)->setText(text); };
  caption(QStringLiteral("minimum"), tr("Area at ≥ %1:").arg(dpi(f.minimumDpi)));
  caption(QStringLiteral("ideal"), tr("Area at ≥ %1:").arg(dpi(f.idealDpi)));
  caption(QStringLiteral("percentile5"), tr("5th percentile:"));
  caption(QStringLiteral("median"), tr("Median:"));
  caption(QStringLiteral("anisotropy"), tr("Median anisotropy:"));
  caption(QStringLiteral("area"), tr("Sheet area:"));
  figureLabels_.value(QStringLiteral("minimum"))->setText(percent(f.fractionAtMinimum));
  figureLabels_.value(QStringLiteral("ideal"))->setText(percent(f.fractionAtIdeal));
  figureLabels_.value(QStringLiteral("percentile5"))->setText(dpi(f.percentile5Dpi));
  figureLabels_.value(QStringLiteral("median"))->setText(dpi(f.medianDpi));
  figureLabels_.value(QStringLiteral("anisotropy"))->setText(locale.toString(f.medianAnisotropy, 'f', 2));
  figureLabels_.value(QStringLiteral("area"))
      ->setText(tr("%1 cm², of which %2 cm² seen by no camera")
                    .arg(locale.toString((f.areaMm2 + f.unseenAreaMm2) / 100.0, 'f', 1),
                         locale.toString(f.unseenAreaMm2 / 100.0, 'f', 1)));

  QChart* old = dpiChart_->chart();
  dpiMarkers_.clear();
  dpiChart_->setChart(histogramChart(
      tr("Sheet area by effective DPI"), f.dpi, tr("effective DPI (the last bar holds all above)"),
      QStringLiteral("%.0f"), 100.0, &dpiBars_, &dpiMarkers_,
      {{f.minimumDpi, tr("minimum %1").arg(dpi(f.minimumDpi))}, {f.idealDpi, tr("ideal %1").arg(dpi(f.idealDpi))}}));
  delete old;
  old = anisotropyChart_->chart();
  noMarkers_.clear();
  anisotropyChart_->setChart(
      histogramChart(tr("Sheet area by anisotropy"), f.anisotropy,
                     tr("anisotropy (1 = square pixels on the sheet; the last bar holds all above)"),
                     QStringLiteral("%.1f"), 0.5, &anisotropyBars_, &noMarkers_, {}));
  delete old;

  if (auto* title = findChild<QLabel*>(QStringLiteral("regionsTitle"))) {
    title->setText(tr("Regions below %1 (retake close-ups there):").arg(dpi(f.minimumDpi)));
  }
  regions_->clear();
  if (f.worst.empty()) {
    auto* none = new QTreeWidgetItem(regions_);
    none->setText(0, tr("No region of the sheet is below the minimum."));
    none->setFirstColumnSpanned(true);
  }
  for (const QualityRegion& r : f.worst) {
    auto* item = new QTreeWidgetItem(regions_);
    item->setText(0, r.place);
    item->setText(1, r.kind);
    item->setText(2, tr("%1 cm²").arg(locale.toString(r.areaMm2 / 100.0, 'f', 1)));
    item->setText(3, locale.toString(r.meanDpi, 'f', 0));
    item->setText(4, percent(r.unseenFraction));
    for (int c = 2; c < 5; ++c) item->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
  }
}

QChart* QualityView::histogramChart(const QString& title, const QualityHistogram& histogram, const QString& axisTitle,
                                    const QString& labelFormat, double tickInterval, QBarSet** bars,
                                    std::vector<QLineSeries*>* markers,
                                    const std::vector<std::pair<double, QString>>& lines) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->setBackgroundRoundness(0);
  // Shares of the whole sheet, unseen area included, as quality.json's fractions count it.
  const double total = figures_.areaMm2 + figures_.unseenAreaMm2;
  auto* set = new QBarSet(tr("share of the sheet's area"));
  set->setColor(QColor(0x3b, 0x6e, 0xa8));
  set->setBorderColor(QColor(0x3b, 0x6e, 0xa8).darker(130));
  double highest = 0;
  QStringList categories;
  for (std::size_t i = 0; i < histogram.areaMm2.size(); ++i) {
    const double share = total > 0 ? 100.0 * histogram.areaMm2[i] / total : 0.0;
    set->append(share);
    highest = std::max(highest, share);
    categories << QString::number(histogram.edges[i]);
  }
  auto* series = new QBarSeries;
  series->append(set);
  series->setBarWidth(0.92);
  chart->addSeries(series);
  *bars = set;

  // Bars sit on category slots; a hidden category axis places them, and a value axis over
  // the same span (uniform bins) carries the scale in the field's units and the marker lines.
  auto* places = new QBarCategoryAxis;
  places->append(categories);
  places->setVisible(false);
  chart->addAxis(places, Qt::AlignBottom);
  series->attachAxis(places);
  auto* x = new QValueAxis;
  x->setRange(histogram.edges.front(), histogram.edges.back());
  x->setTickType(QValueAxis::TicksDynamic);
  x->setTickAnchor(histogram.edges.front());
  x->setTickInterval(tickInterval);
  x->setLabelFormat(labelFormat);
  x->setTitleText(axisTitle);
  x->setGridLineVisible(false);
  chart->addAxis(x, Qt::AlignBottom);
  auto* y = new QValueAxis;
  y->setRange(0.0, std::min(100.0, std::max(1.0, highest * 1.1)));
  y->applyNiceNumbers();
  y->setLabelFormat(QStringLiteral("%.0f"));
  y->setTitleText(tr("% of area"));
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(y);

  const QColor colours[] = {QColor(0xc8, 0x32, 0x2b), QColor(0x2e, 0x7d, 0x32)};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto* line = new QLineSeries;
    line->setName(lines[i].second);
    line->append(lines[i].first, 0.0);
    line->append(lines[i].first, y->max());
    QPen pen(colours[i % 2], 2.0, Qt::DashLine);
    line->setPen(pen);
    chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
    markers->push_back(line);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setVisible(true);
  return chart;
}

Status QualityView::exportPdf(const fs::path& pdf) const {
  if (folder_.empty()) return Error{ErrorCode::NotFound, "no quality report is shown"};
  return writeReportPdf(folder_ / "report.html", pdf);
}

void QualityView::showExportPdfDialog() {
  if (folder_.empty()) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Export QA report as PDF"), qs(folder_ / "report.pdf"),
                                                    tr("PDF documents (*.pdf)"));
  if (path.isEmpty()) return;
  if (auto written = exportPdf(toPath(path)); !written) {
    showError(this, tr("Cannot export %1").arg(QFileInfo(path).fileName()), qs(written.error().message));
  }
}

}  // namespace recto::ui
