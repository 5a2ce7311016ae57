#pragma once
/// Gaps in the dense data that the clean-up kept as holes. The clean-up tells a hole from a gap
/// by its length alone (SheetCleanupOptions::maxFilledHolePerimeterEdges), so a gap a little
/// larger than that stays open, and a white spot appears in the texture and the flattened page.
/// The photographs tell them apart: through a hole burnt in the sheet a camera sees the dark
/// velvet of the table, across a gap it sees parchment. Each hole is closed tentatively with a
/// faired patch (CGAL: triangulate, refine, fair; Liepa 2003); the cameras that see the patch
/// vote, by the photograph's brightness there, and the patches of the gaps stay.
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/reconstruct/camera.h"

namespace recto::reconstruct {

/// Options of closeDataGaps.
struct DataGapOptions {
  /// Whether the reconstruction runs the step (default false; `recto-cli reconstruct
  /// --close-gaps`). On the main job's sheet of f680dd7 it closed the 6 gaps and kept the 2
  /// burnt holes, and that sheet restored well; on the next one's (a poorer SfM) the automatic
  /// restoration failed with its 3–4 patches ("the hard constraints cannot be met without
  /// folding triangles") and succeeded without them. Until the restoration copes, it is off.
  bool enabled = false;
  /// A camera sees velvet where the photograph's median Rec. 709 luma (0–255) over the patch is
  /// below this (default 50, the table fit's darkLuma).
  double darkLuma = 50.0;
  /// Cameras that must see a patch, at minSamples points of it each (4 per face it sees whole),
  /// before it is judged (defaults 2 and 4); a hole fewer see stays open.
  int minViews = 2;
  int minSamples = 4;
  /// Share of those cameras that must see parchment for the hole to be closed (default 0.75).
  double sheetShare = 0.75;
  /// A patch face must face within acos(minPatchFacing) of the sheet around its hole (default
  /// 0.5: 60°); a faired patch over a twisted outline can fold back, and such a hole stays open.
  double minPatchFacing = 0.5;
  /// The photographs are read at most this many pixels along their longer side (default 800).
  int imageSize = 800;
  [[nodiscard]] Status Check() const;
};

/// What closeDataGaps found: the holes (every boundary loop but the outline), judged.
struct DataGapReport {
  int holes = 0;
  int closed = 0;      ///< the cameras saw parchment across them: gaps in the data
  int seeThrough = 0;  ///< the cameras saw the table through them: real holes, kept
  int unseen = 0;      ///< too few cameras saw into them to judge; kept
  int folded = 0;      ///< their patch would fold back over the sheet; kept
  Eigen::Index addedFaces = 0;
};

/// Closes the holes of `sheet` (oriented towards the cameras, in their frame) that the
/// photographs in `imageFolder` show parchment across. N is recomputed; where faces are added,
/// the per-vertex and per-face attributes (colours, texture coordinates, scalars) are dropped.
/// BadInput when a photograph cannot be read; the sheet is then as it was.
Result<DataGapReport> closeDataGaps(mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras,
                                    const std::filesystem::path& imageFolder, const DataGapOptions& options,
                                    const JobContext& context);

}  // namespace recto::reconstruct
