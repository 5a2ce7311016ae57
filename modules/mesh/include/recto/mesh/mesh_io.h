#pragma once
/// Reading and writing meshes: PLY (ASCII and binary, any vertex/face properties), OBJ with
/// MTL and a texture, OFF. Writes go through a temporary file and a rename.
#include <filesystem>

#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"

namespace recto::mesh {

/// PLY flavour to write.
enum class PlyEncoding { BinaryLittleEndian, Ascii };

/// Options of writePly.
struct PlyWriteOptions {
  /// Binary (default, compact, what COLMAP's poisson_mesher reads) or ASCII.
  PlyEncoding encoding = PlyEncoding::BinaryLittleEndian;
  /// Positions and scalars as double instead of float (default float).
  bool doublePrecision = false;
  [[nodiscard]] Status Check() const { return {}; }
};

/// Reads a PLY: x, y, z; nx, ny, nz and red, green, blue when present; every other vertex or
/// face property as a named scalar; polygons are fan-triangulated. BadInput with the reason
/// (and line or element) for a malformed file.
Result<TriangleMesh> readPly(const std::filesystem::path& path);
Status writePly(const std::filesystem::path& path, const TriangleMesh& mesh, const PlyWriteOptions& options = {});

/// Reads an OBJ (v, vt, f with v/vt/vn, negative indices, polygons fanned) and the map_Kd
/// texture of its first material. Normals in the file are ignored (recomputed on demand).
Result<TriangleMesh> readObj(const std::filesystem::path& path);
/// Writes OBJ + MTL (same stem, .mtl) referring to mesh.texture; writes vt only when the mesh
/// has texture coordinates. The texture image itself is not written here.
Status writeObj(const std::filesystem::path& path, const TriangleMesh& mesh);

/// Reads an OFF file (triangles or polygons, fanned).
Result<TriangleMesh> readOff(const std::filesystem::path& path);

/// Reads .ply, .obj or .off by extension.
Result<TriangleMesh> readMesh(const std::filesystem::path& path);
/// Writes .ply or .obj by extension.
Status writeMesh(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace recto::mesh
