// recto-cli texture: a view-dependent blended texture atlas for a mesh seen by COLMAP cameras.
#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

#include "command.h"
#include "recto/capture/image_thumbnail.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/texture_atlas.h"
#include "seen_mesh.h"

namespace recto::cli {
namespace fs = std::filesystem;
namespace {

int textureMesh(const Args& args) {
  auto meshPath = args.required("mesh");
  auto camerasPath = args.required("cameras");
  auto imagesPath = args.required("images");
  auto outPath = args.required("out");
  for (const auto* r : {&meshPath, &camerasPath, &imagesPath, &outPath}) {
    if (!*r) return fail(r->error());
  }
  reconstruct::TextureAtlasOptions options;
  if (auto dpi = args.integer("max-dpi", 50, 2400); !dpi) {
    return fail(dpi.error());
  } else if (*dpi) {
    options.maxTexelsPerMm = **dpi / 25.4;
  }
  if (auto s = options.Check(); !s) return fail(s.error());
  reconstruct::ViewSelectionOptions selection;
  auto blend = args.integer("blend", 1, 16);
  if (!blend) return fail(blend.error());
  if (*blend) selection.blendCount = **blend;
  const auto t0 = std::chrono::steady_clock::now();
  TerminalProgress progress(!args.flag("json"));
  auto seen = loadSeenMesh(*meshPath, *camerasPath, selection, progress.context());
  if (!seen) return fail(seen.error());
  const mesh::TriangleMesh* mesh = &seen->mesh;
  const reconstruct::SparseModel* model = &seen->model;
  const reconstruct::ViewSelection* views = &seen->views;
  auto atlas = reconstruct::buildTextureAtlas(mesh->V, mesh->F, model->cameras, *imagesPath, *views, options,
                                              progress.context());
  if (!atlas) return fail(atlas.error());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const fs::path out = *outPath;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return fail({ErrorCode::Io, "cannot create " + out.string() + ": " + ec.message()});
  mesh::TriangleMesh textured;
  textured.V = mesh->V;
  textured.F = mesh->F;
  textured.TC = atlas->TC;
  textured.FTC = atlas->FTC;
  textured.texture = "folio.png";
  if (auto s = capture::writeRgbImage(out / "folio.png", {atlas->width, atlas->height, atlas->rgb}); !s) return fail(s.error());
  if (auto s = mesh::writeObj(out / "folio.obj", textured); !s) return fail(s.error());
  Eigen::Index unseen = 0;
  for (Eigen::Index v = 0; v < views->cameras.rows(); ++v) unseen += views->best(v) < 0;
  const nlohmann::json report = {{"faces", mesh->F.rows()},
                                 {"atlas", {atlas->width, atlas->height}},
                                 {"texels_per_mm", atlas->texelsPerMm},
                                 {"unseen_vertices", unseen},
                                 {"seconds", seconds}};
  if (args.flag("json")) {
    printJson(report.dump(2));
  } else {
    std::cout << "textured " << mesh->F.rows() << " triangles: atlas " << atlas->width << "×" << atlas->height << " at "
              << int(atlas->texelsPerMm * 25.4) << " DPI, " << unseen << " vertices unseen, " << seconds << " s; wrote "
              << (out / "folio.obj").string() << "\n";
  }
  return kExitOk;
}

}  // namespace

std::vector<Command> textureCommands() {
  return {
      {"texture", "--mesh MESH --cameras MODEL --images DIR --out DIR [--max-dpi D]",
       "Texture a mesh from its photographs: per-triangle atlas, Unstructured-Lumigraph blend of the 3 best views.",
       {{"mesh", true, "FILE: mesh (.ply, .obj, .off) in the cameras' frame (mm)"},
        {"cameras", true, "DIR: COLMAP model folder (cameras and images, .txt or .bin)"},
        {"images", true, "DIR: the photographs the cameras name"},
        {"out", true, "DIR: where folio.obj, folio.mtl and folio.png go"},
        {"max-dpi", true, "D: highest texture resolution (default 600)"},
        {"blend", true, "K: photographs blended per point (default 3)"}},
       textureMesh},
  };
}

}  // namespace recto::cli
