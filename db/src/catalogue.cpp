#include "recto/db/catalogue.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <ctime>
#include <regex>

#include "recto/core/version.h"

namespace recto::db {
namespace {

using Table = Change::Table;
using Kind = Change::Kind;

constexpr const char* kFolioColumns =
    "id, label, folio_group, position, planar_distortion, shrinking, tears, calcite, "
    "gelatinisation, ink_loss, damage_notes";

Folio readFolio(const Statement& s) {
  Folio f;
  f.id = s.int64(0);
  f.label = s.text(1);
  f.group = s.text(2);
  f.position = s.int32(3);
  f.damage = {s.int32(4), s.int32(5), s.int32(6), s.int32(7), s.int32(8), s.int32(9), s.text(10)};
  return f;
}

constexpr const char* kSideSelect =
    "SELECT s.id, s.folio_id, f.label, s.face, s.blank, s.status, "
    "(SELECT count(*) FROM image i WHERE i.side_id = s.id) "
    "FROM side s JOIN folio f ON f.id = s.folio_id ";

Side readSide(const Statement& s) {
  Side side;
  side.id = s.int64(0);
  side.folioId = s.int64(1);
  side.folioLabel = s.text(2);
  side.face = faceFromString(s.text(3)).value_or(Face::Recto);
  side.blank = s.int64(4) != 0;
  side.status = sideStatusFromString(s.text(5)).value_or(SideStatus::New);
  side.imageCount = s.int32(6);
  return side;
}

constexpr const char* kImageColumns =
    "id, side_id, session_id, path, original_name, sha256, bytes, width, height, format, make, "
    "model, lens, focal_length_mm, exposure_s, f_number, iso, taken, role, imported_utc";

ImageRecord readImage(const Statement& s) {
  ImageRecord r;
  r.id = s.int64(0);
  r.sideId = s.int64(1);
  r.sessionId = s.optionalInt64(2);
  r.path = s.text(3);
  r.originalName = s.text(4);
  r.sha256 = s.text(5);
  r.bytes = s.int64(6);
  r.width = s.int32(7);
  r.height = s.int32(8);
  r.format = s.text(9);
  r.make = s.text(10);
  r.model = s.text(11);
  r.lens = s.text(12);
  r.focalLengthMm = s.optionalReal(13);
  r.exposureTimeS = s.optionalReal(14);
  r.fNumber = s.optionalReal(15);
  r.iso = s.optionalInt64(16);
  r.taken = s.text(17);
  r.role = imageRoleFromString(s.text(18)).value_or(ImageRole::CloseUp);
  r.importedUtc = s.text(19);
  return r;
}

bool validLabel(const std::string& label) {
  static const std::regex pattern("[A-Za-z0-9][A-Za-z0-9._-]{0,63}");
  return std::regex_match(label, pattern);
}

Status checkDamage(const DamageAssessment& d) {
  for (int grade : {d.planarDistortion, d.shrinking, d.tears, d.calcite, d.gelatinisation, d.inkLoss}) {
    if (grade < 0 || grade > 3) return Error{ErrorCode::BadInput, "damage grades run from 0 to 3"};
  }
  return {};
}

std::string hashesJson(const std::vector<std::string>& hashes) { return nlohmann::json(hashes).dump(); }

std::vector<std::string> hashesFromJson(const std::string& text) {
  try {
    return nlohmann::json::parse(text).get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception&) {
    return {};
  }
}

}  // namespace

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

Catalogue::Catalogue(Database& db) : db_(db) {}

void Catalogue::notify(Change change) {
  db_.afterCommit([this, change] {
    for (auto& [id, fn] : subscribers_) fn(change);
  });
}

int Catalogue::subscribe(std::function<void(const Change&)> fn) {
  auto lock = db_.lock();
  const int id = nextSubscriber_++;
  subscribers_.emplace(id, std::move(fn));
  return id;
}

void Catalogue::unsubscribe(int id) {
  auto lock = db_.lock();
  subscribers_.erase(id);
}

BookInfo Catalogue::bookInfo() {
  auto lock = db_.lock();
  Statement s = db_.prepare("SELECT title, institution, shelfmark, notes, created_utc FROM book WHERE id = 1");
  BookInfo info;
  if (s.step()) info = {s.text(0), s.text(1), s.text(2), s.text(3), s.text(4)};
  return info;
}

void Catalogue::setBookInfo(const BookInfo& info) {
  auto lock = db_.lock();
  Transaction tx(db_);
  db_.prepare("UPDATE book SET title = ?, institution = ?, shelfmark = ?, notes = ? WHERE id = 1")
      .bind(1, info.title).bind(2, info.institution).bind(3, info.shelfmark).bind(4, info.notes).run();
  notify({Table::Book, Kind::Updated, 1});
  tx.commit();
}

Result<Folio> Catalogue::addFolio(const std::string& label, const std::string& group,
                                  std::optional<int> position) {
  auto lock = db_.lock();
  if (!validLabel(label)) {
    return Error{ErrorCode::BadInput, "invalid folio label \"" + label +
                                          "\" (use letters, digits, '.', '-', '_', e.g. A1)"};
  }
  if (findFolio(label)) return Error{ErrorCode::Conflict, "folio " + label + " already exists"};
  Transaction tx(db_);
  if (!position) {
    Statement s = db_.prepare("SELECT coalesce(max(position), 0) + 1 FROM folio");
    s.step();
    position = s.int32(0);
  }
  db_.prepare("INSERT INTO folio(label, folio_group, position) VALUES (?, ?, ?)")
      .bind(1, label).bind(2, group).bind(3, *position).run();
  Folio folio;
  folio.id = db_.lastInsertId();
  folio.label = label;
  folio.group = group;
  folio.position = *position;
  Statement addSide = db_.prepare("INSERT INTO side(folio_id, face) VALUES (?, ?)");
  for (Face face : {Face::Recto, Face::Verso}) {
    addSide.bind(1, folio.id).bind(2, toString(face));
    addSide.run();
    notify({Table::Side, Kind::Inserted, db_.lastInsertId()});
  }
  notify({Table::Folio, Kind::Inserted, folio.id});
  tx.commit();
  return folio;
}

Status Catalogue::updateFolio(const Folio& folio) {
  auto lock = db_.lock();
  if (!validLabel(folio.label)) return Error{ErrorCode::BadInput, "invalid folio label \"" + folio.label + "\""};
  if (auto s = checkDamage(folio.damage); !s) return s;
  if (auto other = findFolio(folio.label); other && other->id != folio.id) {
    return Error{ErrorCode::Conflict, "folio " + folio.label + " already exists"};
  }
  Transaction tx(db_);
  const DamageAssessment& d = folio.damage;
  db_.prepare("UPDATE folio SET label = ?, folio_group = ?, position = ?, planar_distortion = ?, "
              "shrinking = ?, tears = ?, calcite = ?, gelatinisation = ?, ink_loss = ?, "
              "damage_notes = ? WHERE id = ?")
      .bind(1, folio.label).bind(2, folio.group).bind(3, folio.position).bind(4, d.planarDistortion)
      .bind(5, d.shrinking).bind(6, d.tears).bind(7, d.calcite).bind(8, d.gelatinisation)
      .bind(9, d.inkLoss).bind(10, d.notes).bind(11, folio.id).run();
  if (db_.changes() == 0) return Error{ErrorCode::NotFound, "no folio with id " + std::to_string(folio.id)};
  notify({Table::Folio, Kind::Updated, folio.id});
  tx.commit();
  return {};
}

Status Catalogue::removeFolio(RowId id) {
  auto lock = db_.lock();
  auto existing = folio(id);
  if (!existing) return Error{ErrorCode::NotFound, "no folio with id " + std::to_string(id)};
  Statement images = db_.prepare("SELECT count(*) FROM image i JOIN side s ON s.id = i.side_id WHERE s.folio_id = ?");
  images.bind(1, id);
  images.step();
  if (images.int64(0) > 0) {
    return Error{ErrorCode::Conflict, "folio " + existing->label + " has " + std::to_string(images.int64(0)) +
                                          " master images; it cannot be removed"};
  }
  Transaction tx(db_);
  for (const Side& side : sides(id)) notify({Table::Side, Kind::Deleted, side.id});
  db_.prepare("DELETE FROM capture_session WHERE side_id IN (SELECT id FROM side WHERE folio_id = ?)").bind(1, id).run();
  db_.prepare("DELETE FROM folio WHERE id = ?").bind(1, id).run();  // sides cascade
  notify({Table::Folio, Kind::Deleted, id});
  tx.commit();
  return {};
}

std::vector<Folio> Catalogue::folios() {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string("SELECT ") + kFolioColumns + " FROM folio ORDER BY position, label");
  std::vector<Folio> out;
  while (s.step()) out.push_back(readFolio(s));
  return out;
}

