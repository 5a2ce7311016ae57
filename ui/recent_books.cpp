#include "recent_books.h"

#include <QDir>
#include <QSettings>

namespace recto::ui {

namespace {
constexpr const char* kKey = "books/recent";
}

QStringList RecentBooks::list() { return QSettings().value(kKey).toStringList(); }

void RecentBooks::add(const QString& path) {
  const QString clean = QDir::cleanPath(QDir(path).absolutePath());
  QStringList entries = list();
  entries.removeAll(clean);
  entries.prepend(clean);
  while (entries.size() > kMaxEntries) entries.removeLast();
  QSettings().setValue(kKey, entries);
}

void RecentBooks::remove(const QString& path) {
  QStringList entries = list();
  entries.removeAll(QDir::cleanPath(path));
  QSettings().setValue(kKey, entries);
}

void RecentBooks::clear() { QSettings().remove(kKey); }

}  // namespace recto::ui
