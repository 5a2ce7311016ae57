#include "docks/paradata_dock.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

#include "models/paradata_model.h"

namespace recto::ui {

ParadataDock::ParadataDock(QWidget* parent)
    : QDockWidget(tr("Paradata"), parent),
      model_(new ParadataModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      view_(new QTableView),
      filter_(new QLineEdit),
      scope_(new QLabel) {
  setObjectName(QStringLiteral("ParadataDock"));
  proxy_->setSourceModel(model_);
  proxy_->setFilterKeyColumn(-1);  // any column
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);

  filter_->setPlaceholderText(tr("Filter events…"));
  filter_->setClearButtonEnabled(true);
  filter_->setObjectName(QStringLiteral("paradataFilter"));
  connect(filter_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);

  view_->setModel(proxy_);
  view_->setObjectName(QStringLiteral("paradataTable"));
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setAlternatingRowColors(true);
  view_->setWordWrap(false);
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
  view_->horizontalHeader()->setStretchLastSection(true);
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  view_->setColumnWidth(ParadataModel::TypeColumn, 90);
  view_->setColumnWidth(ParadataModel::TimeColumn, view_->fontMetrics().horizontalAdvance(QStringLiteral("14 Dec 2026 06:55:55")) + 24);
  view_->setColumnWidth(ParadataModel::AgentColumn, 110);
  view_->setColumnWidth(ParadataModel::OutcomeColumn, 80);

  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(4);
  auto* top = new QHBoxLayout;
  top->addWidget(scope_, 1);
  top->addWidget(filter_, 1);
  layout->addLayout(top);
  layout->addWidget(view_);
  setWidget(body);
  setScope(0, 0, QString());
}

void ParadataDock::setSession(BookSession* session) { model_->setSession(session); }

void ParadataDock::setScope(qint64 folioId, qint64 sideId, const QString& label) {
  model_->setScope(folioId ? std::optional<qint64>(folioId) : std::nullopt,
                   sideId ? std::optional<qint64>(sideId) : std::nullopt);
  scope_->setText(label.isEmpty() ? tr("Events of the whole book") : tr("Events of %1").arg(label));
}

}  // namespace recto::ui
