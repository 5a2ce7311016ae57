#pragma once
/// One call that makes a whole synthetic folio: page → damage → sheet mesh → scene and camera
/// rig → photographs → truth, written as
///   OUT/images/IMG_0001.jpg …
///   OUT/truth/{page.png, page.json, mesh.ply, cameras.txt, images.txt, points3D.txt, dpi.ply,
///              scene.json, folio.obj, folio.mtl, folio.png}
/// The folder appears complete or not at all (built under a temporary name, then renamed).
/// Everything depends only on the options and the seed: the same seed gives identical files.
#include <cstdint>
#include <filesystem>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/synth/camera_rig.h"
#include "recto/synth/damage.h"
#include "recto/synth/page.h"
#include "recto/synth/renderer.h"
#include "recto/synth/scene.h"
#include "recto/synth/sheet_mesh.h"
#include "recto/synth/texture_atlas.h"

namespace recto::synth {

/// Options of synthesizeFolio. The top-level fields are what `recto-cli synth` sets; they
/// override the matching fields of the sub-options.
struct SynthOptions {
  Preset preset = Preset::Crumpled;  ///< damage preset (default crumpled)
  std::uint64_t seed = 1;            ///< makes every file reproducible
  int images = 24;                   ///< photographs
  int width = 1600;                  ///< photograph width, pixels (height = 2/3)
  double dpi = 300;                  ///< page resolution (50–600)
  int triangles = 50000;             ///< sheet mesh size (about)
  int threads = 0;                   ///< worker threads (0: all cores)
  DamageOptions damage;
  PageOptions page;
  SheetMeshOptions mesh;
  SceneOptions scene;
  RigOptions rig;
  RenderOptions render;
  AtlasOptions atlas;
  PhotoMetadata photo;
  [[nodiscard]] Status Check() const;
};

/// What synthesizeFolio made.
struct SynthSummary {
  std::filesystem::path folder;
  int images = 0, width = 0, height = 0;
  Eigen::Index vertices = 0, faces = 0;
  int pageWidth = 0, pageHeight = 0;
  int atlasWidth = 0, atlasHeight = 0;
  double medianDpi = 0;       ///< over the vertices some camera sees
  double seenFraction = 0;    ///< of vertices
  double minStretch = 0, maxStretch = 0;  ///< extreme singular values of the face Jacobians
  double seconds = 0;
};

/// Generates the folio into `out`, which must not exist or be an empty folder. BadInput for
/// bad options or a non-empty `out`, Io when writing fails, Cancelled on a stop request.
Result<SynthSummary> synthesizeFolio(const SynthOptions& options, const std::filesystem::path& out,
                                     const JobContext& context = JobContext::none());

}  // namespace recto::synth
