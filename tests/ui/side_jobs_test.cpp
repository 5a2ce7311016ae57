// Side jobs in the workstation (issues 5–7, GUI): the QA view on a real quality folder shows
// exactly quality.json's figures; Assess Quality run from the Side menu through the
// SideJobsController ends with the side's status and the Jobs dock's row as quality.json says;
// a cancelled job leaves a consistent book (recto-cli fsck); a failing one says why and
// changes nothing; the report prints as a one-page PDF, also from `recto --report-pdf`.
//
// The folio is a synthetic one (`recto-cli synth`); the book's "reconstruction" is its truth:
// the true sheet mesh and the true camera poses. The cameras get 30× the pixels of the
// rendered 400-px photographs (same poses, same field of view), which scales every effective
// DPI by 30, so the sheet's DPI spreads across the 300 and 600 marks and the histogram's sums
// above them are not trivially zero. No photograph is rendered at that size: QA needs none.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QImageReader>
#include <QLabel>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QTreeWidget>

#include <QBarSet>
#include <QChartView>
#include <QLineSeries>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <memory>

#include "book_session.h"
#include "command_line.h"
#include "docks/catalogue_dock.h"
#include "docks/jobs_dock.h"
#include "main_window.h"
#include "models/catalogue_model.h"
#include "models/status_icons.h"
#include "recto/db/book.h"
#include "recto/jobs/quality_job.h"
#include "recto/reconstruct/colmap_model.h"
#include "report_pdf.h"
#include "side_jobs_controller.h"
#include "test_support.h"
#include "ui_test_support.h"
#include "views/image_view.h"
#include "views/mesh_viewer.h"
#include "views/quality_view.h"

using namespace recto;
using recto::test::closeMessageBoxes;
using recto::test::waitUntil;
namespace fs = std::filesystem;

namespace {

/// Factor on the cameras' pixel count per axis (see the file comment).
constexpr double kPixelScale = 30.0;

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// Whether windows with the 3D view may be shown: its QOpenGLWidget needs OpenGL, which the
/// offscreen platform lacks (it runs under Xvfb as xcb). Offscreen runs test the same logic
/// on windows that are never shown.
bool canRender() {
  return QGuiApplication::platformName() == QLatin1String("xcb");
}

/// Shows `widget` where it can be rendered.
bool showIfPossible(QWidget& widget) {
  if (!canRender()) return true;
  widget.show();
  return QTest::qWaitForWindowExposed(&widget);
}

QString screenshotDir() {
  return QStringLiteral(RECTO_SCREENSHOT_DIR);
}

void saveScreenshot(QWidget* widget, const QString& name) {
  if (!canRender()) return;
  QDir().mkpath(screenshotDir());
  const QString path = screenshotDir() + QLatin1Char('/') + name;
  QVERIFY2(widget->grab().save(path), qPrintable(path));
  qInfo("screenshot: %s", qPrintable(path));
}

/// Number of page objects in a PDF: "/Type /Page" not followed by "s" (which is /Pages).
int pdfPages(const std::string& pdf) {
  int pages = 0;
  for (std::size_t at = pdf.find("/Type /Page"); at != std::string::npos; at = pdf.find("/Type /Page", at + 1)) {
    if (at + 11 >= pdf.size() || pdf[at + 11] != 's') ++pages;
  }
  return pages;
}

}  // namespace

class SideJobsTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void cleanupTestCase();
  void cleanup() { closeMessageBoxes(); }
  void qualityViewShowsQualityJson();
  void assessQualityFromTheSideMenu();
  void cancelLeavesTheBookConsistent_data();
  void cancelLeavesTheBookConsistent();
  void failureIsReportedAndChangesNothing();
  void restoreShowsTheFlattenedImage();
  void reportPdfIsOneA4Page();

 private:
  /// A new book with folio A1 whose side A1r has the truth as its newest reconstruction.
  fs::path makeBook(const std::string& name);
  fs::path truth() const { return folio_->path() / "set" / "truth"; }

  std::unique_ptr<test::TempDir> folio_;
  std::unique_ptr<test::TempDir> books_;
  reconstruct::SparseModel rig_;
};

void SideJobsTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QApplication::setOrganizationName(QStringLiteral("Recto"));
  QApplication::setApplicationName(QStringLiteral("RectoSideJobsTest"));
  folio_ = std::make_unique<test::TempDir>();
  books_ = std::make_unique<test::TempDir>();
  // --dpi 50: the page texture only colours the photographs, which QA does not read.
  const auto synth = test::runProcess(
      test::rectoCli(), {"synth", "--preset", "shrunk", "--seed", "4", "--images", "8", "--width", "400", "--dpi", "50",
                         "--triangles", "4000", "--out", (folio_->path() / "set").string()});
  QVERIFY2(synth.exitCode == 0, synth.err.c_str());
  auto model = reconstruct::readColmapModel(truth());
  QVERIFY(model.isOk());
  rig_ = std::move(model).value();
  for (reconstruct::Camera& camera : rig_.cameras) {
    reconstruct::Intrinsics& k = camera.intrinsics;
    k.width = int(k.width * kPixelScale);
    k.height = int(k.height * kPixelScale);
    // f, cx, cy (and fx, fy) are in pixels; distortion coefficients are not.
    const int pixelParams =
        k.model == reconstruct::CameraModel::Pinhole || k.model == reconstruct::CameraModel::OpenCV ? 4 : 3;
    for (int i = 0; i < pixelParams; ++i) k.params[std::size_t(i)] *= kPixelScale;
  }
}

void SideJobsTest::cleanupTestCase() {
  books_.reset();
  folio_.reset();
}

fs::path SideJobsTest::makeBook(const std::string& name) {
  const fs::path root = books_->path() / (name + ".recto");
  db::BookInfo info;
  info.title = "Synthetic folio (" + name + ")";
  auto book = db::Book::create(root, info);
  if (!book) return {};
  db::Catalogue& catalogue = (*book)->catalogue();
  if (!catalogue.addFolio("A1")) return {};
  const std::string run = "derived/A1r/reconstruction-truth";
  const fs::path folder = (*book)->resolve(run);
  fs::create_directories(folder / "mesh");
  fs::copy_file(truth() / "mesh.ply", folder / "mesh" / "sheet.ply");
  // The textured sheet a reconstruction ends with: the truth's, for Restore.
  fs::create_directories(folder / "texture");
  for (const char* file : {"folio.obj", "folio.mtl", "folio.png"})
    fs::copy_file(truth() / file, folder / "texture" / file);
  if (!reconstruct::writeColmapModelText(folder / "sparse", rig_)) return {};
  db::ReconstructionRecord record;
  record.sideId = catalogue.findSide("A1r")->id;
  record.folder = run;
  record.images = record.registeredImages = int(rig_.cameras.size());
  catalogue.addReconstruction(record, {});
  catalogue.setSideStatus(record.sideId, db::SideStatus::Reconstructed);
  return root;
}

