// recto: the workstation. `recto [BOOK]` opens the main window, with BOOK (a NAME.recto folder)
// when given.
#include <QApplication>

#include "command_line.h"
#include "main_window.h"
#include "recto/core/log.h"
#include "recto/core/memory_tuning.h"
#include "recto/core/version.h"
#include "translations.h"

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();
  recto::ui::prepareHeadlessRun(argc, argv);  // `recto --report-pdf …` needs no display
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Recto"));
  QApplication::setApplicationName(QStringLiteral("Recto"));
  QApplication::setApplicationVersion(QString::fromStdString(recto::versionString()));
  recto::ui::installTranslators(app, recto::ui::storedLanguage());
  recto::log::setStderrEnabled(false);  // the Log dock shows what libraries report

  const QString book = recto::ui::parseCommandLine(app);

  recto::ui::MainWindow window;
  if (window.geometry().width() < 400) window.resize(1400, 900);
  window.show();
  if (!book.isEmpty()) window.openBook(book);
  return app.exec();
}
