#pragma once
/// The user interface language: a setting (System, English, Deutsch, Français) read at start.
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace recto::ui {

/// QSettings key of the language: "" follows the system locale, else "en", "de", "fr".
inline constexpr const char* kLanguageKey = "ui/language";

/// The stored language code ("" for the system's).
QString storedLanguage();
void storeLanguage(const QString& code);
/// Language codes Recto ships translations for, besides English.
QStringList translatedLanguages();

/// Installs Recto's and Qt's translators for `code` ("" = system locale) into `app`;
/// returns the language actually loaded ("en" when none matched).
QString installTranslators(QCoreApplication& app, const QString& code);

}  // namespace recto::ui
