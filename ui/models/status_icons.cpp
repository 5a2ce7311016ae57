#include "models/status_icons.h"

#include <QCoreApplication>
#include <QHash>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace recto::ui {

namespace {

struct Look {
  QColor fill;
  QString glyph;
};

Look lookOf(db::SideStatus status) {
  using S = db::SideStatus;
  switch (status) {
    case S::New: return {QColor(0, 0, 0, 0), QString()};
    case S::Captured: return {QColor(0x2f, 0x6f, 0xc4), QStringLiteral("C")};
    case S::Reconstructed: return {QColor(0x7b, 0x4f, 0xb8), QStringLiteral("3")};
    case S::QaPassed: return {QColor(0x2e, 0x9a, 0x4a), QString(QChar(0x2713))};
    case S::QaFailed: return {QColor(0xc8, 0x32, 0x2b), QStringLiteral("!")};
    case S::Restored: return {QColor(0xd9, 0x8a, 0x1c), QStringLiteral("R")};
    case S::Exported: return {QColor(0x1c, 0x8f, 0x8f), QStringLiteral("E")};
  }
  return {};
}

QPixmap drawIcon(db::SideStatus status, int size) {
  QPixmap pixmap(size, size);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  const Look look = lookOf(status);
  const QRectF disc(1.0, 1.0, size - 2.0, size - 2.0);
  if (status == db::SideStatus::New) {
    p.setPen(QPen(QColor(0x90, 0x90, 0x90), size / 10.0, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(disc.adjusted(1, 1, -1, -1));
    return pixmap;
  }
  p.setPen(QPen(look.fill.darker(130), 1.0));
  p.setBrush(look.fill);
  p.drawEllipse(disc);
  QFont font = p.font();
  font.setBold(true);
  font.setPixelSize(int(size * 0.62));
  p.setFont(font);
  p.setPen(Qt::white);
  p.drawText(disc, Qt::AlignCenter, look.glyph);
  return pixmap;
}

}  // namespace

QIcon statusIcon(db::SideStatus status) {
  static QHash<int, QIcon> cache;
  const int key = int(status);
  auto it = cache.find(key);
  if (it != cache.end()) return *it;
  QIcon icon;
  for (int size : {16, 24, 32, 48}) icon.addPixmap(drawIcon(status, size));
  cache.insert(key, icon);
  return icon;
}

QString statusName(db::SideStatus status) {
  using S = db::SideStatus;
  switch (status) {
    case S::New: return QCoreApplication::translate("SideStatus", "not captured");
    case S::Captured: return QCoreApplication::translate("SideStatus", "images captured");
    case S::Reconstructed: return QCoreApplication::translate("SideStatus", "reconstructed");
    case S::QaPassed: return QCoreApplication::translate("SideStatus", "QA passed");
    case S::QaFailed: return QCoreApplication::translate("SideStatus", "QA failed");
    case S::Restored: return QCoreApplication::translate("SideStatus", "restored");
    case S::Exported: return QCoreApplication::translate("SideStatus", "exported");
  }
  return {};
}

QString faceName(db::Face face) {
  return face == db::Face::Recto ? QCoreApplication::translate("SideStatus", "recto")
                                 : QCoreApplication::translate("SideStatus", "verso");
}

QString roleName(db::ImageRole role) {
  switch (role) {
    case db::ImageRole::Overview: return QCoreApplication::translate("SideStatus", "overview");
    case db::ImageRole::CloseUp: return QCoreApplication::translate("SideStatus", "close-up");
    case db::ImageRole::Macro: return QCoreApplication::translate("SideStatus", "macro");
  }
  return {};
}

QString outcomeName(db::Outcome outcome) {
  switch (outcome) {
    case db::Outcome::Success: return QCoreApplication::translate("SideStatus", "success");
    case db::Outcome::Partial: return QCoreApplication::translate("SideStatus", "partial");
    case db::Outcome::Failure: return QCoreApplication::translate("SideStatus", "failure");
  }
  return {};
}

}  // namespace recto::ui