std::optional<Folio> Catalogue::folio(RowId id) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string("SELECT ") + kFolioColumns + " FROM folio WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return readFolio(s);
}

std::optional<Folio> Catalogue::findFolio(const std::string& label) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string("SELECT ") + kFolioColumns + " FROM folio WHERE label = ?");
  s.bind(1, label);
  if (!s.step()) return std::nullopt;
  return readFolio(s);
}

std::vector<Side> Catalogue::sides(std::optional<RowId> folioId) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string(kSideSelect) + (folioId ? "WHERE s.folio_id = ? " : "") +
                            "ORDER BY f.position, f.label, s.face");
  if (folioId) s.bind(1, *folioId);
  std::vector<Side> out;
  while (s.step()) out.push_back(readSide(s));
  return out;
}

std::optional<Side> Catalogue::side(RowId id) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string(kSideSelect) + "WHERE s.id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return readSide(s);
}

Result<Side> Catalogue::findSide(const std::string& label) {
  auto lock = db_.lock();
  static const std::regex pattern(R"(^(.+?)[ _-]?(r|v|recto|verso)$)", std::regex::icase);
  std::smatch m;
  if (!std::regex_match(label, m, pattern)) {
    return Error{ErrorCode::BadInput, "\"" + label + "\" is not a side label (folio label + r or v, e.g. A1r)"};
  }
  const std::string folioLabel = m[1].str();
  const Face face = faceFromString(m[2].str()).value_or(Face::Recto);
  Statement s = db_.prepare(std::string(kSideSelect) + "WHERE f.label = ? AND s.face = ?");
  s.bind(1, folioLabel).bind(2, toString(face));
  if (!s.step()) return Error{ErrorCode::NotFound, "no side " + label + " in this book (add folio " + folioLabel + " first)"};
  return readSide(s);
}

