// Catalogue methods for processing results (schema 2): reconstructions, camera poses,
// quality reports, constraint revisions and restorations.
#include "recto/core/version.h"
#include "recto/db/catalogue.h"

namespace recto::db {
namespace {

using Table = Change::Table;
using Kind = Change::Kind;

ReconstructionRecord readReconstruction(const Statement& s) {
  ReconstructionRecord r;
  r.id = s.int64(0);
  r.sideId = s.int64(1);
  r.folder = s.text(2);
  r.createdUtc = s.text(3);
  r.agent = s.text(4);
  r.colmapVersion = s.text(5);
  r.parametersJson = s.text(6);
  r.images = s.int32(7);
  r.registeredImages = s.int32(8);
  r.sparsePoints = s.int64(9);
  r.densePoints = s.int64(10);
  r.triangles = s.int64(11);
  r.reprojectionErrorPx = s.optionalReal(12);
  r.mmPerUnit = s.optionalReal(13);
  r.scaleUncertainty = s.optionalReal(14);
  r.scaleSource = s.text(15);
  r.timingsJson = s.text(16);
  r.outputHashesJson = s.text(17);
  return r;
}

constexpr const char* kReconstructionColumns =
    "SELECT id, side_id, folder, created_utc, agent, colmap_version, parameters_json, images, "
    "registered_images, sparse_points, dense_points, triangles, reprojection_error_px, mm_per_unit, "
    "scale_uncertainty, scale_source, timings_json, output_hashes_json FROM reconstruction ";

QualityReportRecord readQualityReport(const Statement& s) {
  QualityReportRecord r;
  r.id = s.int64(0);
  r.sideId = s.int64(1);
  if (!s.isNull(2)) r.reconstructionId = s.int64(2);
  r.createdUtc = s.text(3);
  r.verdict = s.text(4);
  r.areaMm2 = s.real(5);
  r.unseenAreaMm2 = s.real(6);
  r.fractionMinimum = s.real(7);
  r.fractionIdeal = s.real(8);
  r.percentile5Dpi = s.real(9);
  r.medianDpi = s.real(10);
  r.medianAnisotropy = s.real(11);
  r.thresholdsJson = s.text(12);
  r.histogramsJson = s.text(13);
  r.worstRegionsJson = s.text(14);
  r.folder = s.text(15);
  return r;
}

RestorationRecord readRestoration(const Statement& s) {
  RestorationRecord r;
  r.id = s.int64(0);
  r.sideId = s.int64(1);
  if (!s.isNull(2)) r.reconstructionId = s.int64(2);
  if (!s.isNull(3)) r.constraintRevisionId = s.int64(3);
  r.folder = s.text(4);
  r.createdUtc = s.text(5);
  r.agent = s.text(6);
  r.parametersJson = s.text(7);
  r.energy = s.optionalReal(8);
  r.minJacobianDet = s.optionalReal(9);
  r.flipped = s.int32(10);
  r.reportJson = s.text(11);
  r.outputHashesJson = s.text(12);
  return r;
}

}  // namespace

BookSettings Catalogue::bookSettings() {
  auto lock = db_.lock();
  Statement s = db_.prepare(
      "SELECT quality_min_dpi, quality_ideal_dpi, quality_pass_fraction, nominal_x_height_mm FROM book WHERE id = 1");
  BookSettings settings;
  if (s.step()) settings = {s.real(0), s.real(1), s.real(2), s.optionalReal(3)};
  return settings;
}

Status Catalogue::setBookSettings(const BookSettings& b) {
  if (!(b.qualityMinDpi > 0) || !(b.qualityIdealDpi > 0)) {
    return Error{ErrorCode::BadInput, "quality thresholds must be positive DPI values"};
  }
  if (!(b.qualityPassFraction > 0 && b.qualityPassFraction <= 1)) {
    return Error{ErrorCode::BadInput, "the pass fraction must be in (0, 1], e.g. 0.95"};
  }
  if (b.nominalXHeightMm && !(*b.nominalXHeightMm > 0)) {
    return Error{ErrorCode::BadInput, "the nominal x-height must be a positive length in mm"};
  }
  auto lock = db_.lock();
  Transaction tx(db_);
  db_.prepare("UPDATE book SET quality_min_dpi = ?, quality_ideal_dpi = ?, quality_pass_fraction = ?, "
              "nominal_x_height_mm = ? WHERE id = 1")
      .bind(1, b.qualityMinDpi).bind(2, b.qualityIdealDpi).bind(3, b.qualityPassFraction)
      .bind(4, b.nominalXHeightMm).run();
  notify({Table::Book, Kind::Updated, 1});
  tx.commit();
  return {};
}

RowId Catalogue::addReconstruction(ReconstructionRecord r, const std::vector<CameraPoseRecord>& poses) {
  auto lock = db_.lock();
  if (r.createdUtc.empty()) r.createdUtc = utcNow();
  if (r.agent.empty()) r.agent = agentString();
  Transaction tx(db_);
  db_.prepare("INSERT INTO reconstruction(side_id, folder, created_utc, agent, colmap_version, parameters_json, "
              "images, registered_images, sparse_points, dense_points, triangles, reprojection_error_px, "
              "mm_per_unit, scale_uncertainty, scale_source, timings_json, output_hashes_json) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, r.sideId).bind(2, r.folder).bind(3, r.createdUtc).bind(4, r.agent).bind(5, r.colmapVersion)
      .bind(6, r.parametersJson).bind(7, r.images).bind(8, r.registeredImages).bind(9, r.sparsePoints)
      .bind(10, r.densePoints).bind(11, r.triangles).bind(12, r.reprojectionErrorPx).bind(13, r.mmPerUnit)
      .bind(14, r.scaleUncertainty).bind(15, r.scaleSource).bind(16, r.timingsJson).bind(17, r.outputHashesJson)
      .run();
  const RowId id = db_.lastInsertId();
  Statement insert = db_.prepare(
      "INSERT INTO camera_pose(reconstruction_id, image_id, image_name, camera_model, width, height, params_json, "
      "qw, qx, qy, qz, tx, ty, tz) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const CameraPoseRecord& p : poses) {
    insert.reset();
    insert.bind(1, id).bind(2, p.imageId).bind(3, p.imageName).bind(4, p.cameraModel).bind(5, p.width)
        .bind(6, p.height).bind(7, p.paramsJson);
    for (int k = 0; k < 4; ++k) insert.bind(8 + k, p.q[std::size_t(k)]);
    for (int k = 0; k < 3; ++k) insert.bind(12 + k, p.t[std::size_t(k)]);
    insert.run();
  }
  notify({Table::Reconstruction, Kind::Inserted, id});
  tx.commit();
  return id;
}

std::vector<ReconstructionRecord> Catalogue::reconstructions(RowId sideId) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string(kReconstructionColumns) + "WHERE side_id = ? ORDER BY id DESC");
  s.bind(1, sideId);
  std::vector<ReconstructionRecord> out;
  while (s.step()) out.push_back(readReconstruction(s));
  return out;
}

