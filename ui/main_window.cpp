#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include "book_session.h"
#include "commands/add_folio_command.h"
#include "dialogs/new_book_dialog.h"
#include "dialogs/preferences_dialog.h"
#include "docks/catalogue_dock.h"
#include "docks/jobs_dock.h"
#include "docks/log_dock.h"
#include "docks/paradata_dock.h"
#include "docks/properties_dock.h"
#include "error_reporter.h"
#include "import_controller.h"
#include "qt_text.h"
#include "recent_books.h"
#include "recto/core/version.h"
#include "views/image_view.h"
#include "views/mesh_viewer.h"
#include "views/quality_view.h"
#include "views/side_view.h"

namespace recto::ui {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      mdi_(new QMdiArea),
      catalogue_(new CatalogueDock(this)),
      properties_(new PropertiesDock(this)),
      paradata_(new ParadataDock(this)),
      log_(new LogDock(this)),
      jobs_(new JobsDock(this)),
      summary_(new QLabel) {
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(tr("Recto"));
  mdi_->setObjectName(QStringLiteral("mdiArea"));
  mdi_->setViewMode(QMdiArea::TabbedView);
  mdi_->setTabsClosable(true);
  mdi_->setTabsMovable(true);
  mdi_->setDocumentMode(true);
  setCentralWidget(mdi_);

  setDockNestingEnabled(true);
  addDockWidget(Qt::LeftDockWidgetArea, catalogue_);
  addDockWidget(Qt::RightDockWidgetArea, properties_);
  addDockWidget(Qt::BottomDockWidgetArea, paradata_);
  addDockWidget(Qt::BottomDockWidgetArea, log_);
  addDockWidget(Qt::BottomDockWidgetArea, jobs_);
  tabifyDockWidget(paradata_, log_);
  tabifyDockWidget(log_, jobs_);
  paradata_->raise();
  resizeDocks({catalogue_, properties_}, {350, 290}, Qt::Horizontal);
  resizeDocks({paradata_}, {200}, Qt::Vertical);

  statusBar()->addPermanentWidget(summary_);

  createActions();
  createMenus();

  connect(catalogue_, &CatalogueDock::selectionChanged, this, &MainWindow::onSelectionChanged);
  connect(catalogue_, &CatalogueDock::sideActivated, this, [this](qint64 sideId) { openSideView(sideId); });
  connect(catalogue_, &CatalogueDock::addFolioRequested, this, &MainWindow::showAddFolioDialog);
  connect(catalogue_, &CatalogueDock::importRequested, this,
          [this](qint64 sideId, const QStringList& files) { importImages(sideId, files); });
  catalogue_->setSideActions({action(QStringLiteral("reconstruct")), action(QStringLiteral("assessQuality")),
                              action(QStringLiteral("restore"))});

  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  updateActions();
  updateStatus();
}

MainWindow::~MainWindow() {
  // Views and docks refer to the session: let go of them before it closes.
  mdi_->closeAllSubWindows();
  for (QMdiSubWindow* window : mdi_->subWindowList()) delete window;
  closeSideJobs();
  catalogue_->setSession(nullptr);
  properties_->setSession(nullptr);
  paradata_->setSession(nullptr);
  session_.reset();
}

QAction* MainWindow::addAction(const QString& name, const QString& text, const QKeySequence& shortcut) {
  auto* action = new QAction(text, this);
  action->setObjectName(name);
  if (!shortcut.isEmpty()) action->setShortcut(shortcut);
  actions_.insert(name, action);
  return action;
}

QAction* MainWindow::action(const QString& name) const { return actions_.value(name); }

void MainWindow::createActions() {
  connect(addAction(QStringLiteral("newBook"), tr("&New Book…"), QKeySequence::New), &QAction::triggered, this,
          &MainWindow::showNewBookDialog);
  connect(addAction(QStringLiteral("openBook"), tr("&Open Book…"), QKeySequence::Open), &QAction::triggered, this,
          &MainWindow::showOpenBookDialog);
  connect(addAction(QStringLiteral("openMesh"), tr("Open &Mesh…"), QKeySequence(Qt::CTRL | Qt::Key_M)),
          &QAction::triggered, this, &MainWindow::showOpenMeshDialog);
  connect(addAction(QStringLiteral("openQualityReport"), tr("Open &Quality Report…"), QKeySequence()),
          &QAction::triggered, this, &MainWindow::showOpenQualityReportDialog);
  connect(addAction(QStringLiteral("closeBook"), tr("&Close Book"), QKeySequence()), &QAction::triggered, this,
          &MainWindow::closeBook);
  QAction* quit = addAction(QStringLiteral("quit"), tr("&Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q));
  quit->setMenuRole(QAction::QuitRole);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QAction* undo = addAction(QStringLiteral("undo"), tr("&Undo"), QKeySequence::Undo);
  QAction* redo = addAction(QStringLiteral("redo"), tr("&Redo"), QKeySequence::Redo);
  // Ctrl+Shift+Z everywhere, also where the platform's Redo is Ctrl+Y.
  redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
  connect(undo, &QAction::triggered, this, [this] {
    if (session_) session_->undoStack()->undo();
  });
  connect(redo, &QAction::triggered, this, [this] {
    if (session_) session_->undoStack()->redo();
  });
  connect(addAction(QStringLiteral("addFolio"), tr("Add &Folio…"), QKeySequence()), &QAction::triggered, this,
          [this] { showAddFolioDialog(catalogue_->currentGroup()); });
  connect(addAction(QStringLiteral("import"), tr("&Import Images…"), QKeySequence(Qt::CTRL | Qt::Key_I)),
          &QAction::triggered, this, &MainWindow::showImportDialog);
  QAction* prefs = addAction(QStringLiteral("preferences"), tr("&Preferences…"), QKeySequence::Preferences);
  prefs->setMenuRole(QAction::PreferencesRole);
  connect(prefs, &QAction::triggered, this, &MainWindow::showPreferences);

  connect(addAction(QStringLiteral("refresh"), tr("&Refresh"), QKeySequence(Qt::Key_F5)), &QAction::triggered,
          this, &MainWindow::refresh);
  connect(addAction(QStringLiteral("tile"), tr("&Tile Windows"), QKeySequence()), &QAction::triggered, this, [this] {
    mdi_->setViewMode(QMdiArea::SubWindowView);
    mdi_->tileSubWindows();
  });
  connect(addAction(QStringLiteral("tabs"), tr("Show Windows as Ta&bs"), QKeySequence()), &QAction::triggered, this,
          [this] { mdi_->setViewMode(QMdiArea::TabbedView); });
  connect(addAction(QStringLiteral("about"), tr("&About Recto"), QKeySequence()), &QAction::triggered, this,
          &MainWindow::showAbout);

  // The Side menu: each runs a headless job of recto::jobs on the selected side.
  connect(addAction(QStringLiteral("reconstruct"), tr("&Reconstruct"), QKeySequence(Qt::CTRL | Qt::Key_R)),
          &QAction::triggered, this, [this] { runOnCurrentSide(SideJobKind::Reconstruct); });
  connect(addAction(QStringLiteral("assessQuality"), tr("Assess &Quality"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Q)),
          &QAction::triggered, this, [this] { runOnCurrentSide(SideJobKind::AssessQuality); });
  connect(addAction(QStringLiteral("restore"), tr("Re&store (automatic constraints)"), QKeySequence()),
          &QAction::triggered, this, [this] { runOnCurrentSide(SideJobKind::Restore); });
  action(QStringLiteral("reconstruct"))->setStatusTip(tr("Reconstruct the selected side from its photographs (minutes)"));
  action(QStringLiteral("assessQuality"))->setStatusTip(tr("Effective DPI and anisotropy of the side's newest reconstruction"));
  action(QStringLiteral("restore"))->setStatusTip(tr("Flatten the side's newest reconstruction using its writing"));
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(action(QStringLiteral("newBook")));
  file->addAction(action(QStringLiteral("openBook")));
  recentMenu_ = file->addMenu(tr("Recent &Books"));
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  file->addAction(action(QStringLiteral("openMesh")));
  file->addAction(action(QStringLiteral("openQualityReport")));
  file->addAction(action(QStringLiteral("closeBook")));
  file->addSeparator();
  file->addAction(action(QStringLiteral("quit")));

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(action(QStringLiteral("undo")));
  edit->addAction(action(QStringLiteral("redo")));
  edit->addSeparator();
  edit->addAction(action(QStringLiteral("addFolio")));
  edit->addAction(action(QStringLiteral("import")));
  edit->addSeparator();
  edit->addAction(action(QStringLiteral("preferences")));

  QMenu* side = menuBar()->addMenu(tr("&Side"));
  side->setObjectName(QStringLiteral("sideMenu"));
  side->addAction(action(QStringLiteral("reconstruct")));
  side->addAction(action(QStringLiteral("assessQuality")));
  side->addAction(action(QStringLiteral("restore")));

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  viewMenu_->addAction(action(QStringLiteral("refresh")));
  viewMenu_->addSeparator();
  for (QDockWidget* dock : std::initializer_list<QDockWidget*>{catalogue_, properties_, paradata_, log_, jobs_}) {
    viewMenu_->addAction(dock->toggleViewAction());
  }
  viewMenu_->addSeparator();
  viewMenu_->addAction(action(QStringLiteral("tile")));
  viewMenu_->addAction(action(QStringLiteral("tabs")));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(action(QStringLiteral("about")));
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList books = RecentBooks::list();
  for (const QString& path : books) {
    recentMenu_->addAction(QDir::toNativeSeparators(path), this, [this, path] { openBook(path); });
  }
  if (books.isEmpty()) recentMenu_->addAction(tr("No recent books"))->setEnabled(false);
  recentMenu_->addSeparator();
  QAction* clear = recentMenu_->addAction(tr("Clear List"), this, [] { RecentBooks::clear(); });
  clear->setEnabled(!books.isEmpty());
}

void MainWindow::setSession(std::unique_ptr<BookSession> session) {
  closeBook();
  session_ = std::move(session);
  if (!session_) return;
  connect(session_.get(), &BookSession::errorOccurred, this, &MainWindow::onError);
  connect(session_.get(), &BookSession::changed, this, [this](const db::Change& change) {
    if (change.table != db::Change::Table::Event) updateStatus();
  });
  QUndoStack* stack = session_->undoStack();
  connect(stack, &QUndoStack::canUndoChanged, this, &MainWindow::updateActions);
  connect(stack, &QUndoStack::canRedoChanged, this, &MainWindow::updateActions);
  connect(stack, &QUndoStack::undoTextChanged, this, &MainWindow::updateActions);
  connect(stack, &QUndoStack::redoTextChanged, this, &MainWindow::updateActions);
  catalogue_->setSession(session_.get());
  properties_->setSession(session_.get());
  paradata_->setSession(session_.get());
  sideJobs_ = new SideJobsController(*session_, this);
  connect(sideJobs_, &SideJobsController::busyChanged, this, &MainWindow::updateActions);
  connect(sideJobs_, &SideJobsController::jobFinished, this, &MainWindow::onSideJobFinished);
  jobs_->setController(sideJobs_);
  RecentBooks::add(session_->rootPath());
  setWindowTitle(tr("%1 — Recto").arg(session_->displayName()));
  setWindowFilePath(session_->rootPath());
  updateActions();
  updateStatus();
  statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(session_->rootPath())), 5000);
  emit bookOpened();
}

bool MainWindow::openBook(const QString& path) {
  auto session = BookSession::open(toPath(path));
  if (!session) {
    onError(tr("Cannot open %1").arg(QDir::toNativeSeparators(path)), qs(session.error().message));
    if (session.error().code == ErrorCode::NotFound) RecentBooks::remove(path);
    return false;
  }
  setSession(std::move(session).value());
  return true;
}

bool MainWindow::newBook(const QString& path, const db::BookInfo& info) {
  auto session = BookSession::create(toPath(path), info);
  if (!session) {
    onError(tr("Cannot create %1").arg(QDir::toNativeSeparators(path)), qs(session.error().message));
    return false;
  }
  setSession(std::move(session).value());
  return true;
}

void MainWindow::closeBook() {
  if (!session_) return;
  mdi_->closeAllSubWindows();
  for (QMdiSubWindow* window : mdi_->subWindowList()) delete window;
  closeSideJobs();
  catalogue_->setSession(nullptr);
  properties_->setSession(nullptr);
  paradata_->setSession(nullptr);
  session_.reset();  // stops and waits for its jobs
  setWindowTitle(tr("Recto"));
  setWindowFilePath(QString());
  updateActions();
  updateStatus();
  emit bookClosed();
}

qint64 MainWindow::addFolio(const QString& label, const QString& group) {
  if (!session_) return 0;
  auto* command = new AddFolioCommand(*session_, label, group);
  session_->undoStack()->push(command);  // runs redo(); the stack deletes it (see the class)
  const std::optional<db::Folio> added = session_->catalogue().findFolio(ss(label));
  return added ? qint64(added->id) : 0;
}

ImportController* MainWindow::importImages(qint64 sideId, const QStringList& files) {
  if (!session_) return nullptr;
  const std::optional<db::Side> side = session_->catalogue().side(sideId);
  if (!side) return nullptr;
  QStringList chosen = files;
  if (chosen.isEmpty()) {
    chosen = QFileDialog::getOpenFileNames(
        this, tr("Import images into %1").arg(qs(side->label())), QString(),
        tr("Photographs (*.jpg *.jpeg *.tif *.tiff *.png *.cr2 *.cr3 *.nef *.arw *.dng);;All files (*)"));
    if (chosen.isEmpty()) return nullptr;
  }
  auto* controller = new ImportController(*session_, qs(side->label()), chosen, db::ImportOptions{}, this);
  if (lastImport_) lastImport_->deleteLater();
  lastImport_ = controller;
  connect(controller, &ImportController::finished, this, [this, controller] {
    const ImportOutcome& outcome = controller->outcome();
    statusBar()->showMessage(outcome.report ? tr("Imported %n image(s) into %1", nullptr, outcome.report->imported)
                                                  .arg(controller->sideLabel())
                                            : tr("Import into %1 failed").arg(controller->sideLabel()),
                             8000);
    if (outcome.report) {
      emit importFinished(outcome.report->imported, outcome.report->duplicates, outcome.report->rejected);
    } else {
      emit importFinished(0, 0, 0);
    }
  });
  controller->start();
  return controller;
}

SideView* MainWindow::sideView(db::RowId sideId) const {
  for (QMdiSubWindow* window : mdi_->subWindowList()) {
    if (auto* view = qobject_cast<SideView*>(window->widget()); view && view->sideId() == sideId) return view;
  }
  return nullptr;
}

SideView* MainWindow::openSideView(qint64 sideId) {
  if (!session_ || !session_->catalogue().side(sideId)) return nullptr;
  if (SideView* open = sideView(sideId)) {
    mdi_->setActiveSubWindow(qobject_cast<QMdiSubWindow*>(open->parentWidget()));
    return open;
  }
  auto* view = new SideView(*session_, sideId);
  connect(view, &SideView::importRequested, this,
          [this](qint64 id, const QStringList& files) { importImages(id, files); });
  QMdiSubWindow* window = mdi_->addSubWindow(view);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->showMaximized();
  mdi_->setActiveSubWindow(window);
  return view;
}

MeshViewer* MainWindow::openMeshView(const QString& path) {
  auto viewer = std::make_unique<MeshViewer>();
  if (auto loaded = viewer->load(toPath(path)); !loaded) {
    showError(this, tr("Cannot open mesh %1").arg(QFileInfo(path).fileName()), qs(loaded.error().message));
    return nullptr;
  }
  QMdiSubWindow* window = mdi_->addSubWindow(viewer.get());
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->showMaximized();
  mdi_->setActiveSubWindow(window);
  return viewer.release();
}

void MainWindow::showOpenMeshDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Mesh"), QString(),
                                                    tr("Meshes (*.ply *.obj *.off);;All files (*)"));
  if (!path.isEmpty()) openMeshView(path);
}

