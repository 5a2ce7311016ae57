#include "recto/synth/synthesize.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <unistd.h>

#include "random.h"
#include "recto/core/log.h"
#include "recto/core/durable_file.h"
#include "recto/synth/effective_dpi.h"
#include "recto/synth/truth_writers.h"

namespace recto::synth {

namespace fs = std::filesystem;

Status SynthOptions::Check() const {
  if (images < 1 || images > 1000) return Error{ErrorCode::BadInput, "--images must be between 1 and 1000"};
  if (width < 160 || width > 12000) return Error{ErrorCode::BadInput, "--width must be between 160 and 12000 pixels"};
  if (!(dpi >= 50 && dpi <= 600)) return Error{ErrorCode::BadInput, "--dpi must be between 50 and 600"};
  if (triangles < 200 || triangles > 2000000) return Error{ErrorCode::BadInput, "--triangles must be between 200 and 2,000,000"};
  if (threads < 0) return Error{ErrorCode::BadInput, "threads must be >= 0"};
  for (const Status& s : {damage.Check(), page.Check(), mesh.Check(), scene.Check(), rig.Check(), render.Check(), atlas.Check()}) {
    if (!s) return s;
  }
  return {};
}

namespace {

// A fixed capture date and time derived from the seed (no wall-clock time in any output).
std::string timestamp(std::uint64_t seed, int image) {
  static const int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  int day = int(seed % 365);
  int month = 0;
  while (day >= days[month]) day -= days[month++];
  int seconds = 9 * 3600 + int((seed / 365) % 7200) + image * 11;
  char text[64];
  std::snprintf(text, sizeof text, "2024:%02d:%02d %02d:%02d:%02d", month + 1, day + 1, seconds / 3600, (seconds / 60) % 60, seconds % 60);
  return text;
}

struct Cleanup {
  fs::path path;
  ~Cleanup() {
    if (!path.empty()) {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  }
};

}  // namespace

Result<SynthSummary> synthesizeFolio(const SynthOptions& input, const fs::path& out, const JobContext& context) {
  const auto start = std::chrono::steady_clock::now();
  SynthOptions o = input;
  o.damage.preset = o.preset;
  o.page.dpi = o.dpi;
  o.page.threads = o.threads;
  o.mesh.targetTriangles = o.triangles;
  o.mesh.threads = o.threads;
  o.rig.images = o.images;
  o.rig.width = o.width;
  o.render.threads = o.threads;
  o.atlas.threads = o.threads;
  // The fold's bend must span a few triangles of the lattice.
  const double spacing = std::sqrt(4 * o.damage.pageWidthMm * o.damage.pageHeightMm / (std::sqrt(3.0) * o.triangles));
  o.damage.foldRadiusMm = std::max(o.damage.foldRadiusMm, 1.2 * spacing);
  if (auto s = o.Check(); !s) return s.error();

  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec) || !fs::is_empty(out, ec)) {
      return Error{ErrorCode::BadInput, out.string() + " exists and is not an empty folder"};
    }
  }
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) return Error{ErrorCode::NotFound, "the folder " + parent.string() + " does not exist"};
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(detail::mix64(o.seed ^ std::uint64_t(::getpid()))));
  const fs::path tmp = parent / (std::string(kTemporaryPrefix) + "synth-" + suffix);
  Cleanup cleanup{tmp};
  fs::remove_all(tmp, ec);
  if (!fs::create_directories(tmp / "images", ec) || !fs::create_directories(tmp / "truth", ec)) {
    return Error{ErrorCode::Io, "cannot create " + tmp.string() + ": " + ec.message()};
  }
  auto lap = [last = std::chrono::steady_clock::now()](const char* what) mutable {
    const auto now = std::chrono::steady_clock::now();
    log::info("synth", std::string(what) + ": " + std::to_string(std::chrono::duration<double>(now - last).count()) + " s");
    last = now;
  };
  auto stage = [&](double a, double b) {
    return JobContext([&context, a, b](double f, std::string_view name) { context.progress(a + (b - a) * f, name); });
  };

  context.progress(0.0, "damage");
  const DamageModel damage(o.damage, o.seed);
  auto page = makePage(damage, o.page, o.seed, stage(0.01, 0.12));
  if (!page) return page.error();
  lap("page");
  auto sheetResult = makeSheetMesh(damage, o.mesh, o.seed, stage(0.12, 0.16));
  if (!sheetResult) return sheetResult.error();
  const mesh::TriangleMesh& sheet = *sheetResult;
  const Scene scene = makeScene(o.scene, sheet, o.seed);
  const std::vector<Camera> cameras = makeCameraRig(o.rig, sheet, damage.fold(), scene, o.seed);
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "synthesis was cancelled"};

  lap("mesh, scene and rig");
  const Renderer renderer(scene, sheet, *page, o.render, o.seed);
  lap("renderer set-up");
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const Camera& c = cameras[i];
    char name[48];
    std::snprintf(name, sizeof name, "rendering %zu/%zu", i + 1, cameras.size());
    context.progress(0.17 + 0.7 * double(i) / double(cameras.size()), name);
    auto image = renderer.render(c, context);
    if (!image) return image.error();
    PhotoMetadata meta = o.photo;
    meta.timestamp = timestamp(o.seed, int(i));
    auto jpeg = encodeJpeg(*image, c, meta);
    if (!jpeg) return jpeg.error();
    if (auto s = writeFileDurably(tmp / "images" / c.name, *jpeg); !s) return s.error();
  }

  lap("rendering and encoding");
  context.progress(0.87, "truth: visibility and DPI");
  std::vector<std::vector<char>> visible;
  for (const Camera& c : cameras) visible.push_back(erodeVisibility(sheet.F, renderer.vertexVisibility(c)));
  const VertexSampling sampling = vertexSampling(sheet, cameras, visible);
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const auto seen = std::count(visible[c].begin(), visible[c].end(), char(1));
    const auto chosen = (sampling.bestCamera.array() == int(c)).count();
    log::info("synth", cameras[c].name + " (" + imageRoleName(cameras[c].role) + "): sees " + std::to_string(seen) +
                           " vertices, best for " + std::to_string(chosen));
  }
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "synthesis was cancelled"};

  lap("visibility and DPI");
  context.progress(0.9, "truth: writing");
  const fs::path truth = tmp / "truth";
  for (const Status& s : {writePagePng(truth / "page.png", *page),
                          writeFileDurably(truth / "page.json", pageJson(*page, o.preset, o.seed)),
                          writeTruthMesh(truth / "mesh.ply", sheet), writeColmapModel(truth, cameras),
                          writeDpiMesh(truth / "dpi.ply", sheet, cameras, sampling),
                          writeFileDurably(truth / "scene.json", sceneJson(scene, damage.fold(), cameras))}) {
    if (!s) return s.error();
  }
  context.progress(0.95, "truth: texture atlas");
  lap("truth files");
  const TextureAtlas atlas = makeTriangleAtlas(sheet, *page, o.atlas);
  if (auto s = writeTexturedFolio(truth, sheet, atlas); !s) return s.error();
  lap("texture atlas");
  for (const fs::path& p : {tmp / "images", truth, tmp}) {
    if (auto s = syncDirectory(p); !s) return s.error();
  }
  if (fs::exists(out, ec)) fs::remove(out, ec);
  fs::rename(tmp, out, ec);
  if (ec) return Error{ErrorCode::Io, "cannot move the result into " + out.string() + ": " + ec.message()};
  cleanup.path.clear();
  (void)syncDirectory(parent);

  SynthSummary summary;
  summary.folder = out;
  summary.images = int(cameras.size());
  summary.width = cameras.front().width;
  summary.height = cameras.front().height;
  summary.vertices = sheet.V.rows();
  summary.faces = sheet.F.rows();
  summary.pageWidth = page->width;
  summary.pageHeight = page->height;
  summary.atlasWidth = atlas.width;
  summary.atlasHeight = atlas.height;
  std::vector<double> dpis;
  for (Eigen::Index v = 0; v < sampling.dpi.size(); ++v) if (sampling.bestCamera(v) >= 0) dpis.push_back(sampling.dpi(v));
  if (!dpis.empty()) {
    std::nth_element(dpis.begin(), dpis.begin() + std::ptrdiff_t(dpis.size() / 2), dpis.end());
    summary.medianDpi = dpis[dpis.size() / 2];
  }
  summary.seenFraction = double(dpis.size()) / double(std::max<Eigen::Index>(1, sheet.V.rows()));
  summary.minStretch = sheet.faceScalars.at(kStretchMin).minCoeff();
  summary.maxStretch = sheet.faceScalars.at(kStretchMax).maxCoeff();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  context.progress(1.0, "done");
  return summary;
}

}  // namespace recto::synth
