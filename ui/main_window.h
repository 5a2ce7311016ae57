#pragma once
/// The workstation's main window: an MDI area for side views, the Catalogue, Properties,
/// Paradata and Log docks, and the menus. It composes these parts and routes actions between
/// them; the book and its data live in BookSession, edits in undo commands.
#include <QMainWindow>
#include <QPointer>

#include <memory>

#include "import_controller.h"
#include "recto/db/records.h"
#include "side_jobs_controller.h"

class QAction;
class QLabel;
class QMdiArea;
class QMdiSubWindow;
class QMenu;

namespace recto::ui {

class BookSession;
class CatalogueDock;
class ImageView;
class JobsDock;
class LogDock;
class ParadataDock;
class PropertiesDock;
class MeshViewer;
class QualityView;
class SideView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] BookSession* session() const { return session_.get(); }
  [[nodiscard]] CatalogueDock* catalogueDock() const { return catalogue_; }
  [[nodiscard]] PropertiesDock* propertiesDock() const { return properties_; }
  [[nodiscard]] ParadataDock* paradataDock() const { return paradata_; }
  [[nodiscard]] LogDock* logDock() const { return log_; }
  [[nodiscard]] JobsDock* jobsDock() const { return jobs_; }
  /// The side jobs of the open book (null without one).
  [[nodiscard]] SideJobsController* sideJobs() const { return sideJobs_; }
  [[nodiscard]] QMdiArea* mdiArea() const { return mdi_; }
  /// The open view of `sideId`, if any.
  [[nodiscard]] SideView* sideView(db::RowId sideId) const;
  /// The last import started (until the next one starts).
  [[nodiscard]] ImportController* lastImport() const { return lastImport_; }
  /// Actions by name ("newBook", "openBook", "quit", "undo", "redo", "import", "refresh", ...).
  [[nodiscard]] QAction* action(const QString& name) const;

 public slots:
  /// Opens the book at `path` (closing the current one); false, with a message, on failure.
  bool openBook(const QString& path);
  /// Creates a book at `path` with `info` and opens it.
  bool newBook(const QString& path, const recto::db::BookInfo& info);
  void closeBook();
  /// Adds a folio through the undo stack (AddFolioCommand); its id, 0 on failure.
  qint64 addFolio(const QString& label, const QString& group);
  /// Imports `files` into side `sideId` in the background; asks for files when empty.
  ImportController* importImages(qint64 sideId, const QStringList& files);
  /// Shows (opening if needed) the side view of `sideId` in the MDI area.
  SideView* openSideView(qint64 sideId);
  void refresh();
  /// Opens a mesh file (e.g. a reconstruction or a quality.ply) in a 3D view; null on failure.
  MeshViewer* openMeshView(const QString& path);
  void showOpenMeshDialog();
  /// Starts `kind` on side `sideId` (the Side menu's actions); null when it cannot start.
  SideJob* runSideJob(qint64 sideId, recto::ui::SideJobKind kind);
  /// Opens a quality report folder (quality.json, quality.ply) in the QA view; null on failure.
  QualityView* openQualityView(const QString& folder);
  void showOpenQualityReportDialog();
  /// Shows `image` (read from `path`) in a zoomable document window.
  ImageView* openImageView(const QImage& image, const QString& path);

  void showNewBookDialog();
  void showOpenBookDialog();
  void showAddFolioDialog(const QString& group = {});
  void showImportDialog();
  void showPreferences();
  void showAbout();

 signals:
  void bookOpened();
  void bookClosed();
  /// An import ended; counts from its report (all 0 when it failed).
  void importFinished(int imported, int duplicates, int rejected);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void setSession(std::unique_ptr<BookSession> session);
  void updateActions();
  void updateStatus();
  void rebuildRecentMenu();
  void onSelectionChanged(qint64 folioId, qint64 sideId);
  void onError(const QString& what, const QString& message);
  void onSideJobFinished(SideJob* job);
  void runOnCurrentSide(SideJobKind kind);
  void closeSideJobs();
  QAction* addAction(const QString& name, const QString& text, const QKeySequence& shortcut);

  std::unique_ptr<BookSession> session_;
  QMdiArea* mdi_;
  CatalogueDock* catalogue_;
  PropertiesDock* properties_;
  ParadataDock* paradata_;
  LogDock* log_;
  JobsDock* jobs_;
  SideJobsController* sideJobs_ = nullptr;  // one per open book, deleted before the session
  QLabel* summary_;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QHash<QString, QAction*> actions_;
  QPointer<ImportController> lastImport_;
};

}  // namespace recto::ui