void MainWindow::closeSideJobs() {
  jobs_->setController(nullptr);
  delete sideJobs_;  // cancels its jobs and waits for them, while the book is still open
  sideJobs_ = nullptr;
}

void MainWindow::runOnCurrentSide(SideJobKind kind) {
  if (const std::optional<db::RowId> side = catalogue_->currentSide()) {
    runSideJob(*side, kind);
  } else {
    statusBar()->showMessage(tr("Select a side in the Catalogue first."), 5000);
  }
}

SideJob* MainWindow::runSideJob(qint64 sideId, SideJobKind kind) {
  if (!sideJobs_) return nullptr;
  SideJob* job = sideJobs_->start(sideId, kind);
  if (!job) {
    statusBar()->showMessage(tr("A job is already running on this side."), 5000);
    return nullptr;
  }
  jobs_->show();
  jobs_->raise();
  statusBar()->showMessage(tr("%1 of %2 started").arg(sideJobKindName(kind), job->sideLabel()), 5000);
  return job;
}

void MainWindow::onSideJobFinished(SideJob* job) {
  statusBar()->showMessage(
      tr("%1 of %2: %3").arg(sideJobKindName(job->kind()), job->sideLabel(), sideJobStateName(job->state())), 8000);
  if (job->state() != SideJobState::Done) return;  // failures went through the ErrorReporter
  refresh();
  const QString result = qs(job->outcome().result);
  switch (job->kind()) {
    case SideJobKind::Reconstruct: openMeshView(result); break;
    case SideJobKind::AssessQuality: openQualityView(result); break;
    case SideJobKind::Restore: openImageView(job->outcome().image, result); break;
  }
}

