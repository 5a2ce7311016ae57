#include "recto/mesh/mesh_io.h"

#include <algorithm>
#include <cctype>

namespace recto::mesh {
namespace {

std::string extensionOf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

Result<TriangleMesh> readMesh(const std::filesystem::path& path) {
  const std::string ext = extensionOf(path);
  if (ext == ".ply") return readPly(path);
  if (ext == ".obj") return readObj(path);
  if (ext == ".off") return readOff(path);
  return Error{ErrorCode::BadInput, path.string() + ": unknown mesh format (use .ply, .obj or .off)"};
}

Status writeMesh(const std::filesystem::path& path, const TriangleMesh& mesh) {
  const std::string ext = extensionOf(path);
  if (ext == ".ply") return writePly(path, mesh);
  if (ext == ".obj") return writeObj(path, mesh);
  return Error{ErrorCode::BadInput, path.string() + ": cannot write this format (use .ply or .obj)"};
}

}  // namespace recto::mesh
