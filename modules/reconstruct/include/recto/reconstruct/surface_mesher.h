#pragma once
/// Surface from the dense points: screened Poisson reconstruction (Kazhdan & Hoppe 2013) by
/// COLMAP's `poisson_mesher`, run as a child process, then trimmed to where the points are.
///
/// Why COLMAP's mesher and not CGAL's Poisson_reconstruction_function: COLMAP ships Kazhdan's
/// screened, adaptive-octree PoissonRecon, multi-threaded, which meshes a few hundred thousand
/// points at depth 10 in seconds on two cores; CGAL 5.5's implementation solves the unscreened
/// equation on a refined Delaunay triangulation and then runs a separate surface mesher, single
/// threaded, and without screening it pulls open, thin sheets away from the points near their
/// edges (CGAL's speed was not measured here). COLMAP is already a
/// dependency (structure from motion). Its own density trim is switched off (it can remove
/// nearly everything on evenly dense points); Recto trims by distance to and density of the
/// input points instead, which does not depend on PoissonRecon's sampling-density estimate.
#include <filesystem>
#include <string>
#include <vector>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"

namespace recto::reconstruct {

/// Options of trimToPoints.
struct PointTrimOptions {
  /// Faces with a vertex farther than this many point spacings from every input point are
  /// removed (default 3): Poisson's closed surface away from the data, membranes over holes.
  double maxDistanceSpacings = 3.0;
  /// Faces with a vertex that has fewer input points than this within `densityRadiusSpacings`
  /// spacings are removed (0, the default: no density test; an evenly sampled surface has
  /// about 50 within 4 spacings): thin fringes of stray points. Since the dense step weights
  /// its window by grey level, such fringes off the sheet's edge are rare, and 3 within 4
  /// spacings cut cracks a few millimetres inside the edge whose islands the clean-up then
  /// dropped: on the crumpled folio's cloud 88.0 % of the sheet within 1 mm (RMS 0.30 mm)
  /// against 89.3 % (0.34 mm) without the test (bench/reconstruct/README.md).
  int minNeighbours = 0;
  double densityRadiusSpacings = 4.0;
  /// A piece the tests above would cut out that kept faces enclose and that has at most this
  /// many squared spacings of area stays (default 600; 0: none). Such a piece is a gap where the
  /// stereo found no points on parchment that is there: on the synthetic folio (0.21 mm
  /// spacing) up to 27 mm², a disc 5.8 mm across, smaller than its holes (10–24 mm across).
  /// Cut out, each gap left a hole in the sheet that the clean-up filled with a flat fan or kept
  /// (one run: 1071 fanned and 44 kept; with this default, 0 and 5, where the truth has 2).
  double maxGapAreaSpacings = 600.0;
  [[nodiscard]] Status Check() const;
};

/// Options of meshPointCloud; bound to `recto-cli mesh` flags.
struct SurfaceMeshOptions {
  /// The colmap executable (default "colmap", looked up in PATH).
  std::string colmapExecutable = "colmap";
  /// Octree depth (default 0: chosen so that a voxel is about `voxelSpacings` point spacings
  /// over the cloud's extent, clamped to 6–maxAutomaticDepth).
  int depth = 0;
  /// Deepest automatic octree (default 10). On the default synthetic folio (400k points over
  /// the sheet, table and checker) depth 11 took 8 minutes of the 2-core budget and depth 10
  /// about 2, with voxels of 0.6 mm, three times finer than the edges of the 50k-triangle
  /// sheet the clean-up remeshes to.
  int maxAutomaticDepth = 10;
  /// Voxel size in point spacings for the automatic depth (default 1.5).
  double voxelSpacings = 1.5;
  /// Screening weight: how strongly the surface is pulled through the points (default 1).
  double pointWeight = 1.0;
  /// Points outside the box of their outlierQuantile and 1 − outlierQuantile coordinates,
  /// enlarged on every side by outlierMargin × its longest side, are stray and left out (default
  /// 0.005 and 0.1; quantile 0: none). PoissonRecon's cube spans every point, so on the crumpled
  /// folio's cloud a few stray points 300 mm off set its voxel at 0.7 mm instead of 0.45 mm.
  double outlierQuantile = 0.005, outlierMargin = 0.1;
  /// Threads for PoissonRecon (default 0: all cores).
  int threads = 0;
  /// Trimming of the Poisson surface.
  PointTrimOptions trim;
  [[nodiscard]] Status Check() const;
};

/// What meshPointCloud produced.
struct SurfaceMeshResult {
  mesh::TriangleMesh mesh;   ///< trimmed surface in the cloud's units, colour of the nearest point
  double pointSpacing = 0;   ///< median nearest-neighbour distance of the points kept (strays left out), their units
  int depth = 0;             ///< octree depth used
  Eigen::Index poissonFaces = 0;  ///< faces before trimming
  Eigen::Index strayPoints = 0;   ///< left out as outside the box of the points (outlierQuantile)
  std::filesystem::path logFile;  ///< COLMAP's output
  double seconds = 0;
};

/// Median distance from a point to its nearest neighbour (over a sample of up to 20,000
/// points), in the cloud's units; 0 for fewer than two distinct points.
double medianPointSpacing(const Eigen::MatrixX3d& points);

/// Per point, whether it lies inside the box of the points' `quantile` and 1 − `quantile`
/// coordinates along each axis, enlarged on every side by `margin` × the box's longest side.
std::vector<char> insideRobustBox(const Eigen::MatrixX3d& points, double quantile, double margin);

/// Removes faces of `surface` that lie far from the input points or where they are sparse, but
/// not small gaps enclosed by kept faces (see PointTrimOptions), then the vertices no face
/// uses; gives each remaining vertex the colour of its nearest input point when the cloud has
/// colours. `spacing` as medianPointSpacing.
mesh::TriangleMesh trimToPoints(const mesh::TriangleMesh& surface, const mesh::TriangleMesh& cloud, double spacing,
                                const PointTrimOptions& options);

/// Meshes an oriented point cloud (cloud.V positions, cloud.N unit normals pointing out of the
/// surface towards the cameras, cloud.C colours optional; any unit) into `workFolder`
/// (points.ply, poisson.ply, log/poisson.log). Errors: BadInput for an empty cloud, missing or
/// non-finite normals or a cloud without extent; NotFound when COLMAP is not installed;
/// Internal when it fails (with the log's last line); BadInput when trimming leaves nothing.
Result<SurfaceMeshResult> meshPointCloud(const mesh::TriangleMesh& cloud, const std::filesystem::path& workFolder,
                                         const SurfaceMeshOptions& options,
                                         const JobContext& context = JobContext::none());

}  // namespace recto::reconstruct
