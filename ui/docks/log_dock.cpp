#include "docks/log_dock.h"

#include <QFontDatabase>
#include <QPlainTextEdit>
#include <QTime>

#include "recto/core/log.h"

namespace recto::ui {

LogDock::LogDock(QWidget* parent) : QDockWidget(tr("Log"), parent), text_(new QPlainTextEdit) {
  setObjectName(QStringLiteral("LogDock"));
  text_->setReadOnly(true);
  text_->setMaximumBlockCount(5000);
  text_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  text_->setPlaceholderText(tr("Warnings and errors appear here."));
  setWidget(text_);
  // Sinks run on the logging thread under the logger's lock: only queue. removeSink() in the
  // destructor takes the same lock, so no call is in flight afterwards.
  sink_ = recto::log::addSink([this](const recto::log::Record& record) {
    QMetaObject::invokeMethod(
        this,
        [this, level = int(record.level), module = QString::fromStdString(record.module),
         message = QString::fromStdString(record.message)] { append(level, module, message); },
        Qt::QueuedConnection);
  });
}

LogDock::~LogDock() { recto::log::removeSink(sink_); }

void LogDock::append(int level, const QString& module, const QString& message) {
  QString name;
  switch (static_cast<recto::log::Level>(level)) {
    case recto::log::Level::Debug: name = tr("Debug"); break;
    case recto::log::Level::Info: name = tr("Info"); break;
    case recto::log::Level::Warning: name = tr("Warning"); break;
    case recto::log::Level::Error: name = tr("Error"); break;
  }
  text_->appendPlainText(QStringLiteral("%1  %2  %3: %4")
                             .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), name, module, message));
  ++lines_;
}

}  // namespace recto::ui
