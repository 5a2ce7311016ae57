#pragma once
/// A document window for one picture (the restored, flattened folio): scrollable, zoomable
/// (buttons, Ctrl+wheel, Ctrl++ / Ctrl+- / Ctrl+0 to fit), with a caption saying what it is.
#include <QImage>
#include <QWidget>

class QLabel;
class QScrollArea;

namespace recto::ui {

class ImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ImageView(QWidget* parent = nullptr);

  /// Shows `image`, fitted to the window; `caption` names the file and its size.
  void setImage(const QImage& image, const QString& caption);
  [[nodiscard]] const QImage& image() const { return image_; }
  /// Screen pixels per image pixel.
  [[nodiscard]] double zoom() const { return zoom_; }

 public slots:
  void setZoom(double zoom);
  void zoomIn();
  void zoomOut();
  /// Fits the whole image into the window, and keeps it fitted as the window resizes until
  /// the user zooms.
  void fit();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  QImage image_;
  double zoom_ = 1.0;
  bool fitting_ = true;
  QScrollArea* scroll_;
  QLabel* picture_;
  QLabel* caption_;
};

}  // namespace recto::ui
