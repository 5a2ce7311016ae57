// The 3D view really renders (OpenGL under Xvfb): a quality map of a flat sheet shows the
// colour-map colour of its DPI in the middle and the background around it; shaded and
// turned views change as they should. Saves a screenshot for review.
#include <QCheckBox>
#include <QComboBox>
#include <QPainter>
#include <QtTest>

#include "main_window.h"
#include "recto/mesh/mesh_io.h"
#include "recto/quality/heat_map.h"
#include "recto/reconstruct/colmap_model.h"
#include "test_support.h"
#include "views/mesh_view.h"
#include "views/mesh_viewer.h"

using namespace recto;

class MeshViewTest : public QObject {
  Q_OBJECT
 private slots:
  void rendersAFieldOnAFlatSheet();
  void showsTheCamerasOfItsReconstruction();
};

namespace {

mesh::TriangleMesh sheet(int n, double size) {
  mesh::TriangleMesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.V.row(j * (n + 1) + i) << size * i / n, size * j / n, 0.0;
  m.F.resize(2 * n * n, 3);
  for (int j = 0, f = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.F.row(f++) << a, b, d;
      m.F.row(f++) << a, d, c;
    }
  return m;
}

bool near(QRgb pixel, int r, int g, int b, int tolerance) {
  return std::abs(qRed(pixel) - r) <= tolerance && std::abs(qGreen(pixel) - g) <= tolerance &&
         std::abs(qBlue(pixel) - b) <= tolerance;
}

}  // namespace

void MeshViewTest::rendersAFieldOnAFlatSheet() {
  if (QGuiApplication::platformName() != QLatin1String("xcb")) QSKIP("needs OpenGL: runs under Xvfb (xcb)");
  test::TempDir dir;
  mesh::TriangleMesh m = sheet(20, 300.0);
  m.vertexScalars["dpi"] = Eigen::VectorXd::Constant(m.V.rows(), 600.0);
  m.vertexScalars["anisotropy"] = Eigen::VectorXd::Constant(m.V.rows(), 1.0);
  QVERIFY(mesh::writePly(dir / "quality.ply", m).isOk());

  ui::MainWindow window;
  window.resize(1200, 800);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  ui::MeshViewer* viewer = window.openMeshView(QString::fromStdString((dir / "quality.ply").string()));
  QVERIFY(viewer != nullptr);
  QCOMPARE(viewer->colouring()->currentText(), QStringLiteral("dpi"));
  ui::MeshView* view = viewer->view();
  QVERIFY(QTest::qWaitForWindowExposed(view->window()));
  QCOMPARE(view->mode(), ui::MeshView::Mode::Field);

  const QImage field = view->grabFramebuffer();
  QVERIFY(!field.isNull());
  const QPoint middle(field.width() / 2, field.height() / 2);
  const auto expected = quality::colourMap(600.0 / 900.0);  // lit from the viewer: unshaded
  QVERIFY2(near(field.pixel(middle), expected[0], expected[1], expected[2], 4),
           qPrintable(QStringLiteral("middle pixel %1").arg(field.pixel(middle), 0, 16)));
  QVERIFY(near(field.pixel(3, 3), 41, 43, 48, 2));  // background in the corner
  field.save(QStringLiteral(RECTO_SCREENSHOT_DIR "/mesh-view-field.png"));

  view->setMode(ui::MeshView::Mode::Shaded);
  const QImage shaded = view->grabFramebuffer();
  QVERIFY(near(shaded.pixel(middle), 217, 204, 179, 4));  // parchment grey at full light

  view->orbit(0, 90);  // edge on: the sheet becomes a line, the middle shows background
  const QImage edgeOn = view->grabFramebuffer();
  int sheetPixels = 0;
  for (int y = 0; y < edgeOn.height(); y += 4)
    for (int x = 0; x < edgeOn.width(); x += 4) sheetPixels += !near(edgeOn.pixel(x, y), 41, 43, 48, 6);
  QVERIFY2(sheetPixels < edgeOn.width() * edgeOn.height() / 16 / 20, qPrintable(QString::number(sheetPixels)));

  viewer->colouring()->setCurrentText(QStringLiteral("anisotropy"));
  QCOMPARE(view->mode(), ui::MeshView::Mode::Field);
  // The window's own grab leaves an OpenGL view blank under xcb: paint the view's framebuffer in.
  view->orbit(0, -90);
  QImage shot = window.grab().toImage();
  {
    QPainter painter(&shot);
    painter.drawImage(QRect(view->mapTo(&window, QPoint(0, 0)), view->size()), view->grabFramebuffer());
  }
  shot.save(QStringLiteral(RECTO_SCREENSHOT_DIR "/mesh-view-window.png"));
}

void MeshViewTest::showsTheCamerasOfItsReconstruction() {
  // A reconstruction run's layout: RUN/mesh/sheet.ply beside RUN/sparse/ (same frame).
  test::TempDir dir;
  const auto run = dir / "reconstruction-1";
  std::filesystem::create_directories(run / "mesh");
  QVERIFY(mesh::writePly(run / "mesh" / "sheet.ply", sheet(4, 300.0)).isOk());
  reconstruct::SparseModel model;
  for (int i = 0; i < 3; ++i) {
    reconstruct::Camera c;
    c.imageName = "IMG_" + std::to_string(i) + ".jpg";
    c.imageId = i + 1;
    c.intrinsics.id = i + 1;
    c.intrinsics.width = 1600;
    c.intrinsics.height = 1200;
    c.intrinsics.params = {1500.0, 800.0, 600.0, 0.0};
    c.translation = Eigen::Vector3d(-100.0 * i, 0.0, 600.0);  // looking down +z from 600 mm
    model.cameras.push_back(c);
  }
  QVERIFY(reconstruct::writeColmapModelText(run / "sparse", model).isOk());

  ui::MeshViewer viewer;
  QVERIFY(viewer.load(run / "mesh" / "sheet.ply").isOk());
  QCOMPARE(int(viewer.cameraPoses().size()), 3);
  for (int i = 0; i < 3; ++i) {
    const QVector3D centre = viewer.cameraPoses()[std::size_t(i)].first;
    const Eigen::Vector3d truth = model.cameras[std::size_t(i)].centre();
    QVERIFY(std::abs(centre.x() - truth.x()) < 1e-3 && std::abs(centre.z() - truth.z()) < 1e-3);
  }
  QVERIFY(viewer.cameras()->isEnabled());
  QCOMPARE(viewer.view()->cameraCount(), 0);  // hidden until asked for
  viewer.cameras()->setChecked(true);
  QCOMPARE(viewer.view()->cameraCount(), 3);
  viewer.cameras()->setChecked(false);
  QCOMPARE(viewer.view()->cameraCount(), 0);

  // A mesh outside a run has no cameras to show.
  QVERIFY(mesh::writePly(dir / "loose.ply", sheet(4, 300.0)).isOk());
  QVERIFY(viewer.load(dir / "loose.ply").isOk());
  QVERIFY(viewer.cameraPoses().empty());
  QVERIFY(!viewer.cameras()->isEnabled());
}

QTEST_MAIN(MeshViewTest)
#include "mesh_view_test.moc"
