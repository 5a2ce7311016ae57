#pragma once
// Helpers shared by the workstation's QtTest suites.
#include <QApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QSignalSpy>
#include <QWidget>

namespace recto::test {

/// Waits (in the event loop, through QSignalSpy::wait) for `signal` until `done()` holds.
template <typename Object, typename Signal, typename Done>
bool waitUntil(const Object* sender, Signal signal, Done done, int timeoutMs = 60000) {
  QSignalSpy spy(sender, signal);
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    const int left = timeoutMs - int(clock.elapsed());
    if (left <= 0) return false;
    spy.wait(left);
  }
  return true;
}

/// Closes the message boxes a failing step left open, so the next step is not blocked.
inline void closeMessageBoxes() {
  for (QWidget* widget : QApplication::topLevelWidgets()) {
    if (auto* box = qobject_cast<QMessageBox*>(widget); box && box->isVisible()) box->close();
  }
}

}  // namespace recto::test
