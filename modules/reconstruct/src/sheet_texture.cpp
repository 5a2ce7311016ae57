#include "recto/reconstruct/sheet_texture.h"

#include <algorithm>

#include "recto/capture/image_thumbnail.h"
#include "recto/mesh/mesh_io.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;

Result<SeenSheet> seeSheet(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::vector<Camera>& cameras,
                           const ViewSelectionOptions& selection, const JobContext& context) {
  if (cameras.empty()) return Error{ErrorCode::BadInput, "no cameras to texture the sheet from"};
  SeenSheet seen;
  seen.normals = normalsFacingCameras(V, mesh::vertexNormals(V, F), cameras);
  auto visibility = computeVisibility(V, F, seen.normals, cameras, {}, context);
  if (!visibility) return visibility.error();
  seen.visibility = std::move(visibility).value();
  auto views = selectViews(V, seen.normals, cameras, seen.visibility, selection);
  if (!views) return views.error();
  seen.views = std::move(views).value();
  return seen;
}

namespace {

// Per vertex the blended cameras (COLMAP image ids, 0 = none) and their weights.
mesh::TriangleMesh provenanceMesh(const mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras,
                                  const ViewSelection& views) {
  mesh::TriangleMesh m;
  m.V = sheet.V;
  m.F = sheet.F;
  for (Eigen::Index k = 0; k < views.cameras.cols(); ++k) {
    Eigen::VectorXd id(views.cameras.rows());
    for (Eigen::Index v = 0; v < id.size(); ++v) {
      const int c = views.cameras(v, k);
      id(v) = c < 0 ? 0.0 : double(cameras[std::size_t(c)].imageId);
    }
    m.vertexScalars["image" + std::to_string(k)] = id;
    m.vertexScalars["weight" + std::to_string(k)] = views.weights.col(k);
  }
  return m;
}

}  // namespace

Result<SheetTextureResult> textureSheet(const mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras,
                                        const SeenSheet& seen, const fs::path& imageFolder, const fs::path& folder,
                                        const TextureAtlasOptions& options, const JobContext& context) {
  auto atlas = buildTextureAtlas(sheet.V, sheet.F, cameras, imageFolder, seen.views, options, context);
  if (!atlas) return atlas.error();
  std::error_code ec;
  for (const char* sub : {"texture", "provenance"}) {
    fs::create_directories(folder / sub, ec);
    if (ec) return Error{ErrorCode::Io, "cannot create " + (folder / sub).string() + ": " + ec.message()};
  }
  SheetTextureResult result;
  result.atlasWidth = atlas->width;
  result.atlasHeight = atlas->height;
  result.texelsPerMm = atlas->texelsPerMm;
  for (Eigen::Index v = 0; v < seen.views.cameras.rows(); ++v) result.unseenVertices += seen.views.best(v) < 0;
  result.obj = folder / "texture" / "folio.obj";
  result.provenance = folder / "provenance" / "views.ply";

  mesh::TriangleMesh textured;
  textured.V = sheet.V;
  textured.F = sheet.F;
  textured.TC = atlas->TC;
  textured.FTC = atlas->FTC;
  textured.texture = "folio.png";
  if (auto s = capture::writeRgbImage(folder / "texture" / "folio.png", {atlas->width, atlas->height, atlas->rgb}); !s) {
    return s.error();
  }
  if (auto s = mesh::writeObj(result.obj, textured); !s) return s.error();
  // The PLY carries one colour per vertex: the atlas texel at the vertex's corner.
  mesh::TriangleMesh coloured;
  coloured.V = sheet.V;
  coloured.F = sheet.F;
  coloured.C.resize(sheet.V.rows(), 3);
  coloured.C.setConstant(128);
  for (Eigen::Index f = 0; f < sheet.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d tc = atlas->TC.row(atlas->FTC(f, k));
      const int x = std::clamp(int(tc.x() * atlas->width), 0, atlas->width - 1);
      const int y = std::clamp(int((1.0 - tc.y()) * atlas->height), 0, atlas->height - 1);
      for (int c = 0; c < 3; ++c) {
        coloured.C(sheet.F(f, k), c) = atlas->rgb[(std::size_t(y) * atlas->width + x) * 3 + c];
      }
    }
  }
  if (auto s = mesh::writePly(folder / "texture" / "folio.ply", coloured); !s) return s.error();
  if (auto s = mesh::writePly(result.provenance, provenanceMesh(sheet, cameras, seen.views)); !s) return s.error();
  return result;
}

}  // namespace recto::reconstruct
