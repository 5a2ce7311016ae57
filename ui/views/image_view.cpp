#include "views/image_view.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>

namespace recto::ui {

ImageView::ImageView(QWidget* parent)
    : QWidget(parent), scroll_(new QScrollArea), picture_(new QLabel), caption_(new QLabel) {
  setObjectName(QStringLiteral("ImageView"));
  picture_->setAlignment(Qt::AlignCenter);
  picture_->setBackgroundRole(QPalette::Dark);
  scroll_->setWidget(picture_);
  scroll_->setAlignment(Qt::AlignCenter);
  scroll_->setBackgroundRole(QPalette::Dark);
  scroll_->viewport()->installEventFilter(this);

  auto* bar = new QHBoxLayout;
  const auto button = [&](const QString& text, const QKeySequence& key, void (ImageView::*slot)()) {
    auto* action = new QAction(text, this);
    action->setShortcut(key);
    action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(action, &QAction::triggered, this, slot);
    addAction(action);
    auto* tool = new QToolButton;
    tool->setDefaultAction(action);
    bar->addWidget(tool);
  };
  button(tr("Zoom In"), QKeySequence::ZoomIn, &ImageView::zoomIn);
  button(tr("Zoom Out"), QKeySequence::ZoomOut, &ImageView::zoomOut);
  button(tr("Fit"), QKeySequence(Qt::CTRL | Qt::Key_0), &ImageView::fit);
  bar->addWidget(caption_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(bar);
  layout->addWidget(scroll_, 1);
}

void ImageView::setImage(const QImage& image, const QString& caption) {
  image_ = image;
  caption_->setText(caption);
  fit();
}

void ImageView::setZoom(double zoom) {
  if (image_.isNull()) {
    picture_->setText(tr("No image"));
    picture_->adjustSize();
    return;
  }
  zoom_ = std::clamp(zoom, 0.01, 8.0);
  const QSize size = (QSizeF(image_.size()) * zoom_).toSize().expandedTo(QSize(1, 1));
  picture_->setPixmap(QPixmap::fromImage(image_.scaled(size, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
  picture_->resize(size);
}

void ImageView::zoomIn() {
  fitting_ = false;
  setZoom(zoom_ * 1.25);
}

void ImageView::zoomOut() {
  fitting_ = false;
  setZoom(zoom_ / 1.25);
}

void ImageView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (fitting_) fit();
}

void ImageView::fit() {
  fitting_ = true;
  if (image_.isNull()) {
    setZoom(1.0);
    return;
  }
  const QSize room = scroll_->viewport()->size() - QSize(4, 4);
  setZoom(std::min(double(room.width()) / image_.width(), double(room.height()) / image_.height()));
}

bool ImageView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == scroll_->viewport() && event->type() == QEvent::Wheel) {
    auto* wheel = static_cast<QWheelEvent*>(event);
    if (wheel->modifiers() & Qt::ControlModifier) {
      if (wheel->angleDelta().y() > 0)
        zoomIn();
      else if (wheel->angleDelta().y() < 0)
        zoomOut();
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace recto::ui