void Catalogue::setSideStatus(RowId sideId, SideStatus status) {
  auto lock = db_.lock();
  Transaction tx(db_);
  db_.prepare("UPDATE side SET status = ? WHERE id = ?").bind(1, toString(status)).bind(2, sideId).run();
  notify({Table::Side, Kind::Updated, sideId});
  tx.commit();
}

void Catalogue::setSideBlank(RowId sideId, bool blank) {
  auto lock = db_.lock();
  Transaction tx(db_);
  db_.prepare("UPDATE side SET blank = ? WHERE id = ?").bind(1, blank ? 1 : 0).bind(2, sideId).run();
  notify({Table::Side, Kind::Updated, sideId});
  tx.commit();
}

RowId Catalogue::addCaptureSession(CaptureSession session) {
  auto lock = db_.lock();
  if (session.startedUtc.empty()) session.startedUtc = utcNow();
  Transaction tx(db_);
  db_.prepare("INSERT INTO capture_session(side_id, started_utc, operator, camera_body, lens, lighting, notes) "
              "VALUES (?, ?, ?, ?, ?, ?, ?)")
      .bind(1, session.sideId).bind(2, session.startedUtc).bind(3, session.operatorName)
      .bind(4, session.cameraBody).bind(5, session.lens).bind(6, session.lighting).bind(7, session.notes).run();
  const RowId id = db_.lastInsertId();
  notify({Table::CaptureSession, Kind::Inserted, id});
  tx.commit();
  return id;
}

std::vector<CaptureSession> Catalogue::captureSessions(RowId sideId) {
  auto lock = db_.lock();
  Statement s = db_.prepare("SELECT id, side_id, started_utc, operator, camera_body, lens, lighting, notes "
                            "FROM capture_session WHERE side_id = ? ORDER BY id");
  s.bind(1, sideId);
  std::vector<CaptureSession> out;
  while (s.step()) {
    out.push_back({s.int64(0), s.int64(1), s.text(2), s.text(3), s.text(4), s.text(5), s.text(6), s.text(7)});
  }
  return out;
}

RowId Catalogue::addImage(ImageRecord r) {
  auto lock = db_.lock();
  if (r.importedUtc.empty()) r.importedUtc = utcNow();
  Transaction tx(db_);
  db_.prepare("INSERT INTO image(side_id, session_id, path, original_name, sha256, bytes, width, height, "
              "format, make, model, lens, focal_length_mm, exposure_s, f_number, iso, taken, role, "
              "imported_utc) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, r.sideId).bind(2, r.sessionId).bind(3, r.path).bind(4, r.originalName)
      .bind(5, r.sha256).bind(6, r.bytes).bind(7, r.width).bind(8, r.height).bind(9, r.format)
      .bind(10, r.make).bind(11, r.model).bind(12, r.lens).bind(13, r.focalLengthMm)
      .bind(14, r.exposureTimeS).bind(15, r.fNumber).bind(16, r.iso).bind(17, r.taken)
      .bind(18, toString(r.role)).bind(19, r.importedUtc).run();
  const RowId id = db_.lastInsertId();
  notify({Table::Image, Kind::Inserted, id});
  notify({Table::Side, Kind::Updated, r.sideId});
  tx.commit();
  return id;
}

std::vector<ImageRecord> Catalogue::images(std::optional<RowId> sideId) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string("SELECT ") + kImageColumns + " FROM image " +
                            (sideId ? "WHERE side_id = ? " : "") + "ORDER BY side_id, path");
  if (sideId) s.bind(1, *sideId);
  std::vector<ImageRecord> out;
  while (s.step()) out.push_back(readImage(s));
  return out;
}

