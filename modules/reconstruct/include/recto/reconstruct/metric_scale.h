#pragma once
/// Metric scale of a reconstruction: the 24-patch colour checker found in the photographs
/// (OpenCV's mcc detector), its corners aligned to its patch grid (checker_corners.h),
/// triangulated with the registered cameras and compared
/// with the card's known size; or two points a known distance apart, given by the user. Then the
/// similarity that takes the model, its cameras and its points into millimetres with the table
/// at z = 0.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/reconstruct/checker_corners.h"
#include "recto/reconstruct/camera.h"
#include "recto/reconstruct/colmap_model.h"

namespace recto::reconstruct {

/// Options of the colour checker scale.
struct CheckerScaleOptions {
  /// The real card's patch grid (default pitch 18 mm, patches 16 mm: the card the synthetic
  /// folios and a ColorChecker Classic Mini-sized target carry). mcc fits its model of the
  /// 6 × 4 grid to the patches, so only the pitch fixes the size it reports; the patch side
  /// shapes the grid that refineCorners aligns.
  CheckerGrid grid;
  /// Align the patch grid to each photograph for sub-pixel corners (checker_corners.h; default
  /// on). Off: mcc's box as it reports it, a few pixels off.
  bool refineCorners = true;
  /// Photographs searched for the card, at most (default 12, the overview images come first
  /// when the model is sorted by name; 0: all).
  int maxImages = 12;
  /// Photographs are downscaled to this longer side for detection, pixels (default 2000);
  /// corners are mapped back to full resolution.
  int detectionMaxSide = 2000;
  /// Views whose corners reproject worse than this after triangulation are dropped, pixels
  /// (default 3).
  double maxReprojectionErrorPx = 3.0;
  /// At least this many views must see the card (default 2).
  int minViews = 2;
  [[nodiscard]] Status Check() const;
};

/// The card's four outer corners (mcc's "box", ordered as printed: top-left, top-right,
/// bottom-right, bottom-left) seen in one photograph.
struct CheckerObservation {
  int cameraIndex = -1;                    ///< index into SparseModel::cameras
  std::array<Eigen::Vector2d, 4> corners;  ///< full-resolution pixels
  double cost = 0.0;                       ///< mcc's fit cost (smaller is better)
  bool refined = false;                    ///< corners aligned to the patch grid (else mcc's)
};

/// What a scale measurement found.
struct MetricScale {
  double mmPerUnit = 1.0;            ///< millimetres per model unit
  double relativeUncertainty = 0.0;  ///< 1σ of mmPerUnit divided by mmPerUnit
  int views = 0;                     ///< photographs that contributed
  int refinedViews = 0;              ///< of those, with corners aligned to the patch grid
  double rmsReprojectionPx = 0.0;    ///< of the triangulated corners over those views
  std::array<Eigen::Vector3d, 4> checkerCorners;  ///< model units (checker method only)
  std::string method;                ///< "colour checker" or "two points"
};

/// Runs mcc on the photographs of `model` (files imageFolder/imageName). NotFound when no
/// photograph shows a card (or the image folder is missing), Io for an unreadable image.
Result<std::vector<CheckerObservation>> detectColourChecker(const SparseModel& model,
                                                            const std::filesystem::path& imageFolder,
                                                            const CheckerScaleOptions& options,
                                                            const JobContext& context = JobContext::none());

/// Triangulates the card's corners from `observations`, drops views that disagree (including a
/// card detected turned by 180°, whose corners are re-ordered when that fits better) and
/// compares the six corner-to-corner distances with the card's size. The uncertainty combines
/// the spread of those six estimates with a jackknife over the views. BadInput when fewer than
/// options.minViews views agree.
Result<MetricScale> scaleFromCheckerObservations(const SparseModel& model,
                                                 const std::vector<CheckerObservation>& observations,
                                                 const CheckerScaleOptions& options);

/// detectColourChecker followed by scaleFromCheckerObservations.
Result<MetricScale> scaleFromColourChecker(const SparseModel& model, const std::filesystem::path& imageFolder,
                                           const CheckerScaleOptions& options,
                                           const JobContext& context = JobContext::none());

/// The fallback: two model points (units) that the user says are `distanceMm` apart, with the
/// uncertainty of that measurement (mm, default 0). BadInput for coincident points or a
/// non-positive distance.
Result<MetricScale> scaleFromKnownDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double distanceMm,
                                           double distanceUncertaintyMm = 0.0);

/// Linear (DLT on the undistorted pinhole) then Gauss–Newton triangulation of one point seen by
/// several cameras at `pixels`; `rmsPx` receives the reprojection error. BadInput for fewer
/// than two views, a point behind a camera or a degenerate (baseline-free) configuration.
Result<Eigen::Vector3d> triangulatePoint(const std::vector<const Camera*>& cameras,
                                         const std::vector<Eigen::Vector2d>& pixels, double* rmsPx = nullptr);

/// x' = scale · rotation · x + translation.
struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return scale * (rotation * x) + translation; }
};

/// The similarity into the metric frame: millimetres, and, when `tableNormal` is non-zero,
/// rotated so that the table plane n·x + d = 0 (model units, n pointing up towards the
/// cameras) becomes z = 0 with +z up.
Similarity metricFrame(double mmPerUnit, const Eigen::Vector3d& tableNormal = Eigen::Vector3d::Zero(),
                       double tableOffset = 0.0);

/// Applies `s` to a mesh or point cloud (positions; normals rotated).
void applySimilarity(const Similarity& s, mesh::TriangleMesh& mesh);
/// Applies `s` to a sparse model: points moved, camera poses changed so that every camera
/// projects the moved points to the same pixels (intrinsics unchanged).
void applySimilarity(const Similarity& s, SparseModel& model);

}  // namespace recto::reconstruct
