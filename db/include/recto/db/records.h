#pragma once
/// Typed rows of the book catalogue, as the db API returns and accepts them.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace recto::db {

using RowId = std::int64_t;

enum class Face { Recto, Verso };
/// Where a side stands in the pipeline; the Catalogue dock shows it as an icon.
enum class SideStatus { New, Captured, Reconstructed, QaPassed, QaFailed, Restored, Exported };
/// What a photograph shows: the whole sheet, a part, or a detail.
enum class ImageRole { Overview, CloseUp, Macro };
enum class Outcome { Success, Partial, Failure };

const char* toString(Face face);
const char* toString(SideStatus status);
const char* toString(ImageRole role);
const char* toString(Outcome outcome);
std::optional<Face> faceFromString(const std::string& text);        ///< "recto"/"r", "verso"/"v"
std::optional<SideStatus> sideStatusFromString(const std::string& text);
std::optional<ImageRole> imageRoleFromString(const std::string& text);  ///< also "closeup"
std::optional<Outcome> outcomeFromString(const std::string& text);

struct BookInfo {
  std::string title;
  std::string institution;
  std::string shelfmark;   ///< shelfmark or archive reference
  std::string notes;
  std::string createdUtc;  ///< set by the catalogue
};

/// How processing treats this book's sides: quality thresholds (a side passes QA when
/// qualityPassFraction of its area reaches qualityMinDpi; "ideal" at qualityIdealDpi) and the
/// script's x-height to which restorations are scaled (nullopt = as detected).
struct BookSettings {
  double qualityMinDpi = 300.0;
  double qualityIdealDpi = 600.0;
  double qualityPassFraction = 0.95;
  std::optional<double> nominalXHeightMm;
};

/// Damage grades 0 (none) to 3 (severe); gelatinisation 0 = none, 1–3 = G1–G3.
struct DamageAssessment {
  int planarDistortion = 0;
  int shrinking = 0;
  int tears = 0;
  int calcite = 0;
  int gelatinisation = 0;
  int inkLoss = 0;
  std::string notes;
  bool operator==(const DamageAssessment&) const = default;
};

struct Folio {
  RowId id = 0;
  std::string label;   ///< e.g. "A1"
  std::string group;   ///< e.g. the livery company
  int position = 0;    ///< order within the book
  DamageAssessment damage;
  bool operator==(const Folio&) const = default;
};

struct Side {
  RowId id = 0;
  RowId folioId = 0;
  std::string folioLabel;
  Face face = Face::Recto;
  bool blank = false;
  SideStatus status = SideStatus::New;
  int imageCount = 0;  ///< masters recorded for this side
  /// "A1r" / "A1v": how commands and the GUI name a side.
  [[nodiscard]] std::string label() const;
};

struct CaptureSession {
  RowId id = 0;
  RowId sideId = 0;
  std::string startedUtc;
  std::string operatorName;
  std::string cameraBody;
  std::string lens;
  std::string lighting;
  std::string notes;
};

/// A master photograph as recorded in the catalogue.
struct ImageRecord {
  RowId id = 0;
  RowId sideId = 0;
  std::optional<RowId> sessionId;
  std::string path;          ///< relative to the book folder, e.g. "masters/A1r/IMG_0001.JPG"
  std::string originalName;  ///< file name it was imported from
  std::string sha256;
  std::int64_t bytes = 0;
  int width = 0;
  int height = 0;
  std::string format;
  std::string make;
  std::string model;
  std::string lens;
  std::optional<double> focalLengthMm;
  std::optional<double> exposureTimeS;
  std::optional<double> fNumber;
  std::optional<std::int64_t> iso;
  std::string taken;
  ImageRole role = ImageRole::CloseUp;
  std::string importedUtc;
};

/// One paradata event (PREMIS-style): what was done, when, by which software, with what.
struct Event {
  RowId id = 0;
  std::string type;            ///< "import", "fsck", "folio-add", ...
  std::string utc;             ///< set by the catalogue when empty
  std::string agent;           ///< set to Recto's name and version when empty
  std::string parametersJson = "{}";
  std::vector<std::string> inputHashes;
  std::vector<std::string> outputHashes;
  Outcome outcome = Outcome::Success;
  std::string message;
  std::optional<RowId> folioId;
  std::optional<RowId> sideId;
};

/// Which events to list; empty fields match everything.
struct EventFilter {
  std::optional<RowId> folioId;  ///< events of this folio or of its sides
  std::optional<RowId> sideId;
  std::string type;
  int limit = 0;  ///< 0 = all, newest first
};

/// Counts for `book info` and the main window's status bar.
struct CatalogueSummary {
  int folios = 0;
  int sides = 0;
  int blankSides = 0;
  int images = 0;
  std::int64_t imageBytes = 0;
  int events = 0;
  std::vector<std::pair<SideStatus, int>> sidesByStatus;
};

/// A change the catalogue committed, for models that mirror it.
struct Change {
  enum class Table { Book, Folio, Side, CaptureSession, Image, Event, Reconstruction, QualityReport,
                     ConstraintRevision, Restoration };
  enum class Kind { Inserted, Updated, Deleted };
  Table table = Table::Book;
  Kind kind = Kind::Updated;
  RowId id = 0;
};

}  // namespace recto::db