std::optional<ReconstructionRecord> Catalogue::reconstruction(RowId id) {
  auto lock = db_.lock();
  Statement s = db_.prepare(std::string(kReconstructionColumns) + "WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return readReconstruction(s);
}

std::vector<CameraPoseRecord> Catalogue::cameraPoses(RowId reconstructionId) {
  auto lock = db_.lock();
  Statement s = db_.prepare(
      "SELECT id, reconstruction_id, image_id, image_name, camera_model, width, height, params_json, "
      "qw, qx, qy, qz, tx, ty, tz FROM camera_pose WHERE reconstruction_id = ? ORDER BY image_name");
  s.bind(1, reconstructionId);
  std::vector<CameraPoseRecord> out;
  while (s.step()) {
    CameraPoseRecord p;
    p.id = s.int64(0);
    p.reconstructionId = s.int64(1);
    if (!s.isNull(2)) p.imageId = s.int64(2);
    p.imageName = s.text(3);
    p.cameraModel = s.text(4);
    p.width = s.int32(5);
    p.height = s.int32(6);
    p.paramsJson = s.text(7);
    for (int k = 0; k < 4; ++k) p.q[std::size_t(k)] = s.real(8 + k);
    for (int k = 0; k < 3; ++k) p.t[std::size_t(k)] = s.real(12 + k);
    out.push_back(std::move(p));
  }
  return out;
}

RowId Catalogue::addQualityReport(QualityReportRecord r) {
  auto lock = db_.lock();
  if (r.createdUtc.empty()) r.createdUtc = utcNow();
  Transaction tx(db_);
  db_.prepare("INSERT INTO quality_report(side_id, reconstruction_id, created_utc, verdict, area_mm2, "
              "unseen_area_mm2, fraction_minimum, fraction_ideal, percentile5_dpi, median_dpi, median_anisotropy, "
              "thresholds_json, histograms_json, worst_regions_json, folder) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, r.sideId).bind(2, r.reconstructionId).bind(3, r.createdUtc).bind(4, r.verdict).bind(5, r.areaMm2)
      .bind(6, r.unseenAreaMm2).bind(7, r.fractionMinimum).bind(8, r.fractionIdeal).bind(9, r.percentile5Dpi)
      .bind(10, r.medianDpi).bind(11, r.medianAnisotropy).bind(12, r.thresholdsJson).bind(13, r.histogramsJson)
      .bind(14, r.worstRegionsJson).bind(15, r.folder).run();
  const RowId id = db_.lastInsertId();
  notify({Table::QualityReport, Kind::Inserted, id});
  tx.commit();
  return id;
}

std::vector<QualityReportRecord> Catalogue::qualityReports(RowId sideId) {
  auto lock = db_.lock();
  Statement s = db_.prepare(
      "SELECT id, side_id, reconstruction_id, created_utc, verdict, area_mm2, unseen_area_mm2, fraction_minimum, "
      "fraction_ideal, percentile5_dpi, median_dpi, median_anisotropy, thresholds_json, histograms_json, "
      "worst_regions_json, folder FROM quality_report WHERE side_id = ? ORDER BY id DESC");
  s.bind(1, sideId);
  std::vector<QualityReportRecord> out;
  while (s.step()) out.push_back(readQualityReport(s));
  return out;
}

RowId Catalogue::addConstraintRevision(ConstraintRevisionRecord& r) {
  auto lock = db_.lock();
  if (r.createdUtc.empty()) r.createdUtc = utcNow();
  Transaction tx(db_);
  Statement next = db_.prepare("SELECT coalesce(max(revision), 0) + 1 FROM constraint_revision WHERE side_id = ?");
  next.bind(1, r.sideId);
  next.step();
  r.revision = next.int32(0);
  db_.prepare("INSERT INTO constraint_revision(side_id, revision, created_utc, author, file, sha256, counts_json) "
              "VALUES (?, ?, ?, ?, ?, ?, ?)")
      .bind(1, r.sideId).bind(2, r.revision).bind(3, r.createdUtc).bind(4, r.author).bind(5, r.file)
      .bind(6, r.sha256).bind(7, r.countsJson).run();
  r.id = db_.lastInsertId();
  notify({Table::ConstraintRevision, Kind::Inserted, r.id});
  tx.commit();
  return r.id;
}

std::vector<ConstraintRevisionRecord> Catalogue::constraintRevisions(RowId sideId) {
  auto lock = db_.lock();
  Statement s = db_.prepare(
      "SELECT id, side_id, revision, created_utc, author, file, sha256, counts_json FROM constraint_revision "
      "WHERE side_id = ? ORDER BY revision DESC");
  s.bind(1, sideId);
  std::vector<ConstraintRevisionRecord> out;
  while (s.step()) {
    out.push_back({s.int64(0), s.int64(1), s.int32(2), s.text(3), s.text(4), s.text(5), s.text(6), s.text(7)});
  }
  return out;
}

RowId Catalogue::addRestoration(RestorationRecord r) {
  auto lock = db_.lock();
  if (r.createdUtc.empty()) r.createdUtc = utcNow();
  if (r.agent.empty()) r.agent = agentString();
  Transaction tx(db_);
  db_.prepare("INSERT INTO restoration(side_id, reconstruction_id, constraint_revision_id, folder, created_utc, "
              "agent, parameters_json, energy, min_jacobian_det, flipped, report_json, output_hashes_json) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, r.sideId).bind(2, r.reconstructionId).bind(3, r.constraintRevisionId).bind(4, r.folder)
      .bind(5, r.createdUtc).bind(6, r.agent).bind(7, r.parametersJson).bind(8, r.energy).bind(9, r.minJacobianDet)
      .bind(10, r.flipped).bind(11, r.reportJson).bind(12, r.outputHashesJson).run();
  const RowId id = db_.lastInsertId();
  notify({Table::Restoration, Kind::Inserted, id});
  tx.commit();
  return id;
}

std::vector<RestorationRecord> Catalogue::restorations(RowId sideId) {
  auto lock = db_.lock();
  Statement s = db_.prepare(
      "SELECT id, side_id, reconstruction_id, constraint_revision_id, folder, created_utc, agent, parameters_json, "
      "energy, min_jacobian_det, flipped, report_json, output_hashes_json FROM restoration WHERE side_id = ? "
      "ORDER BY id DESC");
  s.bind(1, sideId);
  std::vector<RestorationRecord> out;
  while (s.step()) out.push_back(readRestoration(s));
  return out;
}

}  // namespace recto::db
