// bench_sfm: structure from motion alone (runColmapSfm) on a folder of photographs, its time
// and its model as text in OUT_DIR/sparse, to compare SfM options over several runs (COLMAP's
// mapper varies from run to run) without the rest of the chain; compare the cameras with the
// truth's by bench_reconstruct_eval or a similarity fit of the centres.
// Usage: bench_sfm IMAGE_DIR OUT_DIR [--keep-exif-focal 0|1] [--focal-after-mapping 0|1] [--max-focal-drift D]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/colmap_sfm.h"

namespace fs = std::filesystem;
using namespace recto;

namespace {

int fail(const std::string& what) {
  std::fprintf(stderr, "bench_sfm: %s\n", what.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage =
      "usage: bench_sfm IMAGE_DIR OUT_DIR [--keep-exif-focal 0|1] [--focal-after-mapping 0|1] [--max-focal-drift D]";
  if (argc < 3 || argc % 2 == 0) return fail(usage);
  const fs::path images = argv[1], out = argv[2];
  reconstruct::SfmOptions options;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    char* end = nullptr;
    const double value = std::strtod(argv[i + 1], &end);
    if (end == argv[i + 1] || *end != '\0') return fail(a + " needs a number, not " + argv[i + 1]);
    if (a == "--keep-exif-focal") options.keepExifFocalLength = value != 0;
    else if (a == "--focal-after-mapping") options.refineFocalAfterMapping = value != 0;
    else if (a == "--max-focal-drift") options.maxFocalDrift = value;
    else return fail(usage);
  }
  if (auto s = options.Check(); !s) return fail(s.error().message);
  if (fs::exists(out)) return fail(out.string() + " exists; give a new folder");
  auto sfm = reconstruct::runColmapSfm(images, out / "colmap", options, JobContext::none());
  if (!sfm) return fail(sfm.error().message);
  if (auto s = reconstruct::writeColmapModelText(out / "sparse", sfm->model); !s) return fail(s.error().message);
  std::printf("%d of %d registered (%d rescued), %d focal resets, %.3f px mean reprojection error, %.1f s\n",
              sfm->registeredImages, sfm->inputImages, sfm->rescuedImages, sfm->focalResets,
              sfm->model.meanReprojectionError(), sfm->seconds);
  return 0;
}