QualityView* MainWindow::openQualityView(const QString& folder) {
  auto view = std::make_unique<QualityView>();
  if (auto loaded = view->load(toPath(folder)); !loaded) {
    showError(this, tr("Cannot open the quality report in %1").arg(QDir::toNativeSeparators(folder)),
              qs(loaded.error().message));
    return nullptr;
  }
  QMdiSubWindow* window = mdi_->addSubWindow(view.get());
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->showMaximized();
  mdi_->setActiveSubWindow(window);
  return view.release();
}

void MainWindow::showOpenQualityReportDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a quality report folder (with quality.json)"),
                                                        session_ ? session_->rootPath() : QString());
  if (!dir.isEmpty()) openQualityView(dir);
}

ImageView* MainWindow::openImageView(const QImage& image, const QString& path) {
  if (image.isNull()) {
    showError(this, tr("Cannot show %1").arg(QFileInfo(path).fileName()),
              tr("The image could not be decoded; the file is at %1.").arg(QDir::toNativeSeparators(path)));
    return nullptr;
  }
  auto* view = new ImageView;
  view->setWindowTitle(QFileInfo(path).fileName());
  QMdiSubWindow* window = mdi_->addSubWindow(view);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->showMaximized();
  mdi_->setActiveSubWindow(window);
  view->setImage(image, tr("%1 (shown at %2 × %3 pixels)")
                            .arg(QDir::toNativeSeparators(path))
                            .arg(image.width())
                            .arg(image.height()));
  return view;
}

