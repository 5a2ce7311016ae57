#pragma once
/// Conversions between the db layer's UTF-8 std::string / std::filesystem::path and Qt strings.
#include <QString>
#include <filesystem>
#include <string>

namespace recto::ui {

/// A UTF-8 std::string as QString.
inline QString qs(const std::string& text) { return QString::fromStdString(text); }
/// A path as QString (UTF-8 on Linux).
inline QString qs(const std::filesystem::path& path) { return QString::fromStdString(path.string()); }
/// A QString as UTF-8 std::string.
inline std::string ss(const QString& text) { return text.toStdString(); }
/// A QString naming a file as path.
inline std::filesystem::path toPath(const QString& text) { return std::filesystem::path(text.toStdString()); }

}  // namespace recto::ui
