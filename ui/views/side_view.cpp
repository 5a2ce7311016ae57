#include "views/side_view.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QListView>
#include <QLocale>
#include <QMimeData>
#include <QSplitter>
#include <QVBoxLayout>

#include <cmath>

#include "book_session.h"
#include "job_manager.h"
#include "models/status_icons.h"
#include "models/thumbnail_model.h"
#include "qt_text.h"
#include "recto/db/master_import.h"

namespace recto::ui {

namespace {
/// Longest edge of the preview, pixels: enough for a 1400-pixel-wide window.
constexpr int kPreviewEdge = 1400;

QString exposureText(const db::ImageRecord& image) {
  QStringList parts;
  if (image.exposureTimeS) {
    const double t = *image.exposureTimeS;
    parts << (t < 0.5 && t > 0 ? QStringLiteral("1/%1 s").arg(std::lround(1.0 / t))
                               : QStringLiteral("%1 s").arg(QLocale().toString(t, 'g', 3)));
  }
  if (image.fNumber) parts << QStringLiteral("f/%1").arg(QLocale().toString(*image.fNumber, 'g', 3));
  return parts.join(QStringLiteral(", "));
}
}  // namespace

SideView::SideView(BookSession& session, db::RowId sideId, QWidget* parent)
    : QWidget(parent),
      session_(session),
      sideId_(sideId),
      model_(new ThumbnailModel(session.jobs(), session.book().root(), this)),
      grid_(new QListView),
      preview_(new QLabel),
      caption_(new QLabel),
      form_(new QFormLayout),
      stop_(session.jobs().newToken()) {
  setAttribute(Qt::WA_DeleteOnClose);
  setAcceptDrops(true);
  setObjectName(QStringLiteral("SideView"));

  grid_->setObjectName(QStringLiteral("thumbnailGrid"));
  grid_->setViewMode(QListView::IconMode);
  grid_->setMovement(QListView::Static);
  grid_->setResizeMode(QListView::Adjust);
  grid_->setWrapping(true);
  grid_->setUniformItemSizes(true);
  grid_->setIconSize(QSize(150, 110));
  grid_->setGridSize(QSize(170, 140));
  grid_->setSpacing(6);
  grid_->setWordWrap(true);
  grid_->setTextElideMode(Qt::ElideMiddle);
  grid_->setSelectionMode(QAbstractItemView::SingleSelection);
  grid_->setDragEnabled(false);
  grid_->setAcceptDrops(false);
  grid_->viewport()->setAcceptDrops(false);
  grid_->setModel(model_);
  grid_->setMinimumWidth(2 * 170 + 30);  // two columns of thumbnails
  connect(grid_->selectionModel(), &QItemSelectionModel::currentChanged, this,
          [this](const QModelIndex& current) { showImage(current); });

  preview_->setObjectName(QStringLiteral("preview"));
  preview_->setAlignment(Qt::AlignCenter);
  preview_->setMinimumSize(240, 180);
  preview_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
  preview_->setStyleSheet(QStringLiteral("QLabel#preview { background: #2b2b2b; color: #bbb; }"));
  preview_->setText(tr("Select an image to preview it."));
  caption_->setWordWrap(true);
  preview_->installEventFilter(this);

  const QStringList names{QStringLiteral("file"), QStringLiteral("role"), QStringLiteral("size"),
                          QStringLiteral("camera"), QStringLiteral("lens"), QStringLiteral("focal"),
                          QStringLiteral("exposure"), QStringLiteral("iso"), QStringLiteral("taken"),
                          QStringLiteral("sha256")};
  const QStringList labels{tr("File:"), tr("Role:"), tr("Size:"), tr("Camera:"), tr("Lens:"),
                           tr("Focal length:"), tr("Exposure:"), tr("ISO:"), tr("Taken:"), tr("SHA-256:")};
  for (int i = 0; i < names.size(); ++i) {
    auto* value = new QLabel;
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    value->setObjectName(names[i]);
    if (names[i] == QStringLiteral("sha256")) {
      value->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
      value->setWordWrap(true);
    }
    form_->addRow(labels[i], value);
    fields_.insert(names[i], value);
  }
  form_->setLabelAlignment(Qt::AlignRight);
  auto* info = new QGroupBox(tr("Image"));
  info->setLayout(form_);

  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(preview_);
  right->addWidget(info);
  right->setStretchFactor(0, 4);
  right->setStretchFactor(1, 1);
  right->setChildrenCollapsible(false);

  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(grid_);
  split->addWidget(right);
  // The grid keeps two columns; the preview takes what is left.
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  split->setChildrenCollapsible(false);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(caption_);
  layout->addWidget(split, 1);

  connect(&session_, &BookSession::changed, this, [this](const db::Change& change) {
    if ((change.table == db::Change::Table::Side && change.id == sideId_) ||
        change.table == db::Change::Table::Folio) {
      updateTitle();
    }
    if (change.table == db::Change::Table::Image && change.kind == db::Change::Kind::Inserted) {
      const auto image = session_.catalogue().images(sideId_);
      if (int(image.size()) != model_->rowCount()) reload();
    }
  });
  reload();
}

SideView::~SideView() { stop_->requestStop(); }

void SideView::updateTitle() {
  const std::optional<db::Side> side = session_.catalogue().side(sideId_);
  if (!side) return;
  setWindowTitle(tr("%1 — folio %2 %3").arg(qs(side->label()), qs(side->folioLabel), faceName(side->face)));
  caption_->setText(tr("%1 · %2 · %n image(s) — drop image files here to import them.", nullptr, side->imageCount)
                        .arg(qs(side->label()), statusName(side->status)));
}

void SideView::reload() {
  const QString selected = grid_->currentIndex().data(ThumbnailModel::Sha256Role).toString();
  model_->setImages(session_.catalogue().images(sideId_));
  updateTitle();
  for (int row = 0; row < model_->rowCount(); ++row) {
    if (model_->index(row).data(ThumbnailModel::Sha256Role).toString() == selected) {
      grid_->setCurrentIndex(model_->index(row));
      return;
    }
  }
  if (model_->rowCount() > 0) selectImage(0);
}

void SideView::selectImage(int row) {
  if (row < 0 || row >= model_->rowCount()) return;
  grid_->setCurrentIndex(model_->index(row));
}

QString SideView::field(const QString& name) const {
  const QLabel* label = fields_.value(name);
  if (label == nullptr) return {};
  QString text = label->text();
  return text.remove(QLatin1Char('\n'));
}

void SideView::setField(const QString& name, const QString& value) {
  if (QLabel* label = fields_.value(name)) label->setText(value.isEmpty() ? QStringLiteral("—") : value);
}

void SideView::showImage(const QModelIndex& current) {
  if (!current.isValid()) return;
  const db::ImageRecord& image = model_->image(current.row());
  setField(QStringLiteral("file"), qs(image.originalName));
  setField(QStringLiteral("role"), roleName(image.role));
  setField(QStringLiteral("size"), tr("%1 × %2 px, %3, %4")
                                       .arg(image.width)
                                       .arg(image.height)
                                       .arg(QLocale().formattedDataSize(image.bytes), qs(image.format).toUpper()));
  // EXIF models often repeat the maker ("Canon" / "Canon EOS 5D Mark III").
  const QString make = qs(image.make), model = qs(image.model);
  setField(QStringLiteral("camera"), model.startsWith(make) ? model : (make + QLatin1Char(' ') + model).trimmed());
  setField(QStringLiteral("lens"), qs(image.lens));
  setField(QStringLiteral("focal"),
           image.focalLengthMm ? tr("%1 mm").arg(QLocale().toString(*image.focalLengthMm, 'g', 4)) : QString());
  setField(QStringLiteral("exposure"), exposureText(image));
  setField(QStringLiteral("iso"), image.iso ? QString::number(*image.iso) : QString());
  setField(QStringLiteral("taken"), qs(image.taken));
  // 64 hex digits on two lines, so the panel stays narrow.
  QString sha256 = qs(image.sha256);
  if (sha256.size() == 64) sha256.insert(32, QLatin1Char('\n'));
  setField(QStringLiteral("sha256"), sha256);

  wantedSha_ = qs(image.sha256);
  if (previewSha_ == wantedSha_) return;
  preview_->setPixmap(QPixmap());
  preview_->setText(tr("Loading preview…"));
  // A newer selection replaces the pending preview; the old job's result is dropped.
  previewWatcher_ = std::make_unique<QFutureWatcher<LoadedImage>>();
  auto* watcher = previewWatcher_.get();
  const QString sha = wantedSha_;
  connect(watcher, &QFutureWatcher<LoadedImage>::finished, this, [this, watcher, sha] {
    if (watcher != previewWatcher_.get() || sha != wantedSha_) return;
    const LoadedImage loaded = watcher->future().isResultReadyAt(0) ? watcher->result() : LoadedImage{};
    if (loaded.image.isNull()) {
      previewPixmap_ = QPixmap();
      previewSha_.clear();
      preview_->setText(tr("No preview: %1").arg(loaded.error));
      return;
    }
    previewPixmap_ = QPixmap::fromImage(loaded.image);
    previewSha_ = sha;
    showPreview();
    emit previewShown();
  });
  watcher->setFuture(session_.jobs().run(stop_, [path = session_.book().resolve(image.path)](const StopToken& stop) {
    if (stop.stopRequested()) return LoadedImage{QImage(), QStringLiteral("cancelled")};
    return loadPreview(path, kPreviewEdge);
  }));
}

void SideView::showPreview() {
  if (previewPixmap_.isNull()) return;
  const QSize target = preview_->size() - QSize(8, 8);
  preview_->setPixmap(previewPixmap_.scaled(target, Qt::KeepAspectRatio, Qt::SmoothTransformation));
}

bool SideView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == preview_ && event->type() == QEvent::Resize) showPreview();
  return QWidget::eventFilter(watched, event);
}

void SideView::dragEnterEvent(QDragEnterEvent* event) {
  if (!event->mimeData()->hasUrls()) return;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (url.isLocalFile() && capture::looksLikeImageFile(toPath(url.toLocalFile()))) {
      event->acceptProposedAction();
      return;
    }
  }
}

void SideView::dropEvent(QDropEvent* event) {
  QStringList files;
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString file = url.toLocalFile();
    if (url.isLocalFile() && (QFileInfo(file).isDir() || capture::looksLikeImageFile(toPath(file)))) files << file;
  }
  if (files.isEmpty()) return;
  event->acceptProposedAction();
  emit importRequested(qint64(sideId_), files);
}

}  // namespace recto::ui
