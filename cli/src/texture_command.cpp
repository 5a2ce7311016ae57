// recto-cli texture: a view-dependent blended texture atlas for a mesh seen by COLMAP cameras.
#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

#include "command.h"
#include "recto/reconstruct/sheet_texture.h"
#include "seen_mesh.h"

namespace recto::cli {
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
  auto written = reconstruct::textureSheet(seen->mesh, seen->model.cameras, seen->sheet, *imagesPath, *outPath,
                                           options, progress.context());
  if (!written) return fail(written.error());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Eigen::Index faces = seen->mesh.F.rows();
  const nlohmann::json report = {{"faces", faces},
                                 {"atlas", {written->atlasWidth, written->atlasHeight}},
                                 {"texels_per_mm", written->texelsPerMm},
                                 {"unseen_vertices", written->unseenVertices},
                                 {"obj", written->obj.string()},
                                 {"provenance", written->provenance.string()},
                                 {"seconds", seconds}};
  if (args.flag("json")) {
    printJson(report.dump(2));
  } else {
    std::cout << "textured " << faces << " triangles: atlas " << written->atlasWidth << "×" << written->atlasHeight
              << " at " << int(written->texelsPerMm * 25.4) << " DPI, " << written->unseenVertices
              << " vertices unseen, " << seconds << " s; wrote " << written->obj.string() << "\n";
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
        {"out", true, "DIR: where texture/folio.obj (+ .mtl, .png, .ply) and provenance/views.ply go"},
        {"max-dpi", true, "D: highest texture resolution (default 600)"},
        {"blend", true, "K: photographs blended per point (default 3)"}},
       textureMesh},
  };
}

}  // namespace recto::cli
