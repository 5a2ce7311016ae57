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
  auto sheet = reconstruct::seeSheet(seen.mesh.V, seen.mesh.F, seen.model.cameras, selection, context);
  if (!sheet) return sheet.error();
  seen.sheet = std::move(sheet).value();
  return seen;
}

}  // namespace recto::cli
