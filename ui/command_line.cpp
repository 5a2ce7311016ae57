#include "command_line.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace recto::ui {

QString parseCommandLine(QCoreApplication& app) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QCoreApplication::translate("main", "Digitise and virtually restore damaged parchment books."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("book"),
                               QCoreApplication::translate("main", "Book folder (NAME.recto) to open."),
                               QStringLiteral("[BOOK]"));
  parser.process(app);
  return parser.positionalArguments().isEmpty() ? QString() : parser.positionalArguments().first();
}

}  // namespace recto::ui
