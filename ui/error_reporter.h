#pragma once
/// How the workstation tells the user that something failed: a message box that does not
/// block the event loop, and a line in the log (which the Log dock shows).
#include <QString>

class QWidget;

namespace recto::ui {

/// Shows `what` failed because of `message` in a window-modal box (non-blocking) and logs it.
void showError(QWidget* parent, const QString& what, const QString& message);

}  // namespace recto::ui