std::optional<ImageRecord> Catalogue::imageByHash(const std::string& sha256) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string("SELECT ") + kImageColumns + " FROM image WHERE sha256 = ?");
  s.bind(1, sha256);
  if (!s.step()) return std::nullopt;
  return readImage(s);
}

std::optional<ImageRecord> Catalogue::imageByPath(const std::string& path) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string("SELECT ") + kImageColumns + " FROM image WHERE path = ?");
  s.bind(1, path);
  if (!s.step()) return std::nullopt;
  return readImage(s);
}

RowId Catalogue::recordEvent(Event e) {
  auto lock = db_.lock();
  if (e.utc.empty()) e.utc = utcNow();
  if (e.agent.empty()) e.agent = agentString();
  Transaction tx(db_);
  db_.prepare("INSERT INTO event(event_type, utc, agent, parameters_json, input_hashes, output_hashes, "
              "outcome, message, folio_id, side_id) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, e.type).bind(2, e.utc).bind(3, e.agent).bind(4, e.parametersJson)
      .bind(5, hashesJson(e.inputHashes)).bind(6, hashesJson(e.outputHashes))
      .bind(7, toString(e.outcome)).bind(8, e.message).bind(9, e.folioId).bind(10, e.sideId).run();
  const RowId id = db_.lastInsertId();
  notify({Table::Event, Kind::Inserted, id});
  tx.commit();
  return id;
}

std::vector<Event> Catalogue::events(const EventFilter& filter) {
  auto lock = db_.lock();
  std::string sql =
      "SELECT id, event_type, utc, agent, parameters_json, input_hashes, output_hashes, outcome, "
      "message, folio_id, side_id FROM event WHERE 1 = 1";
  if (filter.folioId) sql += " AND (folio_id = :folio OR side_id IN (SELECT id FROM side WHERE folio_id = :folio))";
  if (filter.sideId) sql += " AND side_id = :side";
  if (!filter.type.empty()) sql += " AND event_type = :type";
  sql += " ORDER BY id DESC";
  if (filter.limit > 0) sql += " LIMIT " + std::to_string(filter.limit);
  Statement s = db_.prepare(sql);
  // Named parameters get indices in order of first appearance; :folio is used twice.
  int index = 1;
  if (filter.folioId) s.bind(index++, *filter.folioId);
  if (filter.sideId) s.bind(index++, *filter.sideId);
  if (!filter.type.empty()) s.bind(index++, filter.type);
  std::vector<Event> out;
  while (s.step()) {
    Event e;
    e.id = s.int64(0);
    e.type = s.text(1);
    e.utc = s.text(2);
    e.agent = s.text(3);
    e.parametersJson = s.text(4);
    e.inputHashes = hashesFromJson(s.text(5));
    e.outputHashes = hashesFromJson(s.text(6));
    e.outcome = outcomeFromString(s.text(7)).value_or(Outcome::Failure);
    e.message = s.text(8);
    e.folioId = s.optionalInt64(9);
    e.sideId = s.optionalInt64(10);
    out.push_back(std::move(e));
  }
  return out;
}

CatalogueSummary Catalogue::summary() {
  auto lock = db_.lock();
  CatalogueSummary out;
  Statement s = db_.prepare(
      "SELECT (SELECT count(*) FROM folio), (SELECT count(*) FROM side), "
      "(SELECT count(*) FROM side WHERE blank = 1), (SELECT count(*) FROM image), "
      "(SELECT coalesce(sum(bytes), 0) FROM image), (SELECT count(*) FROM event)");
  s.step();
  out.folios = s.int32(0);
  out.sides = s.int32(1);
  out.blankSides = s.int32(2);
  out.images = s.int32(3);
  out.imageBytes = s.int64(4);
  out.events = s.int32(5);
  Statement byStatus = db_.prepare("SELECT status, count(*) FROM side GROUP BY status");
  while (byStatus.step()) {
    if (auto st = sideStatusFromString(byStatus.text(0))) out.sidesByStatus.emplace_back(*st, byStatus.int32(1));
  }
  return out;
}

}  // namespace recto::db
