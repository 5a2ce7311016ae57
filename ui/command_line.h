#pragma once
/// The workstation's command line, `recto [BOOK]`, parsed with translated help; also
/// `recto --report-pdf REPORT.html OUT.pdf`, the command behind the QA view's "Export PDF…",
/// which writes the PDF and exits without opening a window.
#include <QString>

class QCoreApplication;

namespace recto::ui {

/// Parses the arguments of `app` (handling --help and --version, which exit) and returns the
/// book folder to open, or an empty string. With --report-pdf it writes the PDF and exits:
/// status 0 when written, 2 when the report is missing or unreadable, 1 otherwise.
QString parseCommandLine(QCoreApplication& app);

/// Whether `argv` asks for a run without a window (--report-pdf). Call before creating the
/// QApplication: such a run selects the offscreen platform (unless QT_QPA_PLATFORM is set),
/// so it works without a display.
bool prepareHeadlessRun(int argc, char** argv);

}  // namespace recto::ui
