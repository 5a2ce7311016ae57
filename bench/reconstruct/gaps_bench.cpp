// bench_gaps: the data-gap step again on a finished run's sheet, its cameras and photographs,
// to see which holes it closes (the holes' sizes and each one's verdict) and, with
// bench_reconstruct_eval OUT_DIR FOLIO_DIR, what it changes against the truth. Writes
// OUT_DIR/mesh/sheet.ply and copies the run's sparse/ and dense/. Without RUN_DIR/mesh/sheet.ply
// it reads RUN_DIR/texture/folio.obj.
// Usage: bench_gaps RUN_DIR IMAGE_DIR OUT_DIR [--dark-luma L] [--sheet-share S] [--min-views N] [--min-facing C]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "recto/mesh/mesh_io.h"
#include "recto/mesh/topology.h"
#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/sheet_gaps.h"

namespace fs = std::filesystem;
using namespace recto;

namespace {

int fail(const std::string& what) {
  std::fprintf(stderr, "bench_gaps: %s\n", what.c_str());
  return 2;
}

void printHoles(const char* when, const mesh::TriangleMesh& sheet) {
  const auto loops = mesh::boundaryLoops(sheet.F, int(sheet.V.rows()));
  std::printf("%s: %zu boundary loops, lengths", when, loops.size());
  for (const auto& loop : loops) std::printf(" %.1f", mesh::loopLength(sheet.V, loop));
  std::printf(" (mm)\n");
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: bench_gaps RUN_DIR IMAGE_DIR OUT_DIR [--dark-luma L] [--sheet-share S] [--min-views N] [--min-facing C]";
  if (argc < 4 || argc % 2 != 0) return fail(usage);
  const fs::path run = argv[1], images = argv[2], out = argv[3];
  reconstruct::DataGapOptions options;
  for (int i = 4; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    char* end = nullptr;
    const double value = std::strtod(argv[i + 1], &end);
    if (end == argv[i + 1] || *end != '\0') return fail(a + " needs a number, not " + argv[i + 1]);
    if (a == "--dark-luma") options.darkLuma = value;
    else if (a == "--sheet-share") options.sheetShare = value;
    else if (a == "--min-views") options.minViews = int(value);
    else if (a == "--min-facing") options.minPatchFacing = value;
    else return fail(usage);
  }
  if (auto s = options.Check(); !s) return fail(s.error().message);
  if (fs::exists(out)) return fail(out.string() + " exists; give a new folder");
  // A run's sheet, or (for a sheet whose gaps were removed by hand) its textured mesh.
  const fs::path sheetFile = fs::exists(run / "mesh" / "sheet.ply") ? run / "mesh" / "sheet.ply" : run / "texture" / "folio.obj";
  auto read = mesh::readMesh(sheetFile);
  if (!read) return fail(read.error().message);
  mesh::TriangleMesh sheet = std::move(read).value();
  auto model = reconstruct::readColmapModel(run / "sparse");
  if (!model) return fail(model.error().message);
  std::error_code ec;
  if (!fs::create_directories(out / "mesh", ec)) return fail("cannot create " + (out / "mesh").string() + ": " + ec.message());
  for (const char* sub : {"sparse", "dense"}) {
    fs::copy(run / sub, out / sub, fs::copy_options::recursive, ec);
    if (ec) return fail("cannot copy the run's " + std::string(sub) + "/ into " + out.string() + ": " + ec.message());
  }
  printHoles("before", sheet);
  const auto t0 = std::chrono::steady_clock::now();
  auto report = reconstruct::closeDataGaps(sheet, model->cameras, images, options, JobContext::none());
  if (!report) return fail(report.error().message);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%d holes: %d closed, %d see-through, %d unseen, %d folded; %lld faces added in %.1f s\n", report->holes,
              report->closed, report->seeThrough, report->unseen, report->folded,
              static_cast<long long>(report->addedFaces), seconds);
  printHoles("after", sheet);
  if (auto s = mesh::writePly(out / "mesh" / "sheet.ply", sheet); !s) return fail(s.error().message);
  return 0;
}
