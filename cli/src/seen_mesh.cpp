#include "seen_mesh.h"

#include "recto/mesh/mesh_io.h"

namespace recto::cli {

Result<SeenMesh> loadSeenMesh(const std::string& meshPath, const std::string& camerasPath,
                              const reconstruct::ViewSelectionOptions& selection, const JobContext& context) {
  SeenMesh seen;
  auto mesh = mesh::readMesh(meshPath);
  if (!mesh) return mesh.error();
  if (auto s = mesh::validateMesh(*mesh); !s) return Error{ErrorCode::BadInput, meshPath + ": " + s.error().message};
  seen.mesh = std::move(mesh).value();
  auto model = reconstruct::readColmapModel(camerasPath);
  if (!model) return model.error();
  if (model->cameras.empty()) return Error{ErrorCode::BadInput, camerasPath + ": the model has no cameras"};
  seen.model = std::move(model).value();
  seen.normals = reconstruct::normalsFacingCameras(seen.mesh.V, mesh::vertexNormals(seen.mesh.V, seen.mesh.F),
                                                   seen.model.cameras);
  auto visibility = reconstruct::computeVisibility(seen.mesh.V, seen.mesh.F, seen.normals, seen.model.cameras, {}, context);
  if (!visibility) return visibility.error();
  seen.visibility = std::move(visibility).value();
  auto views = reconstruct::selectViews(seen.mesh.V, seen.normals, seen.model.cameras, seen.visibility, selection);
  if (!views) return views.error();
  seen.views = std::move(views).value();
  return seen;
}

}  // namespace recto::cli
