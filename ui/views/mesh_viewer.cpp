#include "views/mesh_viewer.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

#include "qt_text.h"
#include "recto/mesh/mesh_io.h"
#include "views/mesh_view.h"

namespace recto::ui {
namespace {

constexpr int kShaded = 0, kTexture = 1;

}  // namespace

MeshViewer::MeshViewer(QWidget* parent)
    : QWidget(parent), view_(new MeshView(this)), colouring_(new QComboBox(this)), legend_(new QLabel(this)) {
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Colour by:"), this));
  bar->addWidget(colouring_);
  bar->addWidget(legend_, 1);
  bar->addWidget(new QLabel(tr("Drag to turn, right-drag to pan, wheel to zoom, R to reset"), this));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(bar);
  layout->addWidget(view_, 1);
  connect(colouring_, &QComboBox::currentIndexChanged, this, &MeshViewer::applyColouring);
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
