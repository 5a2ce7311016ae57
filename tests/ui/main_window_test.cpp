// Drives the workstation as a user would, through the main window's own slots, docks and
// undo stack, and checks what reached the catalogue. Saves a screenshot for review.
#include <QAbstractItemModel>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QMimeData>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QStandardPaths>
#include <QTest>
#include <QTranslator>
#include <QTreeView>
#include <QUndoStack>
#include <QUrl>

#include <filesystem>
#include <memory>

#include "book_session.h"
#include "docks/catalogue_dock.h"
#include "docks/paradata_dock.h"
#include "docks/properties_dock.h"
#include "import_controller.h"
#include "main_window.h"
#include "models/catalogue_model.h"
#include "models/paradata_model.h"
#include "models/thumbnail_model.h"
#include "recto/mesh/mesh_io.h"
#include "test_support.h"
#include "ui_test_support.h"
#include "thumbnail_store.h"
#include "views/mesh_view.h"
#include "views/mesh_viewer.h"
#include "views/side_view.h"

using namespace recto;
using recto::test::closeMessageBoxes;
using recto::test::waitUntil;
using recto::ui::CatalogueModel;

namespace {

QString screenshotPath() {
  const QByteArray env = qgetenv("RECTO_SCREENSHOT");
  return env.isEmpty() ? QStringLiteral(RECTO_SCREENSHOT_DIR "/main-window.png") : QString::fromLocal8Bit(env);
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void translationsAreEmbedded();
  void workflow();
  void meshViewOpensOnEveryPlatform();
};

void MainWindowTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);  // keep QSettings away from the user's
  QApplication::setOrganizationName(QStringLiteral("Recto"));
  QApplication::setApplicationName(QStringLiteral("RectoUiTest"));
}

void MainWindowTest::meshViewOpensOnEveryPlatform() {
  // A shown window with the 3D view must not take the workstation down where there is no
  // OpenGL (Qt 6.4's offscreen platform crashes drawing a QOpenGLWidget): it says so instead.
  test::TempDir dir;
  mesh::TriangleMesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 10, 0, 0, 0, 10, 0;
  m.F.resize(1, 3);
  m.F << 0, 1, 2;
  QVERIFY(mesh::writePly(dir / "triangle.ply", m).isOk());
  ui::MainWindow window;
  window.resize(900, 600);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  ui::MeshViewer* viewer = window.openMeshView(QString::fromStdString((dir / "triangle.ply").string()));
  QVERIFY(viewer != nullptr);
  QTest::qWait(50);  // let it paint
  const bool gl = QGuiApplication::platformName() != QLatin1String("offscreen");
  QCOMPARE(viewer->view()->isVisible(), gl);
}

void MainWindowTest::translationsAreEmbedded() {
  QTranslator de, fr;
  QVERIFY(de.load(QStringLiteral(":/i18n/recto_de.qm")));
  QVERIFY(fr.load(QStringLiteral(":/i18n/recto_fr.qm")));
  QCOMPARE(de.translate("recto::ui::MainWindow", "&File"), QStringLiteral("&Datei"));
  QCOMPARE(fr.translate("recto::ui::MainWindow", "&File"), QStringLiteral("&Fichier"));
  QCOMPARE(de.translate("recto::ui::CatalogueDock", "Catalogue"), QStringLiteral("Katalog"));
}

