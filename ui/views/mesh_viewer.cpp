#include "views/mesh_viewer.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QShortcut>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

#include "qt_text.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/colmap_model.h"
#include "views/mesh_view.h"

namespace recto::ui {
namespace {

constexpr int kShaded = 0, kTexture = 1;

// Qt 6.4 crashes drawing any window that holds a QOpenGLWidget on these platforms (a null swap
// chain in rhiFlush): there the view keeps its data for the controls but lives outside the
// window, never shown.
bool canShowOpenGl() {
  const QString platform = QGuiApplication::platformName();
  return platform != QLatin1String("offscreen") && platform != QLatin1String("minimal");
}

}  // namespace

MeshViewer::MeshViewer(QWidget* parent)
    : QWidget(parent),
      view_(new MeshView(canShowOpenGl() ? this : nullptr)),
      colouring_(new QComboBox(this)),
      legend_(new QLabel(this)),
      cameras_(new QCheckBox(tr("Cameras"), this)) {
  // C toggles the cameras of the viewer that has the focus (several may be open at once).
  auto* toggle = new QShortcut(QKeySequence(Qt::Key_C), this, nullptr, nullptr, Qt::WidgetWithChildrenShortcut);
  connect(toggle, &QShortcut::activated, cameras_, [this] {
    if (cameras_->isEnabled()) cameras_->toggle();
  });
  cameras_->setToolTip(tr("Show the cameras of the reconstruction as lines along their viewing directions (C)"));
  cameras_->setEnabled(false);
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Colour by:"), this));
  bar->addWidget(colouring_);
  bar->addWidget(cameras_);
  bar->addWidget(legend_, 1);
  // A narrow view wraps the legend rather than cutting it off; the mouse help goes below the view.
  legend_->setWordWrap(true);
  auto* help = new QLabel(tr("Drag to turn, right-drag to pan, wheel to zoom, R to reset"), this);
  help->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(bar);
  if (canShowOpenGl()) {
    layout->addWidget(view_, 1);
    layout->addWidget(help);
  } else {
    help->hide();
    layout->addWidget(
        new QLabel(tr("The 3D view needs a display with OpenGL (platform: %1).").arg(QGuiApplication::platformName()), this),
        1);
  }
  connect(colouring_, &QComboBox::currentIndexChanged, this, &MeshViewer::applyColouring);
  connect(cameras_, &QCheckBox::toggled, this, [this](bool shown) {
    view_->setCameras(shown ? cameraPoses_ : std::vector<std::pair<QVector3D, QVector3D>>{});
  });
}

MeshViewer::~MeshViewer() {
  if (view_->parent() == nullptr) delete view_;
}

void MeshViewer::loadCameras(const std::filesystem::path& meshPath) {
  // A run folder's layout (reconstruction_pipeline.h): RUN/texture/folio.obj, RUN/mesh/*.ply
  // and RUN/quality-*/quality.ply all sit one level below RUN/sparse/, in its frame.
  cameraPoses_.clear();
  const std::filesystem::path sparse = meshPath.parent_path().parent_path() / "sparse";
  std::error_code ec;
  if (std::filesystem::exists(sparse / "images.txt", ec) || std::filesystem::exists(sparse / "images.bin", ec)) {
    if (auto model = reconstruct::readColmapModel(sparse)) {
      for (const auto& c : model->cameras) {
        const Eigen::Vector3d p = c.centre(), d = c.viewDirection();
        cameraPoses_.emplace_back(QVector3D(float(p.x()), float(p.y()), float(p.z())),
                                  QVector3D(float(d.x()), float(d.y()), float(d.z())));
      }
    }
  }
  const QSignalBlocker block(cameras_);
  cameras_->setEnabled(!cameraPoses_.empty());
  cameras_->setChecked(false);
  view_->setCameras({});
}

std::pair<double, double> MeshViewer::fieldScale(const std::string& name, const Eigen::VectorXd& values) {
  if (name.find("dpi") != std::string::npos) return {0.0, 900.0};
  if (name.find("anisotropy") != std::string::npos) return {1.0, 4.0};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(hi > lo)) return {std::isfinite(lo) ? lo : 0.0, (std::isfinite(lo) ? lo : 0.0) + 1.0};
  return {lo, hi};
}

Status MeshViewer::load(const std::filesystem::path& path) {
  auto mesh = mesh::readMesh(path);
  if (!mesh) return mesh.error();
  if (auto s = mesh::validateMesh(*mesh); !s && s.error().message.find("zero area") == std::string::npos) return s;
  mesh_ = std::move(mesh).value();
  QImage texture;
  if (!mesh_.texture.empty()) {
    texture = QImage(qs(path.parent_path() / mesh_.texture));
  }
  view_->setMesh(mesh_, texture);
  loadCameras(path);
  const QSignalBlocker block(colouring_);
  colouring_->clear();
  colouring_->addItem(tr("Shaded"));
  colouring_->addItem(tr("Texture"));
  if (!view_->hasTexture()) {
    colouring_->setItemData(kTexture, 0, Qt::UserRole - 1);  // disabled item
  }
  for (const auto& [name, values] : mesh_.vertexScalars) colouring_->addItem(qs(name), qs(name));
  // A quality map opens on its DPI field; a textured mesh on its texture.
  int initial = view_->hasTexture() ? kTexture : kShaded;
  if (const int dpi = colouring_->findData(QStringLiteral("dpi")); dpi >= 0) initial = dpi;
  colouring_->setCurrentIndex(initial);
  applyColouring(initial);
  setWindowTitle(qs(path.filename()));
  return {};
}

void MeshViewer::applyColouring(int index) {
  legend_->clear();
  if (index == kShaded) {
    view_->setMode(MeshView::Mode::Shaded);
  } else if (index == kTexture) {
    view_->setMode(MeshView::Mode::Textured);
  } else if (index > kTexture) {
    const std::string name = ss(colouring_->itemData(index).toString());
    const Eigen::VectorXd& values = mesh_.vertexScalars.at(name);
    const auto [lo, hi] = fieldScale(name, values);
    view_->setField(values, lo, hi);
    legend_->setText(tr("%1: %2 (dark blue) to %3 (pale yellow); grey = unseen").arg(qs(name)).arg(lo).arg(hi));
  }
}

}  // namespace recto::ui
