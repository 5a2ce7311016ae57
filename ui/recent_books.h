#pragma once
/// The list of recently opened books, newest first, kept in QSettings.
#include <QString>
#include <QStringList>

namespace recto::ui {

class RecentBooks {
 public:
  /// At most this many entries are kept.
  static constexpr int kMaxEntries = 8;
  [[nodiscard]] static QStringList list();
  /// Moves `path` to the front (adding it when new).
  static void add(const QString& path);
  static void remove(const QString& path);
  static void clear();
};

}  // namespace recto::ui
