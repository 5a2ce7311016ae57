#include "dialogs/preferences_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "translations.h"

namespace recto::ui {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent), language_(new QComboBox) {
  setWindowTitle(tr("Preferences"));
  language_->setObjectName(QStringLiteral("language"));
  language_->addItem(tr("System language"), QString());
  // Language names are shown in their own language, so anyone can find theirs.
  language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
  language_->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
  language_->addItem(QStringLiteral("Français"), QStringLiteral("fr"));
  const int current = language_->findData(storedLanguage());
  language_->setCurrentIndex(current < 0 ? 0 : current);

  auto* note = new QLabel(tr("The language changes the next time Recto starts."));
  note->setWordWrap(true);
  auto* form = new QFormLayout;
  form->addRow(tr("Language:"), language_);
  form->addRow(QString(), note);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    save();
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
}

QString PreferencesDialog::language() const { return language_->currentData().toString(); }

void PreferencesDialog::save() const { storeLanguage(language()); }

}  // namespace recto::ui
