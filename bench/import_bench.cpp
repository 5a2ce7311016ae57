// Import throughput: N generated 12 MP JPEGs with EXIF imported into a fresh book, against the
// same-run references of (a) a plain copy of the set with an fsync per file and (b) hashing
// the set with Recto's SHA-256. Reports medians over several runs.
//
//   bench_import [--images 300] [--width 4000] [--height 3000] [--runs 3] [--dir DIR]
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "recto/core/durable_file.h"
#include "recto/core/sha256.h"
#include "recto/db/master_import.h"
#include "test_support.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void makeWritable(const fs::path& root) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    fs::permissions(it->path(), fs::perms::owner_write, fs::perm_options::add, ec);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int images = 300, width = 4000, height = 3000, runs = 3;
  fs::path dir = fs::temp_directory_path() / "recto-bench-import";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--images") images = std::stoi(argv[i + 1]);
    else if (flag == "--width") width = std::stoi(argv[i + 1]);
    else if (flag == "--height") height = std::stoi(argv[i + 1]);
    else if (flag == "--runs") runs = std::stoi(argv[i + 1]);
    else if (flag == "--dir") dir = argv[i + 1];
    else {
      std::fprintf(stderr, "bench_import: unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  const fs::path photos = dir / ("photos-" + std::to_string(images) + "-" + std::to_string(width) + "x" + std::to_string(height));
  fs::create_directories(photos);

  // Generate the set once (cached between invocations), on every core.
  std::vector<fs::path> files;
  for (int i = 0; i < images; ++i) files.push_back(photos / ("IMG_" + std::to_string(10000 + i) + ".JPG"));
  const auto tGen = Clock::now();
  std::vector<std::thread> workers;
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      for (std::size_t i = t; i < files.size(); i += threads) {
        if (!fs::exists(files[i])) recto::test::writePhoto(files[i], width, height, std::uint32_t(i + 1));
      }
    });
  }
  for (auto& w : workers) w.join();
  std::uint64_t totalBytes = 0;
  for (const auto& f : files) totalBytes += fs::file_size(f);
  const double mb = double(totalBytes) / 1e6;
  std::printf("set: %d JPEGs of %dx%d, %.1f MB (generated or checked in %.1f s)\n", images, width, height, mb, seconds(tGen));

  std::vector<double> importTimes, copyTimes, hashTimes;
  for (int run = 0; run < runs; ++run) {
    // Reference (a): plain durable copy, no hashing, no catalogue.
    const fs::path copyDir = dir / "copy";
    fs::remove_all(copyDir);
    fs::create_directories(copyDir);
    auto t0 = Clock::now();
    for (const auto& f : files) {
      fs::copy_file(f, copyDir / f.filename());
      const int fd = ::open((copyDir / f.filename()).c_str(), O_RDONLY);
      ::fsync(fd);
      ::close(fd);
    }
    (void)recto::syncDirectory(copyDir);
    copyTimes.push_back(seconds(t0));
    fs::remove_all(copyDir);

    // Reference (b): SHA-256 of the set.
    t0 = Clock::now();
    for (const auto& f : files) (void)recto::sha256File(f);
    hashTimes.push_back(seconds(t0));

    // Recto: a fresh book, one import of the whole set.
    const fs::path bookPath = dir / "bench.recto";
    if (fs::exists(bookPath)) {
      makeWritable(bookPath);
      fs::remove_all(bookPath);
    }
    auto book = recto::db::Book::create(bookPath, {"bench", "", "", "", ""});
    if (!book || !(*book)->catalogue().addFolio("A1")) {
      std::fprintf(stderr, "bench_import: cannot create the book\n");
      return 1;
    }
    t0 = Clock::now();
    auto report = recto::db::importMasters(**book, "A1r", files, {}, recto::JobContext::none());
    importTimes.push_back(seconds(t0));
    if (!report || report->imported != images) {
      std::fprintf(stderr, "bench_import: import failed\n");
      return 1;
    }
    book.value().reset();
    makeWritable(bookPath);
    fs::remove_all(bookPath);
    std::printf("run %d: import %.2f s, copy+fsync %.2f s, sha256 %.2f s\n", run + 1, importTimes.back(),
                copyTimes.back(), hashTimes.back());
  }

  const double imp = median(importTimes), cp = median(copyTimes), sh = median(hashTimes);
  std::printf("\n| median of %d runs | seconds | MB/s | images/s |\n|---|---|---|---|\n", runs);
  std::printf("| recto import (probe + hash + durable copy + catalogue) | %.2f | %.0f | %.1f |\n", imp, mb / imp, images / imp);
  std::printf("| reference: copy + fsync per file | %.2f | %.0f | %.1f |\n", cp, mb / cp, images / cp);
  std::printf("| reference: SHA-256 of the set | %.2f | %.0f | %.1f |\n", sh, mb / sh, images / sh);
  std::printf("\nimport / copy = %.2f\n", imp / cp);
  return 0;
}
