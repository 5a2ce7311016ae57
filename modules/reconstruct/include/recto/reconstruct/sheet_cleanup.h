#pragma once
/// Clean-up of the Poisson surface to the sheet alone: the table (the dominant plane found by
/// RANSAC, where it is dark velvet) and everything under it go, then the colour checker and
/// stray pieces (largest component kept); non-manifold edges and bow-tie vertices are
/// repaired, small holes filled while real tears and holes stay, handles are cut open, and the
/// result is remeshed isotropically (CGAL, Botsch & Kobbelt 2004) to a target triangle count.
///
/// Lengths are in multiples of the input mesh's median edge length h, so the clean-up works
/// before the metric scale is known (model units) as well as after (millimetres).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/topology.h"
#include "recto/mesh/triangle_mesh.h"

namespace recto::reconstruct {

/// A plane n·x + d = 0 with unit n pointing up (out of the table, towards the cameras).
struct TablePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  int inliers = 0;      ///< vertices within the tolerance
  double rms = 0.0;     ///< of the inliers' distances, the mesh's units
  [[nodiscard]] double signedDistance(const Eigen::Vector3d& x) const { return normal.dot(x) + offset; }
};

/// Options of the table plane fit.
struct TablePlaneOptions {
  /// Vertices within this many edge lengths of the plane are inliers (default 2).
  double toleranceEdges = 2.0;
  /// Vertices darker than this (Rec. 709 luma, 0–255) are velvet candidates (default 50).
  /// Without vertex colours every vertex is a candidate.
  double darkLuma = 50.0;
  /// RANSAC trials (default 1000) and their seed (default 1). A table with the least share of
  /// the dark vertices it may have (minInlierFraction, 0.2) is drawn by three of its own
  /// vertices with odds 0.2³ per trial: 1000 trials miss it once in 3000 fits, 400 once in 25.
  int iterations = 1000;
  std::uint64_t seed = 1;
  /// A table must hold at least this fraction of the candidates (default 0.2).
  double minInlierFraction = 0.2;
  /// A plane with more vertices under it than this share of its inliers is not the table
  /// (default 0.1), unless no plane that holds minInlierFraction has fewer: the table carries
  /// the sheet.
  double maxUnderShare = 0.1;
  [[nodiscard]] Status Check() const;
};

/// Options of cleanUpSheet.
struct SheetCleanupOptions {
  TablePlaneOptions table;
  /// The colour checker's four corners (e.g. MetricScale::checkerCorners, same units as the
  /// mesh); faces over the card, enlarged by checkerMarginEdges, are removed. Empty: the
  /// checker goes with the stray components.
  std::vector<Eigen::Vector3d> checkerCorners;
  double checkerMarginEdges = 4.0;
  /// Holes whose boundary is shorter than this many edge lengths are filled (default 40);
  /// longer ones are kept as real holes and tears.
  double maxFilledHolePerimeterEdges = 40.0;
  /// Cut handles open so that the sheet has genus 0 (default on); off: a handle is an error.
  bool cutHandles = true;
  /// Triangles of the remeshed sheet (default 50,000; 0: no remeshing), and remeshing passes.
  int targetTriangles = 50000;
  int remeshIterations = 3;
  /// A dropped piece larger than this share of the sheet's area is worth a notice to the user
  /// (default 0.01; see strayPieceNotice).
  double noticeStrayShare = 0.01;
  [[nodiscard]] Status Check() const;
};

/// What cleanUpSheet did.
struct SheetCleanupReport {
  TablePlane table;                 ///< found table (inliers 0 when none was found)
  double medianEdgeLength = 0;      ///< h of the input, its units
  Eigen::Index tableFaces = 0;      ///< removed as table or below it
  Eigen::Index checkerFaces = 0;    ///< removed over the checker
  int strayComponents = 0;          ///< components dropped besides the sheet
  Eigen::Index strayFaces = 0;
  /// Areas (the mesh's units squared) of the sheet's component and of the largest piece dropped
  /// besides it, before holes are filled (after, when a handle's cut left a second piece that
  /// had to go too) and before remeshing. A large dropped piece is part of the sheet that the
  /// data do not join to it, e.g. a fold's flap, which joins the sheet inside the fold, out of
  /// sight.
  double sheetArea = 0, largestStrayArea = 0;
  Eigen::Index nonManifoldFaces = 0;  ///< removed around non-manifold edges
  int bowTieVertices = 0;           ///< split
  int holesFilled = 0, holesKept = 0;
  int handlesCut = 0;
  mesh::TopologySummary topology;   ///< of the result
  bool disc = false;                ///< the result passes mesh::checkDisc
};

/// The clean sheet and the report.
struct SheetCleanupResult {
  mesh::TriangleMesh sheet;  ///< V, F and N (no colours: texturing re-projects the photographs)
  SheetCleanupReport report;
};

/// The line to tell the user when cleanUpSheet dropped a piece larger than
/// options.noticeStrayShare of the sheet, else empty. `unit` names the mesh's length unit
/// ("mm"). When the table was found and the checker went by its corners, such a piece is
/// parchment the photographs do not join to the sheet (a fold's flap whose bend no view shows),
/// and the line says which close-ups would join it; otherwise it may also be the checker card
/// or the table.
std::string strayPieceNotice(const SheetCleanupReport& report, const SheetCleanupOptions& options, const std::string& unit);

/// RANSAC plane through the dark vertices (all vertices without colours), refined by least
/// squares on the inliers and oriented along their normals. `h` is the edge length that
/// options.toleranceEdges refers to. A plane with more vertices under it than
/// options.maxUnderShare × its inliers loses to any that holds options.minInlierFraction and
/// has fewer; without such a plane, the one with most inliers is taken. NotFound when no plane
/// holds options.minInlierFraction.
Result<TablePlane> fitTablePlane(const mesh::TriangleMesh& surface, double h, const TablePlaneOptions& options);

/// Cleans the Poisson surface (V, F, optional C and N) up to the sheet. BadInput for an empty
/// or broken mesh (bad indices, non-finite positions) and when nothing but the table (or
/// nothing at all) is left; the report says what was removed, filled and cut.
Result<SheetCleanupResult> cleanUpSheet(const mesh::TriangleMesh& surface, const SheetCleanupOptions& options,
                                        const JobContext& context = JobContext::none());

/// Splits the mesh along `cutEdges` (vertex pairs) and at bow-tie vertices: each vertex gets one
/// copy per fan of faces that stay connected through uncut edges around it. Returns the new
/// faces and, per new vertex, the original vertex it copies.
struct SplitMesh {
  Eigen::MatrixX3i F;
  std::vector<int> source;  ///< #V' original vertex of each new vertex
};
SplitMesh splitAlongEdges(const Eigen::MatrixX3i& F, int vertexCount, const std::vector<Eigen::Vector2i>& cutEdges);

}  // namespace recto::reconstruct
