#pragma once
/// The texturing step of a reconstruction (DESIGN.md, Texturing), from a mesh and its cameras
/// to the files the rest of Recto reads: texture/folio.obj + folio.mtl + folio.png (the atlas),
/// texture/folio.ply (the same sheet with per-vertex colour), and provenance/views.ply (per
/// vertex its k best cameras as COLMAP image ids and their blending weights).
#include <filesystem>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/texture_atlas.h"
#include "recto/reconstruct/view_selection.h"
#include "recto/reconstruct/visibility.h"

namespace recto::reconstruct {

/// A mesh with its normals turned towards the cameras, and which camera sees what.
struct SeenSheet {
  Eigen::MatrixX3d normals;  ///< #V×3
  Visibility visibility;
  ViewSelection views;
};

/// Visibility (Embree, eroded) and view selection for a mesh photographed by `cameras`.
Result<SeenSheet> seeSheet(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::vector<Camera>& cameras,
                           const ViewSelectionOptions& selection, const JobContext& context);

/// What textureSheet wrote.
struct SheetTextureResult {
  int atlasWidth = 0;
  int atlasHeight = 0;
  double texelsPerMm = 0;
  Eigen::Index unseenVertices = 0;
  std::filesystem::path obj;         ///< texture/folio.obj
  std::filesystem::path provenance;  ///< provenance/views.ply
};

/// Textures (V, F) from `cameras` (photographs in imageFolder / camera.imageName) and writes
/// `folder`/texture/ and `folder`/provenance/ (created if missing). Errors name the file.
Result<SheetTextureResult> textureSheet(const mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras,
                                        const SeenSheet& seen, const std::filesystem::path& imageFolder,
                                        const std::filesystem::path& folder, const TextureAtlasOptions& options,
                                        const JobContext& context);

}  // namespace recto::reconstruct