void SideJobsTest::qualityViewShowsQualityJson() {
  const fs::path root = makeBook("view");
  QVERIFY(!root.empty());
  fs::path folder;
  {
    auto book = db::Book::open(root);
    QVERIFY(book.isOk());
    auto qa = jobs::assessSideQuality(**book, "A1r");
    QVERIFY2(qa.isOk(), qa.isOk() ? "" : qa.error().message.c_str());
    folder = qa->folder;
  }
  const nlohmann::json json = readJson(folder / "quality.json");
  const nlohmann::json& s = json["most_weighted_camera"];

  ui::QualityView view;
  view.resize(1500, 900);
  QVERIFY(view.load(folder).isOk());
  QVERIFY(showIfPossible(view));

  // The bars are shares of the whole sheet: those at or above a threshold add up to the
  // fraction at that threshold, and all of them to the seen share.
  const double minimum = s["thresholds"]["minimum_dpi"].get<double>();
  const double ideal = s["thresholds"]["ideal_dpi"].get<double>();
  QCOMPARE(minimum, 300.0);
  QCOMPARE(ideal, 600.0);
  const auto edges = s["dpi_histogram"]["edges"].get<std::vector<double>>();
  QBarSet* bars = view.dpiBars();
  QVERIFY(bars != nullptr);
  QCOMPARE(std::size_t(bars->count()), edges.size() - 1);
  double all = 0, atMinimum = 0, atIdeal = 0;
  for (int i = 0; i < bars->count(); ++i) {
    all += bars->at(i);
    if (edges[std::size_t(i)] >= minimum) atMinimum += bars->at(i);
    if (edges[std::size_t(i)] >= ideal) atIdeal += bars->at(i);
  }
  const double area = s["area_mm2"].get<double>(), unseen = s["unseen_area_mm2"].get<double>();
  QVERIFY(qAbs(atMinimum - 100.0 * s["fraction_at_minimum"].get<double>()) < 1e-9);
  QVERIFY(qAbs(atIdeal - 100.0 * s["fraction_at_ideal"].get<double>()) < 1e-9);
  QVERIFY(qAbs(all - 100.0 * area / (area + unseen)) < 1e-9);
  QVERIFY2(atMinimum > 1.0 && atMinimum < 99.9, "the rig spreads the sheet across the minimum");
  double anisotropy = 0;
  for (int i = 0; i < view.anisotropyBars()->count(); ++i) anisotropy += view.anisotropyBars()->at(i);
  QVERIFY(qAbs(anisotropy - all) < 1e-9);

  // Vertical marker lines at the book's minimum and ideal DPI.
  QCOMPARE(int(view.dpiMarkers().size()), 2);
  for (int i = 0; i < 2; ++i) {
    const QList<QPointF> points = view.dpiMarkers()[std::size_t(i)]->points();
    QCOMPARE(points.size(), 2);
    QCOMPARE(points[0].x(), i == 0 ? 300.0 : 600.0);
    QCOMPARE(points[1].x(), points[0].x());
    QVERIFY(points[1].y() > points[0].y());
  }

  // Verdict and figures as quality.json says.
  const std::string verdict = s["verdict"].get<std::string>();
  QCOMPARE(view.verdictLabel()->text(), verdict == "fail"    ? QStringLiteral("FAIL")
                                        : verdict == "ideal" ? QStringLiteral("PASS (ideal)")
                                                             : QStringLiteral("PASS"));
  QCOMPARE(view.figure(QStringLiteral("minimum"))->text(),
           QLocale().toString(100.0 * s["fraction_at_minimum"].get<double>(), 'f', 1) + QStringLiteral(" %"));
  QVERIFY(view.figure(QStringLiteral("median"))
              ->text()
              .contains(QLocale().toString(s["median_dpi"].get<double>(), 'f', 0)));

  // Worst regions: one row each, with quality.json's location words.
  const nlohmann::json& regions = json["worst_regions"];
  QCOMPARE(view.regions()->topLevelItemCount(), std::max(1, int(regions.size())));
  for (std::size_t i = 0; i < regions.size(); ++i) {
    QCOMPARE(view.regions()->topLevelItem(int(i))->text(0), QString::fromStdString(regions[i]["place"]));
    QCOMPARE(view.regions()->topLevelItem(int(i))->text(1), QString::fromStdString(regions[i]["kind"]));
  }

  // The 3D view opens on DPI and offers anisotropy.
  QCOMPARE(view.meshViewer()->colouring()->currentText(), QStringLiteral("dpi"));
  const int anisotropyIndex = view.meshViewer()->colouring()->findText(QStringLiteral("anisotropy"));
  QVERIFY(anisotropyIndex >= 0);
  view.meshViewer()->colouring()->setCurrentIndex(anisotropyIndex);
  view.meshViewer()->colouring()->setCurrentIndex(view.meshViewer()->colouring()->findText(QStringLiteral("dpi")));
  QTest::qWait(200);
  saveScreenshot(&view, QStringLiteral("qa-view.png"));

  // Any folder opens; one without quality.json says so.
  ui::QualityView empty;
  const Status missing = empty.load(books_->path());
  QVERIFY(!missing.isOk());
  QCOMPARE(missing.error().code, ErrorCode::NotFound);
}

