#pragma once
/// The "New book" dialog: where the book folder goes, its name, and the book's title,
/// institution and shelfmark. It only asks; MainWindow::newBook() creates the book.
#include <QDialog>

#include "recto/db/records.h"

class QLineEdit;
class QLabel;
class QPushButton;

namespace recto::ui {

class NewBookDialog : public QDialog {
  Q_OBJECT
 public:
  explicit NewBookDialog(QWidget* parent = nullptr);
  /// The book folder to create, e.g. /archive/GPB.recto.
  [[nodiscard]] QString bookPath() const;
  [[nodiscard]] db::BookInfo info() const;

 private:
  void browse();
  void validate();
  QLineEdit* location_;
  QLineEdit* name_;
  QLineEdit* title_;
  QLineEdit* institution_;
  QLineEdit* shelfmark_;
  QLabel* result_;
  QPushButton* ok_ = nullptr;
};

}  // namespace recto::ui
