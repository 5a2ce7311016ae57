#include "docks/properties_dock.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include "book_session.h"
#include "commands/edit_folio_command.h"
#include "models/status_icons.h"
#include "qt_text.h"

namespace recto::ui {

PropertiesDock::PropertiesDock(QWidget* parent)
    : QDockWidget(tr("Properties"), parent),
      title_(new QLabel),
      sides_(new QLabel),
      label_(new QLineEdit),
      group_(new QLineEdit),
      position_(new QSpinBox),
      notes_(new QPlainTextEdit),
      notesTimer_(new QTimer(this)) {
  setObjectName(QStringLiteral("PropertiesDock"));
  planarDistortion_ = gradeBox("planarDistortion", false);
  shrinking_ = gradeBox("shrinking", false);
  tears_ = gradeBox("tears", false);
  calcite_ = gradeBox("calcite", false);
  inkLoss_ = gradeBox("inkLoss", false);
  gelatinisation_ = gradeBox("gelatinisation", true);

  QFont big = title_->font();
  big.setBold(true);
  big.setPointSizeF(big.pointSizeF() * 1.2);
  title_->setFont(big);
  sides_->setWordWrap(true);
  sides_->setTextFormat(Qt::PlainText);
  label_->setObjectName(QStringLiteral("label"));
  group_->setObjectName(QStringLiteral("group"));
  position_->setObjectName(QStringLiteral("position"));
  position_->setRange(0, 1000000);
  position_->setKeyboardTracking(false);
  notes_->setObjectName(QStringLiteral("damageNotes"));
  notes_->setPlaceholderText(tr("Observations on the damage…"));
  notes_->setTabChangesFocus(true);
  notesTimer_->setSingleShot(true);
  notesTimer_->setInterval(800);

  auto* folioBox = new QGroupBox(tr("Folio"));
  auto* folioForm = new QFormLayout(folioBox);
  folioForm->addRow(tr("Label:"), label_);
  folioForm->addRow(tr("Group:"), group_);
  folioForm->addRow(tr("Position:"), position_);

  auto* damageBox = new QGroupBox(tr("Damage assessment"));
  auto* damageForm = new QFormLayout(damageBox);
  damageForm->addRow(tr("Planar distortion:"), planarDistortion_);
  damageForm->addRow(tr("Shrinking:"), shrinking_);
  damageForm->addRow(tr("Tears:"), tears_);
  damageForm->addRow(tr("Calcite:"), calcite_);
  damageForm->addRow(tr("Ink loss:"), inkLoss_);
  damageForm->addRow(tr("Gelatinisation:"), gelatinisation_);
  damageForm->addRow(tr("Notes:"), notes_);
  notes_->setMinimumHeight(60);
  notes_->setMaximumHeight(140);

  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(title_);
  layout->addWidget(sides_);
  layout->addWidget(folioBox);
  layout->addWidget(damageBox);
  layout->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(body);
  setWidget(scroll);

  connect(label_, &QLineEdit::editingFinished, this, &PropertiesDock::commit);
  connect(group_, &QLineEdit::editingFinished, this, &PropertiesDock::commit);
  connect(position_, &QSpinBox::valueChanged, this, &PropertiesDock::commit);
  for (QComboBox* box : {planarDistortion_, shrinking_, tears_, calcite_, inkLoss_, gelatinisation_}) {
    connect(box, &QComboBox::currentIndexChanged, this, &PropertiesDock::commit);
  }
  connect(notes_, &QPlainTextEdit::textChanged, this, [this] {
    if (!loading_) notesTimer_->start();
  });
  connect(notesTimer_, &QTimer::timeout, this, &PropertiesDock::commit);
  setFolio(0);
}

QComboBox* PropertiesDock::gradeBox(const char* name, bool gelatinisation) {
  auto* box = new QComboBox;
  box->setObjectName(QString::fromLatin1(name));
  if (gelatinisation) {
    box->addItems({tr("G0 — none"), tr("G1 — slight"), tr("G2 — moderate"), tr("G3 — severe")});
  } else {
    box->addItems({tr("0 — none"), tr("1 — slight"), tr("2 — moderate"), tr("3 — severe")});
  }
  return box;
}

void PropertiesDock::setSession(BookSession* session) {
  if (session_) disconnect(session_, nullptr, this, nullptr);
  session_ = session;
  if (session_) {
    connect(session_, &BookSession::changed, this, [this](const db::Change& change) {
      const bool ours = folioId_ && ((change.table == db::Change::Table::Folio && change.id == *folioId_) ||
                                     change.table == db::Change::Table::Side);
      if (ours && !notesTimer_->isActive()) load();
    });
  }
  setFolio(0);
}

void PropertiesDock::setEditable(bool editable) {
  for (QWidget* w : std::initializer_list<QWidget*>{label_, group_, position_, planarDistortion_, shrinking_, tears_,
                                                    calcite_, inkLoss_, gelatinisation_, notes_}) {
    w->setEnabled(editable);
  }
}

void PropertiesDock::setFolio(qint64 folioId) {
  if (notesTimer_->isActive()) {
    notesTimer_->stop();
    commit();
  }
  folioId_ = folioId != 0 ? std::optional<db::RowId>(folioId) : std::nullopt;
  load();
}

void PropertiesDock::load() {
  loading_ = true;
  std::optional<db::Folio> folio;
  if (session_ && folioId_) folio = session_->catalogue().folio(*folioId_);
  const QList<QWidget*> fields{label_, group_, position_, planarDistortion_, shrinking_, tears_,
                               calcite_, inkLoss_, gelatinisation_, notes_};
  for (QWidget* w : fields) w->blockSignals(true);
  if (folio) {
    title_->setText(tr("Folio %1").arg(qs(folio->label)));
    QStringList sides;
    for (const db::Side& side : session_->catalogue().sides(folio->id)) {
      sides << tr("%1: %2, %n image(s)", nullptr, side.imageCount).arg(qs(side.label()), statusName(side.status));
    }
    sides_->setText(sides.join(QLatin1Char('\n')));
    label_->setText(qs(folio->label));
    group_->setText(qs(folio->group));
    position_->setValue(folio->position);
    planarDistortion_->setCurrentIndex(folio->damage.planarDistortion);
    shrinking_->setCurrentIndex(folio->damage.shrinking);
    tears_->setCurrentIndex(folio->damage.tears);
    calcite_->setCurrentIndex(folio->damage.calcite);
    inkLoss_->setCurrentIndex(folio->damage.inkLoss);
    gelatinisation_->setCurrentIndex(folio->damage.gelatinisation);
    if (notes_->toPlainText() != qs(folio->damage.notes)) notes_->setPlainText(qs(folio->damage.notes));
  } else {
    title_->setText(tr("No folio selected"));
    sides_->setText(tr("Select a folio or side in the Catalogue."));
    label_->clear();
    group_->clear();
    position_->setValue(0);
    for (QComboBox* box : {planarDistortion_, shrinking_, tears_, calcite_, inkLoss_, gelatinisation_}) {
      box->setCurrentIndex(0);
    }
    notes_->clear();
  }
  for (QWidget* w : fields) w->blockSignals(false);
  setEditable(folio.has_value());
  loading_ = false;
}

void PropertiesDock::commit() {
  if (loading_ || !session_ || !folioId_) return;
  notesTimer_->stop();
  const std::optional<db::Folio> before = session_->catalogue().folio(*folioId_);
  if (!before) return;
  db::Folio after = *before;
  after.label = ss(label_->text().trimmed());
  after.group = ss(group_->text().trimmed());
  after.position = position_->value();
  after.damage.planarDistortion = planarDistortion_->currentIndex();
  after.damage.shrinking = shrinking_->currentIndex();
  after.damage.tears = tears_->currentIndex();
  after.damage.calcite = calcite_->currentIndex();
  after.damage.inkLoss = inkLoss_->currentIndex();
  after.damage.gelatinisation = gelatinisation_->currentIndex();
  after.damage.notes = ss(notes_->toPlainText());
  if (after == *before) return;
  session_->undoStack()->push(new EditFolioCommand(*session_, *before, after));
  // A rejected edit (e.g. a label in use) shows the stored values again.
  if (session_->catalogue().folio(*folioId_) != after) load();
}

}  // namespace recto::ui