void SideJobsTest::assessQualityFromTheSideMenu() {
  const fs::path root = makeBook("menu");
  QVERIFY(!root.empty());
  ui::MainWindow window;
  window.resize(1500, 950);
  QVERIFY(showIfPossible(window));
  QVERIFY(window.openBook(QString::fromStdString(root.string())));
  db::Catalogue& catalogue = window.session()->catalogue();
  const db::RowId a1r = catalogue.findSide("A1r")->id;
  ui::CatalogueModel* model = window.catalogueDock()->model();
  QVERIFY(waitUntil(model, &ui::CatalogueModel::refreshed, [&] { return model->indexOfSide(a1r).isValid(); }));

  QAction* assess = window.action(QStringLiteral("assessQuality"));
  QVERIFY(!assess->isEnabled());  // nothing selected
  window.catalogueDock()->selectSide(a1r);
  QVERIFY(assess->isEnabled());
  QCOMPARE(assess->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Q));
  QCOMPARE(window.action(QStringLiteral("reconstruct"))->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_R));

  ui::SideJobsController* controller = window.sideJobs();
  QVERIFY(controller != nullptr);
  QSignalSpy finished(controller, &ui::SideJobsController::jobFinished);
  bool grabbed = false;
  // The Jobs dock with its row running, captured on the first progress report (the job is
  // still running then: its end is delivered after this event).
  connect(controller, &ui::SideJobsController::jobStarted, this, [&](ui::SideJob* started) {
    connect(started, &ui::SideJob::progressChanged, this, [&, started] {
      if (grabbed || !started->isRunning()) return;
      grabbed = true;
      window.jobsDock()->raise();
      QCOMPARE(window.jobsDock()->text(0, ui::JobsDock::StatusColumn), QStringLiteral("running"));
      saveScreenshot(&window, QStringLiteral("jobs-dock.png"));
    });
  });
  assess->trigger();
  QCOMPARE(controller->jobs().size(), 1);
  ui::SideJob* job = controller->jobs().first();
  QVERIFY(job->isRunning());
  QVERIFY(!assess->isEnabled());  // one job per side
  QVERIFY(controller->start(a1r, ui::SideJobKind::Reconstruct) == nullptr);
  ui::JobsDock* dock = window.jobsDock();
  QCOMPARE(dock->rowCount(), 1);
  QCOMPARE(dock->text(0, ui::JobsDock::SideColumn), QStringLiteral("A1r"));
  QCOMPARE(dock->text(0, ui::JobsDock::KindColumn), ui::sideJobKindName(ui::SideJobKind::AssessQuality));

  QVERIFY(finished.wait(60000));
  QCOMPARE(job->state(), ui::SideJobState::Done);
  QVERIFY(grabbed);
  const fs::path folder = job->outcome().result;
  const std::string verdict = readJson(folder / "quality.json")["most_weighted_camera"]["verdict"];
  const db::SideStatus expected = verdict == "fail" ? db::SideStatus::QaFailed : db::SideStatus::QaPassed;
  QCOMPARE(catalogue.side(a1r)->status, expected);
  QCOMPARE(int(catalogue.qualityReports(a1r).size()), 1);
  QCOMPARE(dock->text(0, ui::JobsDock::StatusColumn), QStringLiteral("done"));
  QCOMPARE(dock->progressBar(0)->value(), 1000);
  QVERIFY(!dock->cancelButton(0)->isEnabled());
  QVERIFY(assess->isEnabled());
  // The catalogue shows the new status (the icon follows the status role).
  QVERIFY(waitUntil(model, &ui::CatalogueModel::refreshed, [&] {
    return model->indexOfSide(a1r).data(ui::CatalogueModel::StatusRole).toInt() == int(expected);
  }));
  QCOMPARE(model->indexOfSide(a1r).data(Qt::DecorationRole).value<QIcon>().cacheKey(),
           ui::statusIcon(expected).cacheKey());
  QVERIFY(ui::statusIcon(db::SideStatus::QaPassed).cacheKey() != ui::statusIcon(db::SideStatus::QaFailed).cacheKey());
  // The QA view of the new report is open.
  ui::QualityView* shown = nullptr;
  for (QMdiSubWindow* sub : window.mdiArea()->subWindowList()) {
    if (auto* view = qobject_cast<ui::QualityView*>(sub->widget()); view && view->folder() == folder) shown = view;
  }
  QVERIFY(shown != nullptr);
  QCOMPARE(shown->figures().verdict, QString::fromStdString(verdict));

  dock->clearButton()->click();
  QCOMPARE(dock->rowCount(), 0);
  QVERIFY(controller->jobs().isEmpty());
}

void SideJobsTest::cancelLeavesTheBookConsistent_data() {
  QTest::addColumn<bool>("whileRunning");
  QTest::newRow("at once") << false;                   // usually before the worker starts
  QTest::newRow("on the first progress report") << true;  // usually inside the job's loop
}