void MainWindowTest::workflow() {
  test::TempDir tmp;
  ui::MainWindow window;
  window.resize(1400, 900);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));

  // A new book, through the slot the New Book dialog calls.
  db::BookInfo info;
  info.title = "Great Parchment Book (test)";
  info.institution = "London Metropolitan Archives";
  info.shelfmark = "CLA/008/EM/02/01/001";
  const QString bookPath = QString::fromStdString((tmp.path() / "GPB.recto").string());
  QVERIFY(window.newBook(bookPath, info));
  QVERIFY(window.session() != nullptr);
  QCOMPARE(window.session()->catalogue().bookInfo().title, info.title);
  QVERIFY(QFileInfo(bookPath + QStringLiteral("/catalogue.sqlite")).isFile());
  QVERIFY(window.windowTitle().contains(QStringLiteral("Great Parchment Book")));

  // Folios, through the AddFolioCommand the UI pushes.
  const qint64 a1 = window.addFolio(QStringLiteral("A1"), QStringLiteral("Weavers"));
  QVERIFY(a1 != 0);
  QVERIFY(window.addFolio(QStringLiteral("A2"), QStringLiteral("Weavers")) != 0);
  QVERIFY(window.addFolio(QStringLiteral("B1"), QStringLiteral("Cordwainers")) != 0);
  QCOMPARE(window.addFolio(QStringLiteral("A1"), QString()), qint64(a1));  // duplicate: refused
  closeMessageBoxes();
  db::Catalogue& catalogue = window.session()->catalogue();
  QCOMPARE(int(catalogue.folios().size()), 3);
  QCOMPARE(int(catalogue.sides().size()), 6);
  QCOMPARE(int(catalogue.events({a1, std::nullopt, "folio-add", 0}).size()), 1);
  // Adding a folio is undoable: undo removes B1 and its sides, redo adds it back.
  QUndoStack* undo = window.session()->undoStack();
  QCOMPARE(undo->count(), 3);
  undo->undo();
  QVERIFY(!catalogue.findFolio("B1").has_value());
  QCOMPARE(int(catalogue.sides().size()), 4);
  undo->redo();
  QVERIFY(catalogue.findFolio("B1").has_value());
  QCOMPARE(int(catalogue.sides().size()), 6);

  CatalogueModel* model = window.catalogueDock()->model();
  const db::RowId a1r = catalogue.findSide("A1r").value().id;
  QVERIFY(waitUntil(model, &CatalogueModel::refreshed, [&] { return model->indexOfSide(a1r).isValid(); }));
  // book → 2 groups → folios → sides
  QCOMPARE(model->rowCount(), 1);
  QCOMPARE(model->rowCount(model->index(0, 0)), 2);

  // A property edit through the Properties dock's widgets, undone and redone.
  window.catalogueDock()->selectFolio(a1);
  QCOMPARE(window.propertiesDock()->folioId().value_or(0), a1);
  auto* tears = window.propertiesDock()->findChild<QComboBox*>(QStringLiteral("tears"));
  QVERIFY(tears != nullptr);
  QVERIFY(tears->isEnabled());
  tears->setCurrentIndex(2);
  QCOMPARE(catalogue.folio(a1)->damage.tears, 2);
  auto* gelatinisation = window.propertiesDock()->findChild<QComboBox*>(QStringLiteral("gelatinisation"));
  gelatinisation->setCurrentIndex(1);  // merges with the tears edit: same folio
  QCOMPARE(catalogue.folio(a1)->damage.gelatinisation, 1);
  QCOMPARE(undo->count(), 4);  // three folio additions and the merged property edit
  QVERIFY(undo->canUndo());
  undo->undo();
  QCOMPARE(catalogue.folio(a1)->damage.tears, 0);
  QCOMPARE(catalogue.folio(a1)->damage.gelatinisation, 0);
  undo->redo();
  QCOMPARE(catalogue.folio(a1)->damage.tears, 2);
  QCOMPARE(catalogue.folio(a1)->damage.gelatinisation, 1);
  QVERIFY(waitUntil(model, &CatalogueModel::refreshed, [&] { return tears->currentIndex() == 2; }, 5000));

  // Three photographs imported into A1r in the background.
  QStringList photos;
  for (int i = 0; i < 3; ++i) {
    const auto path = tmp.path() / ("IMG_000" + std::to_string(i + 1) + ".JPG");
    test::writePhoto(path, 900, 600, 11u + std::uint32_t(i));
    photos << QString::fromStdString(path.string());
  }
  QSignalSpy imported(&window, &ui::MainWindow::importFinished);
  ui::ImportController* job = window.importImages(a1r, photos);
  QVERIFY(job != nullptr);
  QVERIFY(imported.wait(60000));
  QCOMPARE(imported.count(), 1);
  QCOMPARE(imported.at(0).at(0).toInt(), 3);
  QCOMPARE(imported.at(0).at(1).toInt(), 0);
  QCOMPARE(imported.at(0).at(2).toInt(), 0);
  QCOMPARE(int(catalogue.images(a1r).size()), 3);
  QCOMPARE(catalogue.side(a1r)->status, db::SideStatus::Captured);
  closeMessageBoxes();

  // The tree shows A1r with its status and image count once the notifications arrive.
  QVERIFY(waitUntil(model, &CatalogueModel::refreshed, [&] {
    const QModelIndex side = model->indexOfSide(a1r);
    return side.data(CatalogueModel::StatusRole).toInt() == int(db::SideStatus::Captured) &&
           side.data(CatalogueModel::ImageCountRole).toInt() == 3;
  }));
  const QModelIndex sideIndex = model->indexOfSide(a1r);
  QVERIFY(!sideIndex.data(Qt::DecorationRole).value<QIcon>().isNull());
  QCOMPARE(model->indexOfSide(a1r, CatalogueModel::ImagesColumn).data().toInt(), 3);
  QVERIFY(!model->indexOfSide(a1r, CatalogueModel::StatusColumn).data().toString().isEmpty());

  // Dropping a file that is already in the book onto the side: a duplicate, nothing copied.
  {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(photos.first())});
    QVERIFY(model->canDropMimeData(&mime, Qt::CopyAction, -1, -1, sideIndex));
    model->dropMimeData(&mime, Qt::CopyAction, -1, -1, sideIndex);
    QVERIFY(imported.wait(60000));
    QCOMPARE(imported.at(1).at(0).toInt(), 0);
    QCOMPARE(imported.at(1).at(1).toInt(), 1);
    QCOMPARE(int(catalogue.images(a1r).size()), 3);
    closeMessageBoxes();
  }

  // The filter keeps matching sides with their ancestors.
  window.catalogueDock()->filterEdit()->setText(QStringLiteral("B1"));
  QCOMPARE(window.catalogueDock()->proxy()->rowCount(window.catalogueDock()->proxy()->index(0, 0)), 1);
  window.catalogueDock()->filterEdit()->clear();

  // Selecting the side scopes the paradata to its import event.
  window.catalogueDock()->selectSide(a1r);
  QCOMPARE(window.catalogueDock()->currentSide().value_or(0), a1r);
  ui::ParadataModel* paradata = window.paradataDock()->model();
  QVERIFY(waitUntil(paradata, &ui::ParadataModel::refreshed, [&] {
    for (int row = 0; row < paradata->rowCount(); ++row) {
      if (paradata->event(row).type == "import") return true;
    }
    return false;
  }));

  // The side view: a grid of three thumbnails, cached under derived/thumbnails/.
  ui::SideView* view = window.openSideView(a1r);
  QVERIFY(view != nullptr);
  ui::ThumbnailModel* thumbs = view->thumbnailModel();
  QCOMPARE(thumbs->rowCount(), 3);
  QCOMPARE(view->thumbnailView()->model()->rowCount(), 3);
  QVERIFY(waitUntil(thumbs, &ui::ThumbnailModel::thumbnailsReady, [&] { return thumbs->pendingCount() == 0; }));
  QVERIFY2(thumbs->failures().isEmpty(), qPrintable(thumbs->failures().values().join(QLatin1Char('\n'))));
  for (int row = 0; row < 3; ++row) {
    QVERIFY(thumbs->index(row).data(ui::ThumbnailModel::LoadedRole).toBool());
    const std::string sha = thumbs->image(row).sha256;
    QVERIFY(std::filesystem::is_regular_file(ui::thumbnailCachePath(window.session()->book().root(), sha)));
  }

  // The preview of the second image, with its EXIF.
  if (view->previewSha256() != QString::fromStdString(thumbs->image(1).sha256)) {
    QSignalSpy shown(view, &ui::SideView::previewShown);
    view->selectImage(1);
    QVERIFY(waitUntil(view, &ui::SideView::previewShown,
                      [&] { return view->previewSha256() == QString::fromStdString(thumbs->image(1).sha256); }));
  }
  QVERIFY(view->field(QStringLiteral("camera")).contains(QStringLiteral("Canon EOS 5D Mark III")));
  QCOMPARE(view->field(QStringLiteral("sha256")), QString::fromStdString(thumbs->image(1).sha256));
  QVERIFY(view->field(QStringLiteral("iso")).contains(QStringLiteral("200")));
  window.catalogueDock()->selectSide(a1r);

  // The screenshot for review.
  QCoreApplication::processEvents();  // apply queued layout requests once before grabbing
  const QString shot = screenshotPath();
  QDir().mkpath(QFileInfo(shot).path());
  QVERIFY(window.grab().save(shot));
  QVERIFY(QFileInfo(shot).size() > 10000);

  // Closing the book stops its jobs and releases the lock: it opens again.
  window.closeBook();
  QVERIFY(window.session() == nullptr);
  QVERIFY(window.openBook(bookPath));
  QCOMPARE(int(window.session()->catalogue().folios().size()), 3);
}

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
