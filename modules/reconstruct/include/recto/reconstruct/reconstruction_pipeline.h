#pragma once
/// The whole reconstruction of one folio side, from its photographs to a metric, textured,
/// disc-shaped sheet (issue 5): SfM (COLMAP) → metric scale (colour checker) → dense stereo →
/// Poisson surface → clean-up to the sheet → texture. Everything is written into a staging
/// folder next to the output and renamed into place at the end, so a killed run leaves no half
/// result. Output layout (fixed; scripts rely on it), all in one frame in millimetres with the
/// table at z = 0 and z up when the table was found:
///   sparse/            cameras.txt, images.txt, points3D.txt (the whole COLMAP model with its
///                      observations and tracks, in mm)
///   dense/fused.ply    oriented, coloured points
///   mesh/surface.ply   the trimmed Poisson surface;  mesh/sheet.ply  the cleaned sheet
///   texture/           folio.obj, folio.mtl, folio.png (atlas), folio.ply (vertex colours)
///   provenance/        views.ply: per vertex its blended cameras (COLMAP image ids) and weights
///   report.json        counts, reprojection error, scale and its uncertainty, step timings, hashes,
///                      notices for the user
///   log/               COLMAP's logs
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/reconstruct/colmap_sfm.h"
#include "recto/reconstruct/dense_stereo.h"
#include "recto/reconstruct/metric_scale.h"
#include "recto/reconstruct/sheet_cleanup.h"
#include "recto/reconstruct/sheet_gaps.h"
#include "recto/reconstruct/surface_mesher.h"
#include "recto/reconstruct/texture_atlas.h"
#include "recto/reconstruct/view_selection.h"

namespace recto::reconstruct {

/// Two points of the sparse model's own frame (model units) that are `distanceMm` apart: the
/// fallback scale when no colour checker is found.
struct KnownDistance {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double distanceMm = 0.0;
};

/// Options of every step; `recto-cli reconstruct` binds the common ones to flags.
struct ReconstructionOptions {
  SfmOptions sfm;
  CheckerScaleOptions checker;
  std::optional<KnownDistance> knownDistance;
  /// Without a checker or a known distance: fail (default) or go on in model units.
  bool requireScale = true;
  DenseOptions dense;
  SurfaceMeshOptions surface;
  SheetCleanupOptions cleanup;
  DataGapOptions gaps;
  ViewSelectionOptions views;
  TextureAtlasOptions texture;
  [[nodiscard]] Status Check() const;
};

/// What a reconstruction produced (also written as report.json).
struct ReconstructionReport {
  std::string colmapVersion;
  int images = 0;
  int registeredImages = 0;
  int rescuedImages = 0;          ///< of them, registered by the affine-feature rescue
  int focalResets = 0;            ///< cameras the focal-drift guard set back to their EXIF prior
  int affineImages = 0;           ///< photographs matched with affine-simulated features
  bool focalLengthsKept = false;  ///< EXIF focal lengths kept rather than refined
  Eigen::Index sparsePoints = 0;
  Eigen::Index densePoints = 0;
  Eigen::Index triangles = 0;
  double reprojectionErrorPx = 0.0;
  MetricScale scale;          ///< mmPerUnit 1 and method "none" when unscaled
  bool tableFound = false;
  SheetCleanupReport cleanup;  ///< its disc: of the final sheet, after the gaps are closed
  DataGapReport gaps;
  int atlasWidth = 0, atlasHeight = 0;
  double texelsPerMm = 0.0;
  std::vector<std::pair<std::string, double>> stepSeconds;  ///< in pipeline order
  std::map<std::string, std::string> outputHashes;          ///< relative path → SHA-256
  /// What the user should know of the result, a line each (e.g. a large piece left out).
  std::vector<std::string> notices;
  std::string json() const;                                  ///< the report.json text
};

/// Reconstructs the photographs in `imageFolder` into `outFolder` (which must not exist, or
/// be empty), working in the staging folder `outFolder.parent_path() / ("." + name +
/// ".partial")` renamed into place at the end. Errors say which step failed; a failed run
/// keeps only its logs (COLMAP's, Poisson's, Recto's) in failedFolderFor(outFolder)/log/, and
/// the message names them there; a stopped run leaves nothing; a killed one leaves its staging
/// folder, which the next run clears.
Result<ReconstructionReport> reconstructSide(const std::filesystem::path& imageFolder,
                                             const std::filesystem::path& outFolder,
                                             const ReconstructionOptions& options,
                                             const JobContext& context = JobContext::none());

/// The staging folder reconstructSide uses for `outFolder`.
std::filesystem::path stagingFolderFor(const std::filesystem::path& outFolder);
/// Where a failed run's logs go: `outFolder` + ".failed".
std::filesystem::path failedFolderFor(const std::filesystem::path& outFolder);

}  // namespace recto::reconstruct