void SideJobsTest::cancelLeavesTheBookConsistent() {
  QFETCH(bool, whileRunning);
  const fs::path root = makeBook(whileRunning ? "cancel-running" : "cancel-at-once");
  QVERIFY(!root.empty());
  {
    ui::MainWindow window;
    QVERIFY(showIfPossible(window));
    QVERIFY(window.openBook(QString::fromStdString(root.string())));
    db::Catalogue& catalogue = window.session()->catalogue();
    const db::RowId a1r = catalogue.findSide("A1r")->id;
    ui::SideJob* job = window.runSideJob(a1r, ui::SideJobKind::AssessQuality);
    QVERIFY(job != nullptr);
    QSignalSpy finished(job, &ui::SideJob::finished);
    QPushButton* cancel = window.jobsDock()->cancelButton(0);
    QVERIFY(cancel && cancel->isEnabled());
    if (whileRunning) {
      connect(job, &ui::SideJob::progressChanged, cancel, &QPushButton::click);
    } else {
      cancel->click();
      QVERIFY(job->cancelRequested());
      QVERIFY(!cancel->isEnabled());
    }
    QVERIFY(finished.wait(60000));
    const QString shown = window.jobsDock()->text(0, ui::JobsDock::StatusColumn);
    qInfo("the cancelled job ended as: %s", qPrintable(shown));
    const std::vector<db::QualityReportRecord> reports = catalogue.qualityReports(a1r);
    if (job->state() == ui::SideJobState::Cancelled) {
      // Stopped: nothing recorded, the side as it was.
      QCOMPARE(shown, QStringLiteral("cancelled"));
      QVERIFY(reports.empty());
      QCOMPARE(catalogue.side(a1r)->status, db::SideStatus::Reconstructed);
    } else {
      // It finished before it saw the request: recorded completely.
      QCOMPARE(job->state(), ui::SideJobState::Done);
      QCOMPARE(shown, QStringLiteral("done"));
      QCOMPARE(int(reports.size()), 1);
      QCOMPARE(catalogue.side(a1r)->status,
               reports[0].verdict == "fail" ? db::SideStatus::QaFailed : db::SideStatus::QaPassed);
    }
    for (QWidget* widget : QApplication::topLevelWidgets()) {
      auto* box = qobject_cast<QMessageBox*>(widget);
      QVERIFY2(!(box && box->isVisible()), "a cancel is not an error");
    }
    window.closeBook();  // releases the book's lock for fsck
  }
  const auto fsck = test::runProcess(test::rectoCli(), {"fsck", root.string(), "--json"});
  QVERIFY2(fsck.exitCode == 0, (fsck.out + fsck.err).c_str());
}

void SideJobsTest::failureIsReportedAndChangesNothing() {
  const fs::path root = makeBook("failure");
  QVERIFY(!root.empty());
  ui::MainWindow window;
  QVERIFY(showIfPossible(window));
  QVERIFY(window.openBook(QString::fromStdString(root.string())));
  db::Catalogue& catalogue = window.session()->catalogue();
  const db::RowId a1v = catalogue.findSide("A1v")->id;  // no reconstruction
  const db::SideStatus before = catalogue.side(a1v)->status;
  QSignalSpy errors(window.session(), &ui::BookSession::errorOccurred);
  ui::SideJob* job = window.runSideJob(a1v, ui::SideJobKind::AssessQuality);
  QVERIFY(job != nullptr);
  QSignalSpy finished(job, &ui::SideJob::finished);
  QVERIFY(finished.wait(60000));
  QCOMPARE(job->state(), ui::SideJobState::Failed);
  QCOMPARE(window.jobsDock()->text(0, ui::JobsDock::StatusColumn), QStringLiteral("failed"));
  QVERIFY(window.jobsDock()->text(0, ui::JobsDock::StepColumn).contains(QStringLiteral("no reconstruction")));
  QCOMPARE(errors.count(), 1);
  QVERIFY(errors.at(0).at(0).toString().contains(QStringLiteral("A1v")));
  QCOMPARE(catalogue.side(a1v)->status, before);
  QVERIFY(catalogue.qualityReports(a1v).empty());
  closeMessageBoxes();
}

