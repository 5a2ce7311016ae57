// bench_remesh: meshing and clean-up again from a finished run's dense cloud, so that trim and
// clean-up options can be compared on one cloud (COLMAP and the dense step vary from run to
// run). Writes OUT_DIR/mesh/{surface,sheet}.ply and copies the run's sparse/ and dense/, so
// that bench_reconstruct_eval OUT_DIR FOLIO_DIR measures the result.
// Usage: bench_remesh RUN_DIR OUT_DIR [--max-gap-area SPACINGS2] [--dark-luma L] [--table-tolerance EDGES] [--target-triangles N] [--trim-distance SPACINGS] [--min-neighbours N]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "recto/core/memory_tuning.h"
#include "recto/mesh/mesh_io.h"
#include "recto/reconstruct/sheet_cleanup.h"
#include "recto/reconstruct/surface_mesher.h"

namespace fs = std::filesystem;
using namespace recto;

namespace {

int fail(const std::string& what) {
  std::fprintf(stderr, "bench_remesh: %s\n", what.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();
  const char* usage = "usage: bench_remesh RUN_DIR OUT_DIR [--max-gap-area SPACINGS2] [--dark-luma L] [--table-tolerance EDGES] [--target-triangles N] [--trim-distance SPACINGS] [--min-neighbours N]";
  if (argc < 3 || argc % 2 == 0) return fail(usage);
  const fs::path run = argv[1], out = argv[2];
  reconstruct::SurfaceMeshOptions options;
  reconstruct::SheetCleanupOptions cleanup;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    char* end = nullptr;
    const double value = std::strtod(argv[i + 1], &end);
    if (end == argv[i + 1] || *end != '\0') return fail(a + " needs a number, not " + argv[i + 1]);
    if (a == "--max-gap-area") options.trim.maxGapAreaSpacings = value;
    else if (a == "--dark-luma") cleanup.table.darkLuma = value;
    else if (a == "--table-tolerance") cleanup.table.toleranceEdges = value;
    else if (a == "--target-triangles") cleanup.targetTriangles = int(value);
    else if (a == "--trim-distance") options.trim.maxDistanceSpacings = value;
    else if (a == "--min-neighbours") options.trim.minNeighbours = int(value);
    else return fail(usage);
  }
  if (auto s = cleanup.Check(); !s) return fail(s.error().message);
  if (auto s = options.Check(); !s) return fail(s.error().message);
  if (fs::exists(out)) return fail(out.string() + " exists; give a new folder");
  auto cloud = mesh::readPly(run / "dense" / "fused.ply");
  if (!cloud) return fail(cloud.error().message);
  std::error_code ec;
  if (!fs::create_directories(out / "mesh", ec)) return fail("cannot create " + (out / "mesh").string() + ": " + ec.message());
  for (const char* sub : {"sparse", "dense"}) {
    fs::copy(run / sub, out / sub, fs::copy_options::recursive, ec);
    if (ec) return fail("cannot copy the run's " + std::string(sub) + "/ into " + out.string() + ": " + ec.message());
  }

  auto surface = reconstruct::meshPointCloud(*cloud, out / "mesh" / "poisson", options);
  if (!surface) return fail(surface.error().message);
  // The checker's corners are not in the run folder: the card, off the sheet, goes as a stray piece.
  auto cleaned = reconstruct::cleanUpSheet(surface->mesh, cleanup);
  if (!cleaned) return fail(cleaned.error().message);
  const auto& r = cleaned->report;
  std::printf("max gap area %.0f spacings², point spacing %.4f\n", options.trim.maxGapAreaSpacings, surface->pointSpacing);
  std::printf("Poisson depth %d, %lld faces, %lld after the trim, %.1f s; %lld stray points left out\n", surface->depth,
              static_cast<long long>(surface->poissonFaces), static_cast<long long>(surface->mesh.F.rows()),
              surface->seconds, static_cast<long long>(surface->strayPoints));
  std::printf("clean-up: %lld table faces, %d stray pieces (%lld faces, the largest %.0f against the sheet's %.0f units²), "
              "holes %d filled, %d kept; sheet %lld triangles\n",
              static_cast<long long>(r.tableFaces), r.strayComponents, static_cast<long long>(r.strayFaces),
              r.largestStrayArea, r.sheetArea, r.holesFilled, r.holesKept, static_cast<long long>(cleaned->sheet.F.rows()));
  std::printf("table plane: normal (%.4f, %.4f, %.4f), offset %.3f, %d inliers, rms %.3f; edge length %.3f\n",
              r.table.normal.x(), r.table.normal.y(), r.table.normal.z(), r.table.offset, r.table.inliers, r.table.rms,
              r.medianEdgeLength);
  if (auto s = mesh::writePly(out / "mesh" / "surface.ply", surface->mesh); !s) return fail(s.error().message);
  if (auto s = mesh::writePly(out / "mesh" / "sheet.ply", cleaned->sheet); !s) return fail(s.error().message);
  std::printf("wrote %s\n", (out / "mesh" / "sheet.ply").string().c_str());
  return 0;
}
