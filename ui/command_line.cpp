#include "command_line.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "qt_text.h"
#include "report_pdf.h"

namespace recto::ui {

QString parseCommandLine(QCoreApplication& app) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QCoreApplication::translate("main", "Digitise and virtually restore damaged parchment books."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption reportPdf(
      QStringLiteral("report-pdf"),
      QCoreApplication::translate("main", "Write the QA report REPORT.html as a one-page PDF to the file given as the "
                                          "argument, then exit without opening a window."),
      QStringLiteral("REPORT.html"));
  parser.addOption(reportPdf);
  parser.addPositionalArgument(QStringLiteral("book"),
                               QCoreApplication::translate("main", "Book folder (NAME.recto) to open, or with --report-pdf the PDF to write."),
                               QStringLiteral("[BOOK | OUT.pdf]"));
  parser.process(app);
  const QStringList positional = parser.positionalArguments();
  if (parser.isSet(reportPdf)) {
    if (positional.size() != 1) {
      std::fprintf(stderr, "recto: --report-pdf REPORT.html needs exactly one output file, OUT.pdf\n");
      std::exit(2);
    }
    const Status written = writeReportPdf(toPath(parser.value(reportPdf)), toPath(positional.first()));
    if (!written) {
      std::fprintf(stderr, "recto: %s\n", written.error().message.c_str());
      const ErrorCode code = written.error().code;
      std::exit(code == ErrorCode::NotFound || code == ErrorCode::BadInput || code == ErrorCode::Io ? 2 : 1);
    }
    std::exit(0);
  }
  return positional.isEmpty() ? QString() : positional.first();
}

bool prepareHeadlessRun(int argc, char** argv) {
  bool headless = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--report-pdf") == 0 || std::strncmp(argv[i], "--report-pdf=", 13) == 0) headless = true;
  }
  if (headless && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  return headless;
}

}  // namespace recto::ui