void MainWindow::refresh() {
  if (!session_) return;
  catalogue_->refresh();
  properties_->setFolio(properties_->folioId().value_or(0));
  for (QMdiSubWindow* window : mdi_->subWindowList()) {
    if (auto* view = qobject_cast<SideView*>(window->widget())) view->reload();
  }
  updateStatus();
}

void MainWindow::onSelectionChanged(qint64 folioId, qint64 sideId) {
  properties_->setFolio(folioId);
  QString label;
  if (session_ && sideId != 0) {
    if (auto side = session_->catalogue().side(sideId)) label = qs(side->label());
  } else if (session_ && folioId != 0) {
    if (auto folio = session_->catalogue().folio(folioId)) label = tr("folio %1").arg(qs(folio->label));
  }
  paradata_->setScope(folioId, sideId, label);
  updateActions();
}

void MainWindow::updateActions() {
  const bool open = session_ != nullptr;
  action(QStringLiteral("closeBook"))->setEnabled(open);
  action(QStringLiteral("addFolio"))->setEnabled(open);
  action(QStringLiteral("refresh"))->setEnabled(open);
  action(QStringLiteral("import"))->setEnabled(open);
  const std::optional<db::RowId> side = open ? catalogue_->currentSide() : std::nullopt;
  const bool sideFree = side && sideJobs_ && !sideJobs_->isBusy(*side);
  for (const char* name : {"reconstruct", "assessQuality", "restore"}) action(QLatin1String(name))->setEnabled(sideFree);
  QAction* undo = action(QStringLiteral("undo"));
  QAction* redo = action(QStringLiteral("redo"));
  QUndoStack* stack = open ? session_->undoStack() : nullptr;
  undo->setEnabled(stack && stack->canUndo());
  redo->setEnabled(stack && stack->canRedo());
  undo->setText(stack && stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
  redo->setText(stack && stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
}

void MainWindow::updateStatus() {
  if (!session_) {
    summary_->setText(tr("No book open"));
    return;
  }
  const db::CatalogueSummary s = session_->catalogue().summary();
  summary_->setText(tr("%n folio(s)", nullptr, s.folios) + QStringLiteral(" · ") +
                    tr("%n side(s)", nullptr, s.sides) + QStringLiteral(" · ") +
                    tr("%n image(s)", nullptr, s.images) + QStringLiteral(" · ") +
                    QLocale().formattedDataSize(s.imageBytes));
}

void MainWindow::onError(const QString& what, const QString& message) {
  statusBar()->showMessage(what + QStringLiteral(": ") + message, 10000);
  showError(this, what, message);
}

void MainWindow::showNewBookDialog() {
  NewBookDialog dialog(this);
  if (dialog.exec() == QDialog::Accepted) newBook(dialog.bookPath(), dialog.info());
}

void MainWindow::showOpenBookDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open book (a NAME.recto folder)"),
                                                        session_ ? QFileInfo(session_->rootPath()).path() : QString());
  if (!dir.isEmpty()) openBook(dir);
}

