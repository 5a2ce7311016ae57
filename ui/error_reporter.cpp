#include "error_reporter.h"

#include <QMessageBox>

#include "recto/core/log.h"

namespace recto::ui {

void showError(QWidget* parent, const QString& what, const QString& message) {
  recto::log::error("ui", (what + QStringLiteral(": ") + message).toStdString());
  auto* box = new QMessageBox(QMessageBox::Warning, what, what, QMessageBox::Ok, parent);
  box->setInformativeText(message);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName(QStringLiteral("errorBox"));
  box->open();
}

}  // namespace recto::ui
