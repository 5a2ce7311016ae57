#pragma once
/// Edit ▸ Preferences: the user interface language (System, English, Deutsch, Français),
/// stored in QSettings and applied the next time Recto starts.
#include <QDialog>

class QComboBox;

namespace recto::ui {

class PreferencesDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PreferencesDialog(QWidget* parent = nullptr);
  /// The chosen language code ("" = follow the system).
  [[nodiscard]] QString language() const;
  /// Stores the choices (called on OK).
  void save() const;

 private:
  QComboBox* language_;
};

}  // namespace recto::ui
