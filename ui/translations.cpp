#include "translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace recto::ui {

QString storedLanguage() { return QSettings().value(kLanguageKey, QString()).toString(); }

void storeLanguage(const QString& code) { QSettings().setValue(kLanguageKey, code); }

QStringList translatedLanguages() { return {QStringLiteral("de"), QStringLiteral("fr")}; }

QString installTranslators(QCoreApplication& app, const QString& code) {
  const QLocale locale = code.isEmpty() ? QLocale::system() : QLocale(code);
  auto* recto = new QTranslator(&app);
  // qt_add_translations embeds recto_de.qm / recto_fr.qm under :/i18n.
  if (!recto->load(locale, QStringLiteral("recto"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
    delete recto;
    return QStringLiteral("en");
  }
  app.installTranslator(recto);
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    app.installTranslator(qt);
  } else {
    delete qt;
  }
  return recto->language().section(QLatin1Char('_'), 0, 0);
}

}  // namespace recto::ui
