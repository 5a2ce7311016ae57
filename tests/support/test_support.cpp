#include "test_support.h"

#include <OpenImageIO/imageio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace recto::test {
namespace fs = std::filesystem;

TempDir::TempDir() {
  static std::mt19937_64 rng{std::random_device{}()};
  path_ = fs::temp_directory_path() / ("recto-test-" + std::to_string(::getpid()) + "-" + std::to_string(rng() % 1000000000));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  // Masters are read-only; make everything writable again so it can be removed.
  for (auto it = fs::recursive_directory_iterator(path_, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    fs::permissions(it->path(), fs::perms::owner_write, fs::perm_options::add, ec);
  }
  fs::remove_all(path_, ec);
}

void writePhoto(const fs::path& path, int width, int height, std::uint32_t seed, const PhotoExif& exif,
                int jpegQuality) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  const float fx = 2.0f + 6.0f * uniform(rng), fy = 2.0f + 6.0f * uniform(rng), phase = 6.28f * uniform(rng);
  std::vector<unsigned char> pixels(std::size_t(width) * height * 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float u = float(x) / width, v = float(y) / height;
      const float wave = 0.5f + 0.5f * std::sin(6.28f * (fx * u + fy * v) + phase);
      unsigned char* p = &pixels[(std::size_t(y) * width + x) * 3];
      p[0] = static_cast<unsigned char>(40 + 180 * wave);
      p[1] = static_cast<unsigned char>(30 + 150 * u);
      p[2] = static_cast<unsigned char>(20 + 120 * v + 60 * uniform(rng));
    }
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("Make", exif.make);
  spec.attribute("Model", exif.model);
  spec.attribute("Exif:LensModel", exif.lens);
  spec.attribute("Exif:FocalLength", float(exif.focalLengthMm));
  spec.attribute("ExposureTime", float(exif.exposureTimeS));
  spec.attribute("FNumber", float(exif.fNumber));
  spec.attribute("Exif:PhotographicSensitivity", exif.iso);
  spec.attribute("Exif:DateTimeOriginal", exif.timestamp);
  spec.attribute("DateTime", exif.timestamp);
  spec.attribute("CompressionQuality", jpegQuality);
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out || !out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !out->close()) {
    throw std::runtime_error("cannot write test photo " + path.string());
  }
}

void writeUniformImage(const fs::path& path, int width, int height, unsigned char value) {
  std::vector<unsigned char> pixels(std::size_t(width) * height * 3, value);
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out || !out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !out->close()) {
    throw std::runtime_error("cannot write test image " + path.string());
  }
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

fs::path rectoCli() {
  const char* p = std::getenv("RECTO_CLI");
  if (p == nullptr) throw std::runtime_error("RECTO_CLI is not set (run the tests through ctest)");
  return p;
}

std::optional<fs::path> sharedData() {
  const char* p = std::getenv("RECTO_SHARED_DATA");
  if (p == nullptr || !fs::is_directory(p)) return std::nullopt;
  return fs::path(p);
}

ProcessResult runProcess(const fs::path& program, const std::vector<std::string>& args) {
  TempDir capture;
  const fs::path outFile = capture / "out", errFile = capture / "err";
  // The child's freopen flushes the buffers it inherited into the test's own output: empty
  // them first, or every child prints the test's pending lines again.
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    std::vector<char*> argv;
    std::string prog = program.string();
    argv.push_back(prog.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!std::freopen(outFile.c_str(), "w", stdout) || !std::freopen(errFile.c_str(), "w", stderr)) _exit(127);
    ::execv(prog.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ProcessResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  r.out = readFile(outFile);
  r.err = readFile(errFile);
  return r;
}

}  // namespace recto::test