void SideJobsTest::restoreShowsTheFlattenedImage() {
  const fs::path root = makeBook("restore");
  QVERIFY(!root.empty());
  ui::MainWindow window;
  window.resize(1400, 900);
  QVERIFY(showIfPossible(window));
  QVERIFY(window.openBook(QString::fromStdString(root.string())));
  db::Catalogue& catalogue = window.session()->catalogue();
  const db::RowId a1r = catalogue.findSide("A1r")->id;
  window.sideJobs()->setRestoreDpi(150.0);  // the test's pace; the workstation's default is 600
  ui::SideJob* job = window.runSideJob(a1r, ui::SideJobKind::Restore);
  QVERIFY(job != nullptr);
  QSignalSpy finished(job, &ui::SideJob::finished);
  QVERIFY(finished.wait(60000));
  QVERIFY2(job->state() == ui::SideJobState::Done, qPrintable(job->message()));
  QCOMPARE(catalogue.side(a1r)->status, db::SideStatus::Restored);
  QCOMPARE(window.jobsDock()->text(0, ui::JobsDock::StatusColumn), QStringLiteral("done"));
  const fs::path tif = job->outcome().result;
  QCOMPARE(QString::fromStdString(tif.filename().string()), QStringLiteral("flattened.tif"));
  const QSize written = QImageReader(QString::fromStdString(tif.string())).size();
  QVERIFY(written.isValid());
  // The document window shows the whole raster (it is under the 4096-pixel preview limit).
  ui::ImageView* shown = nullptr;
  for (QMdiSubWindow* sub : window.mdiArea()->subWindowList()) {
    if (auto* view = qobject_cast<ui::ImageView*>(sub->widget())) shown = view;
  }
  QVERIFY(shown != nullptr);
  QCOMPARE(shown->image().size(), written);
  QVERIFY(shown->zoom() > 0.0 && shown->zoom() < 1.0);  // fitted into the window
  const double fitted = shown->zoom();
  shown->zoomIn();
  QVERIFY(shown->zoom() > fitted);
}

void SideJobsTest::reportPdfIsOneA4Page() {
  const fs::path root = makeBook("pdf");
  QVERIFY(!root.empty());
  fs::path folder;
  {
    auto book = db::Book::open(root);
    QVERIFY(book.isOk());
    auto qa = jobs::assessSideQuality(**book, "A1r");
    QVERIFY(qa.isOk());
    folder = qa->folder;
  }
  const fs::path pdf = books_->path() / "report.pdf";
  const Status written = ui::writeReportPdf(folder / "report.html", pdf);
  QVERIFY2(written.isOk(), written.isOk() ? "" : written.error().message.c_str());
  const std::string bytes = test::readFile(pdf);
  QVERIFY(bytes.rfind("%PDF-", 0) == 0);
  QCOMPARE(pdfPages(bytes), 1);
  QVERIFY2(bytes.find("/MediaBox [0 0 595") != std::string::npos, "an A4 page (595 × 842 pt)");
  // The four maps and histograms are in it.
  std::size_t images = 0;
  for (std::size_t at = bytes.find("/Subtype /Image"); at != std::string::npos;
       at = bytes.find("/Subtype /Image", at + 1)) {
    ++images;
  }
  QVERIFY2(images >= 4, std::to_string(images).c_str());

  // A missing report says where it looked.
  const Status missing = ui::writeReportPdf(folder / "nothing.html", books_->path() / "nothing.pdf");
  QVERIFY(!missing.isOk());
  QCOMPARE(missing.error().code, ErrorCode::NotFound);
  QVERIFY(missing.error().message.find("nothing.html") != std::string::npos);
  QVERIFY(!fs::exists(books_->path() / "nothing.pdf"));

  // The same through the workstation's command line, which opens no window.
  {
    char program[] = "recto", option[] = "--report-pdf", file[] = "report.html", book[] = "GPB.recto";
    char* headless[] = {program, option, file};
    char* windowed[] = {program, book};
    QVERIFY(ui::prepareHeadlessRun(3, headless));
    QVERIFY(!ui::prepareHeadlessRun(2, windowed));
  }
  const fs::path cliPdf = books_->path() / "cli.pdf";
  const auto run =
      test::runProcess(RECTO_GUI_BINARY, {"--report-pdf", (folder / "report.html").string(), cliPdf.string()});
  QVERIFY2(run.exitCode == 0, run.err.c_str());
  QCOMPARE(pdfPages(test::readFile(cliPdf)), 1);
  const auto bad =
      test::runProcess(RECTO_GUI_BINARY, {"--report-pdf", (folder / "nothing.html").string(), cliPdf.string()});
  QCOMPARE(bad.exitCode, 2);
  QVERIFY(bad.err.find("nothing.html") != std::string::npos);
}

QTEST_MAIN(SideJobsTest)
#include "side_jobs_test.moc"
