#pragma once
/// Reading what a photograph is before it enters the archive: format, size, EXIF, and whether
/// the file is whole. Uses OpenImageIO, so JPEG, TIFF, PNG and raw formats (CR2/NEF/DNG
/// through libraw) are read alike.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "recto/core/result.h"

namespace recto::capture {

/// The capture metadata of one photograph, as EXIF gives it; absent fields stay empty.
struct ExifData {
  std::string make;                          ///< camera maker, e.g. "Canon"
  std::string model;                         ///< camera body, e.g. "Canon EOS 5D Mark III"
  std::string lens;                          ///< lens model
  std::optional<double> focalLengthMm;       ///< focal length in millimetres
  std::optional<double> exposureTimeS;       ///< exposure time in seconds
  std::optional<double> fNumber;             ///< aperture
  std::optional<int> iso;                    ///< ISO sensitivity
  std::string timestamp;                     ///< "YYYY:MM:DD HH:MM:SS" as EXIF writes it
  std::optional<double> focalPlaneXResolution;  ///< pixels per focal-plane unit (sensor size)
  std::optional<int> focalPlaneResolutionUnit;  ///< 2 = inch, 3 = cm, 4 = mm, 5 = µm (EXIF)
  std::optional<double> focalLength35mm;        ///< 35 mm-equivalent focal length, millimetres
};

/// The focal length in pixels of a photograph `imageWidth` pixels wide, from its EXIF: the
/// focal length times the focal plane's pixels per millimetre, or, without those, the 35 mm
/// equivalent over a 36 mm wide frame. When both are there and disagree by more than 10 % (a
/// resized image keeps the sensor's focal-plane resolution), the 35 mm equivalent. Empty when
/// EXIF has neither.
std::optional<double> focalLengthPixels(const ExifData& exif, int imageWidth);

/// What probeImage learned about a file.
struct ImageInfo {
  std::string format;     ///< OpenImageIO's format name: "jpeg", "tiff", "raw", ...
  int width = 0;          ///< pixels
  int height = 0;         ///< pixels
  int channels = 0;
  std::uint64_t bytes = 0;  ///< file size
  ExifData exif;
};

/// How thoroughly probeImage checks that a file is whole.
enum class IntegrityCheck {
  /// Header and EXIF, plus a cheap test of the end of the data: the JPEG end-of-image
  /// marker, the last scanline or tile of a TIFF. Catches truncated files at disk speed.
  Structure,
  /// Decodes every pixel; catches corruption inside the data too (about 0.1 s per 12 MP).
  FullDecode,
};

/// Options of probeImage.
struct ProbeOptions {
  /// How much of the file to verify (default: Structure).
  IntegrityCheck check = IntegrityCheck::Structure;
  [[nodiscard]] Status Check() const { return {}; }
};

/// True for extensions Recto accepts as photographs (jpg, tif, png, cr2, nef, dng, ...).
bool looksLikeImageFile(const std::filesystem::path& path);

/// Opens `path` and returns its size, format and EXIF. Errors (code BadInput or NotFound)
/// with a message naming the file: missing, zero bytes, not an image, unreadable, truncated.
Result<ImageInfo> probeImage(const std::filesystem::path& path, const ProbeOptions& options = {});

}  // namespace recto::capture
