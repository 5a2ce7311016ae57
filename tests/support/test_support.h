#pragma once
// Test helpers: a fresh temporary folder per test, photographs generated with EXIF, and
// running recto-cli as a child process.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace recto::test {

/// A fresh folder under the system temp dir, removed (with read-only files) on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// EXIF written into generated photographs.
struct PhotoExif {
  std::string make = "Canon";
  std::string model = "Canon EOS 5D Mark III";
  std::string lens = "EF24-105mm f/4L IS USM";
  double focalLengthMm = 50.0;
  double exposureTimeS = 1.0 / 125.0;
  double fNumber = 8.0;
  int iso = 200;
  std::string timestamp = "2026:12:14 09:30:00";
};

/// Writes a photograph of width × height pixels whose content depends on `seed` (so two seeds
/// give different files), with `exif`. Format from the extension (.jpg, .tif, .png).
void writePhoto(const std::filesystem::path& path, int width, int height, std::uint32_t seed,
                const PhotoExif& exif = {}, int jpegQuality = 92);

/// Writes a grey image of one value everywhere (a lens cap photograph).
void writeUniformImage(const std::filesystem::path& path, int width, int height, unsigned char value);

/// Reads a whole file into a string.
std::string readFile(const std::filesystem::path& path);
/// Writes bytes to a file (for corrupt inputs).
void writeFile(const std::filesystem::path& path, const std::string& bytes);

/// Result of running a child process.
struct ProcessResult {
  int exitCode = -1;    ///< exit status, or -signal when killed
  std::string out;      ///< stdout
  std::string err;      ///< stderr
};

/// Path of the recto-cli under test (from $RECTO_CLI).
std::filesystem::path rectoCli();

/// Runs `program args…` and waits; stdout and stderr are captured.
ProcessResult runProcess(const std::filesystem::path& program, const std::vector<std::string>& args);

/// Directory of ../shared/data (from $RECTO_SHARED_DATA), or nullopt when absent.
std::optional<std::filesystem::path> sharedData();

}  // namespace recto::test