void MainWindow::showAddFolioDialog(const QString& group) {
  if (!session_) return;
  bool ok = false;
  const QString label = QInputDialog::getText(this, tr("Add folio"),
                                              tr("Label of the new folio (letters, digits, '.', '-', '_'):"),
                                              QLineEdit::Normal, QString(), &ok)
                            .trimmed();
  if (!ok || label.isEmpty()) return;
  if (const qint64 id = addFolio(label, group)) catalogue_->selectFolio(id);
}

void MainWindow::showImportDialog() {
  if (const std::optional<db::RowId> side = catalogue_->currentSide()) {
    importImages(*side, {});
  } else if (auto* view = mdi_->activeSubWindow() ? qobject_cast<SideView*>(mdi_->activeSubWindow()->widget())
                                                   : nullptr) {
    importImages(view->sideId(), {});
  } else {
    statusBar()->showMessage(tr("Select a side in the Catalogue to import images into it."), 5000);
  }
}

void MainWindow::showPreferences() {
  PreferencesDialog dialog(this);
  dialog.exec();
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About Recto"),
                     tr("<b>Recto %1</b><p>Digitising and virtually restoring damaged parchment books.</p>")
                         .arg(qs(recto::versionString())));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (sideJobs_ && sideJobs_->runningCount() > 0) {
    const auto answer = QMessageBox::question(
        this, tr("Jobs running"), tr("%n job(s) still running. Cancel them and quit?", nullptr, sideJobs_->runningCount()));
    if (answer != QMessageBox::Yes) {
      event->ignore();
      return;
    }
  }
  if (lastImport_ && lastImport_->isRunning()) {
    const auto answer = QMessageBox::question(
        this, tr("Import running"), tr("An import is still running. Stop it after the current file and quit?"));
    if (answer != QMessageBox::Yes) {
      event->ignore();
      return;
    }
  }
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  closeBook();
  event->accept();
}

}  // namespace recto::ui
