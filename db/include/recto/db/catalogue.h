#pragma once
/// The typed API over one book's catalogue.sqlite. Every write runs in a transaction (joining
/// the caller's, if one is open) and notifies subscribers once it is committed. Methods may be
/// called from any thread; each holds the connection's lock.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "recto/core/result.h"
#include "recto/db/processing_records.h"
#include "recto/db/records.h"
#include "recto/db/sqlite.h"

namespace recto::db {

class Catalogue {
 public:
  explicit Catalogue(Database& db);

  [[nodiscard]] BookInfo bookInfo();
  void setBookInfo(const BookInfo& info);

  /// Adds a folio with its recto and verso sides. BadInput for an empty or malformed label
  /// (letters, digits, '-', '_', '.' only), Conflict when the label exists. Position
  /// defaults to after the last folio.
  Result<Folio> addFolio(const std::string& label, const std::string& group = {},
                         std::optional<int> position = std::nullopt);
  /// Writes a folio's label, group, position and damage. NotFound / Conflict / BadInput.
  Status updateFolio(const Folio& folio);
  /// Removes a folio and its sides (undo of addFolio). Conflict while any side has images:
  /// masters are never deleted by an edit. Events keep their record with the folio unset.
  Status removeFolio(RowId id);
  [[nodiscard]] std::vector<Folio> folios();  ///< ordered by position, then label
  [[nodiscard]] std::optional<Folio> folio(RowId id);
  [[nodiscard]] std::optional<Folio> findFolio(const std::string& label);

  /// Sides, ordered by folio position then recto before verso; of one folio if given.
  [[nodiscard]] std::vector<Side> sides(std::optional<RowId> folioId = std::nullopt);
  [[nodiscard]] std::optional<Side> side(RowId id);
  /// Finds "A1r" / "A1v" (also "A1 recto"); NotFound names the label.
  Result<Side> findSide(const std::string& label);
  void setSideStatus(RowId sideId, SideStatus status);
  void setSideBlank(RowId sideId, bool blank);

  RowId addCaptureSession(CaptureSession session);
  [[nodiscard]] std::vector<CaptureSession> captureSessions(RowId sideId);

  /// Inserts a master's row; the file must already be in place (see importMasters).
  RowId addImage(ImageRecord image);
  [[nodiscard]] std::vector<ImageRecord> images(std::optional<RowId> sideId = std::nullopt);
  [[nodiscard]] std::optional<ImageRecord> imageByHash(const std::string& sha256);
  /// The image recorded at `path` (relative to the book), if any.
  [[nodiscard]] std::optional<ImageRecord> imageByPath(const std::string& path);

  /// Records a paradata event; fills utc and agent when empty.
  RowId recordEvent(Event event);
  [[nodiscard]] std::vector<Event> events(const EventFilter& filter = {});

  [[nodiscard]] CatalogueSummary summary();

  // Processing settings and results (catalogue_processing.cpp). Lists are newest first.
  [[nodiscard]] BookSettings bookSettings();
  /// BadInput for non-positive thresholds, a pass fraction outside (0, 1] or a
  /// non-positive x-height.
  Status setBookSettings(const BookSettings& settings);
  /// Records a reconstruction and its camera poses in one transaction; returns its id.
  RowId addReconstruction(ReconstructionRecord record, const std::vector<CameraPoseRecord>& poses);
  [[nodiscard]] std::vector<ReconstructionRecord> reconstructions(RowId sideId);
  [[nodiscard]] std::optional<ReconstructionRecord> reconstruction(RowId id);
  [[nodiscard]] std::vector<CameraPoseRecord> cameraPoses(RowId reconstructionId);
  RowId addQualityReport(QualityReportRecord record);
  [[nodiscard]] std::vector<QualityReportRecord> qualityReports(RowId sideId);
  /// Stores the next revision number of the side in `record.revision`.
  RowId addConstraintRevision(ConstraintRevisionRecord& record);
  [[nodiscard]] std::vector<ConstraintRevisionRecord> constraintRevisions(RowId sideId);
  RowId addRestoration(RestorationRecord record);
  [[nodiscard]] std::vector<RestorationRecord> restorations(RowId sideId);

  /// Calls `fn` after each committed change, on the thread that made it (GUI code must
  /// queue to its own thread); returns an id for unsubscribe. Callbacks run with the
  /// connection's lock held, so once unsubscribe returns no callback of that id is running.
  int subscribe(std::function<void(const Change&)> fn);
  void unsubscribe(int id);

  [[nodiscard]] Database& database() { return db_; }

 private:
  void notify(Change change);
  Database& db_;
  std::map<int, std::function<void(const Change&)>> subscribers_;
  int nextSubscriber_ = 1;
};

/// Current time as ISO 8601 UTC with seconds, e.g. "2026-12-14T06:25:55Z".
std::string utcNow();

}  // namespace recto::db
