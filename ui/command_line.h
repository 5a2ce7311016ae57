#pragma once
/// The workstation's command line, `recto [BOOK]`, parsed with translated help.
#include <QString>

class QCoreApplication;

namespace recto::ui {

/// Parses the arguments of `app` (handling --help and --version, which exit) and returns the
/// book folder to open, or an empty string.
QString parseCommandLine(QCoreApplication& app);

}  // namespace recto::ui
