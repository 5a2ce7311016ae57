#include "dialogs/new_book_dialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "qt_text.h"

namespace recto::ui {

NewBookDialog::NewBookDialog(QWidget* parent)
    : QDialog(parent),
      location_(new QLineEdit(QDir::homePath())),
      name_(new QLineEdit),
      title_(new QLineEdit),
      institution_(new QLineEdit),
      shelfmark_(new QLineEdit),
      result_(new QLabel) {
  setWindowTitle(tr("New book"));
  auto* browse = new QPushButton(tr("Browse…"));
  connect(browse, &QPushButton::clicked, this, &NewBookDialog::browse);
  auto* where = new QHBoxLayout;
  where->addWidget(location_, 1);
  where->addWidget(browse);
  name_->setPlaceholderText(tr("e.g. GreatParchmentBook"));
  title_->setPlaceholderText(tr("e.g. The Great Parchment Book"));
  institution_->setPlaceholderText(tr("e.g. London Metropolitan Archives"));
  shelfmark_->setPlaceholderText(tr("e.g. CLA/008/EM/02/01/001"));
  result_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("Location:"), where);
  form->addRow(tr("Folder name:"), name_);
  form->addRow(QString(), result_);
  form->addRow(tr("Title:"), title_);
  form->addRow(tr("Institution:"), institution_);
  form->addRow(tr("Shelfmark:"), shelfmark_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  ok_->setText(tr("Create"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
  for (QLineEdit* edit : {location_, name_}) connect(edit, &QLineEdit::textChanged, this, &NewBookDialog::validate);
  resize(560, sizeHint().height());
  validate();
}

void NewBookDialog::browse() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Where to create the book"), location_->text());
  if (!dir.isEmpty()) location_->setText(dir);
}

QString NewBookDialog::bookPath() const {
  QString name = name_->text().trimmed();
  if (name.isEmpty()) return {};
  if (!name.endsWith(QStringLiteral(".recto"))) name += QStringLiteral(".recto");
  return QDir(location_->text().trimmed()).filePath(name);
}

db::BookInfo NewBookDialog::info() const {
  db::BookInfo info;
  info.title = ss(title_->text().trimmed());
  info.institution = ss(institution_->text().trimmed());
  info.shelfmark = ss(shelfmark_->text().trimmed());
  return info;
}

void NewBookDialog::validate() {
  const QString path = bookPath();
  QString problem;
  if (path.isEmpty()) problem = tr("Enter a name for the book's folder.");
  else if (!QFileInfo(location_->text().trimmed()).isDir()) problem = tr("The location is not a folder.");
  else if (QFileInfo::exists(path)) problem = tr("%1 exists already.").arg(path);
  result_->setText(problem.isEmpty() ? tr("Creates %1").arg(path) : problem);
  ok_->setEnabled(problem.isEmpty());
}

}  // namespace recto::ui
