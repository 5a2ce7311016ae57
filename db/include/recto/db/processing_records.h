#pragma once
/// Typed rows of what processing made of a side (schema 2): reconstructions and their camera
/// poses, quality reports, restoration constraint revisions and restorations. Folders and
/// files are relative to the book folder; JSON columns are passed through as text.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "recto/db/records.h"

namespace recto::db {

struct ReconstructionRecord {
  RowId id = 0;
  RowId sideId = 0;
  std::string folder;        ///< derived/<side>/<run>
  std::string createdUtc;    ///< set by the catalogue when empty
  std::string agent;         ///< set to Recto's name and version when empty
  std::string colmapVersion;
  std::string parametersJson = "{}";
  int images = 0;
  int registeredImages = 0;
  std::int64_t sparsePoints = 0;
  std::int64_t densePoints = 0;
  std::int64_t triangles = 0;
  std::optional<double> reprojectionErrorPx;
  std::optional<double> mmPerUnit;
  std::optional<double> scaleUncertainty;  ///< relative
  std::string scaleSource;                 ///< "colour-checker", "two-points", "none"
  std::string timingsJson = "{}";
  std::string outputHashesJson = "{}";
};

/// A registered camera in a reconstruction's metric frame (world → camera: q, t).
struct CameraPoseRecord {
  RowId id = 0;
  RowId reconstructionId = 0;
  std::optional<RowId> imageId;  ///< the master it was computed from, when known
  std::string imageName;
  std::string cameraModel;       ///< COLMAP's name, e.g. "SIMPLE_RADIAL"
  int width = 0;
  int height = 0;
  std::string paramsJson = "[]";
  std::array<double, 4> q{1, 0, 0, 0};  ///< qw, qx, qy, qz
  std::array<double, 3> t{0, 0, 0};
};

struct QualityReportRecord {
  RowId id = 0;
  RowId sideId = 0;
  std::optional<RowId> reconstructionId;
  std::string createdUtc;
  std::string verdict;  ///< "fail", "pass", "ideal"
  double areaMm2 = 0;
  double unseenAreaMm2 = 0;
  double fractionMinimum = 0;
  double fractionIdeal = 0;
  double percentile5Dpi = 0;
  double medianDpi = 0;
  double medianAnisotropy = 0;
  std::string thresholdsJson = "{}";
  std::string histogramsJson = "{}";
  std::string worstRegionsJson = "[]";
  std::string folder;
};

struct ConstraintRevisionRecord {
  RowId id = 0;
  RowId sideId = 0;
  int revision = 0;  ///< set by the catalogue: one more than the side's last
  std::string createdUtc;
  std::string author;
  std::string file;
  std::string sha256;
  std::string countsJson = "{}";
};

struct RestorationRecord {
  RowId id = 0;
  RowId sideId = 0;
  std::optional<RowId> reconstructionId;
  std::optional<RowId> constraintRevisionId;
  std::string folder;
  std::string createdUtc;
  std::string agent;
  std::string parametersJson = "{}";
  std::optional<double> energy;
  std::optional<double> minJacobianDet;
  int flipped = 0;
  std::string reportJson = "{}";
  std::string outputHashesJson = "{}";
};

}  // namespace recto::db
