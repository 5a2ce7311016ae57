#pragma once
// The common input of `recto-cli quality` and `recto-cli texture`: a mesh, the COLMAP cameras
// that photographed it, its normals turned towards them, and which camera sees what.
#include <string>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/sheet_texture.h"

namespace recto::cli {

struct SeenMesh {
  mesh::TriangleMesh mesh;
  reconstruct::SparseModel model;
  reconstruct::SeenSheet sheet;  ///< normals facing the cameras, visibility, view selection
};

/// Reads and validates the mesh and the model, then computes visibility and view selection.
/// Errors name the file at fault.
Result<SeenMesh> loadSeenMesh(const std::string& meshPath, const std::string& camerasPath,
                              const reconstruct::ViewSelectionOptions& selection, const JobContext& context);

}  // namespace recto::cli
