#include "recto/capture/image_probe.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <vector>

namespace recto::capture {
namespace fs = std::filesystem;
namespace {

Error badImage(const fs::path& path, const std::string& why) {
  return Error{ErrorCode::BadInput, path.string() + ": " + why};
}

std::string firstLine(std::string text) {
  if (auto nl = text.find('\n'); nl != std::string::npos) text.resize(nl);
  return text;
}

// A whole JPEG ends with the end-of-image marker FF D9, possibly followed by padding. Inside
// entropy-coded data FF is always stuffed or a restart marker, so a truncated file cannot
// end with FF D9 by chance.
bool jpegEndsWithEoi(const fs::path& path, std::uint64_t size) {
  std::ifstream in(path, std::ios::binary);
  const std::uint64_t tail = std::min<std::uint64_t>(size, 4096);
  in.seekg(static_cast<std::streamoff>(size - tail));
  std::vector<unsigned char> bytes(tail);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(tail));
  if (!in) return false;
  std::size_t end = bytes.size();
  while (end > 0 && (bytes[end - 1] == 0x00 || bytes[end - 1] == 0xFF)) --end;
  return end >= 2 && bytes[end - 2] == 0xFF && bytes[end - 1] == 0xD9;
}

// Reads the last row (or last tile row) of the first subimage: for TIFF this touches the
// final strip, which a truncated file lacks.
bool lastRowReadable(OIIO::ImageInput& in, std::string& why) {
  const OIIO::ImageSpec& spec = in.spec();
  const int y = spec.y + spec.height - 1;
  bool ok = false;
  if (spec.tile_width > 0 && spec.tile_height > 0) {
    const int tileY = spec.y + ((spec.height - 1) / spec.tile_height) * spec.tile_height;
    std::vector<float> buffer(std::size_t(spec.width + spec.tile_width) * spec.tile_height *
                              spec.nchannels);
    ok = in.read_tiles(0, 0, spec.x, spec.x + spec.width, tileY,
                       std::min(tileY + spec.tile_height, spec.y + spec.height), spec.z,
                       spec.z + std::max(1, spec.depth), 0, spec.nchannels,
                       OIIO::TypeDesc::FLOAT, buffer.data());
  } else {
    std::vector<float> buffer(std::size_t(spec.width) * spec.nchannels);
    ok = in.read_scanlines(0, 0, y, y + 1, spec.z, 0, spec.nchannels, OIIO::TypeDesc::FLOAT,
                           buffer.data());
  }
  if (!ok) why = firstLine(in.geterror());
  return ok;
}

bool allPixelsReadable(OIIO::ImageInput& in, std::string& why) {
  const OIIO::ImageSpec& spec = in.spec();
  std::vector<unsigned char> pixels(spec.image_bytes(true));
  const bool ok = in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data());
  // Decoders report recoverable corruption (libjpeg's "corrupt data") as errors while still
  // returning pixels; an archive master must decode cleanly.
  why = firstLine(in.geterror());
  return ok && why.empty();
}

template <typename T>
std::optional<T> attribute(const OIIO::ImageSpec& spec, const char* name) {
  const OIIO::ParamValue* p = spec.find_attribute(name);
  if (p == nullptr) return std::nullopt;
  if constexpr (std::is_same_v<T, int>) return p->get_int();
  else return static_cast<T>(p->get_float());
}

ExifData readExif(const OIIO::ImageSpec& spec) {
  ExifData exif;
  exif.make = spec.get_string_attribute("Make");
  exif.model = spec.get_string_attribute("Model");
  exif.lens = spec.get_string_attribute("Exif:LensModel");
  exif.focalLengthMm = attribute<double>(spec, "Exif:FocalLength");
  exif.exposureTimeS = attribute<double>(spec, "ExposureTime");
  exif.fNumber = attribute<double>(spec, "FNumber");
  exif.iso = attribute<int>(spec, "Exif:PhotographicSensitivity");
  exif.timestamp = spec.get_string_attribute("Exif:DateTimeOriginal");
  if (exif.timestamp.empty()) exif.timestamp = spec.get_string_attribute("DateTime");
  exif.focalPlaneXResolution = attribute<double>(spec, "Exif:FocalPlaneXResolution");
  exif.focalPlaneResolutionUnit = attribute<int>(spec, "Exif:FocalPlaneResolutionUnit");
  exif.focalLength35mm = attribute<double>(spec, "Exif:FocalLengthIn35mmFilm");
  return exif;
}

}  // namespace

std::optional<double> focalLengthPixels(const ExifData& exif, int imageWidth) {
  if (imageWidth <= 0) return std::nullopt;
  // The 35 mm equivalent is defined on the frame's diagonal; over its 36 mm width it is exact
  // for a 3:2 sensor (COLMAP 3.8 divides by 35 and starts 2.9 % long).
  std::optional<double> from35mm;
  if (exif.focalLength35mm && *exif.focalLength35mm > 0) from35mm = *exif.focalLength35mm / 36.0 * imageWidth;
  std::optional<double> fromPlane;
  if (exif.focalLengthMm && *exif.focalLengthMm > 0 && exif.focalPlaneXResolution && *exif.focalPlaneXResolution > 0) {
    const int unit = exif.focalPlaneResolutionUnit.value_or(2);
    const double mmPerUnit = unit == 3 ? 10.0 : unit == 4 ? 1.0 : unit == 5 ? 1e-3 : 25.4;
    const double pixelsPerMm = *exif.focalPlaneXResolution / mmPerUnit;
    const double sensorWidthMm = imageWidth / pixelsPerMm;
    if (sensorWidthMm > 2 && sensorWidthMm < 80) fromPlane = *exif.focalLengthMm * pixelsPerMm;
  }
  if (fromPlane && from35mm && std::abs(*fromPlane / *from35mm - 1) > 0.1) return from35mm;
  return fromPlane ? fromPlane : from35mm;
}

bool looksLikeImageFile(const fs::path& path) {
  static const std::set<std::string> extensions = {
      ".jpg", ".jpeg", ".tif", ".tiff", ".png", ".cr2", ".cr3", ".nef", ".dng", ".arw",
      ".orf", ".rw2", ".raf", ".pef", ".srw", ".exr", ".jp2"};
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return extensions.count(ext) != 0;
}

Result<ImageInfo> probeImage(const fs::path& path, const ProbeOptions& options) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error{ErrorCode::NotFound, path.string() + ": no such file"};
  if (!fs::is_regular_file(path, ec)) return badImage(path, "not a regular file");
  const std::uint64_t size = fs::file_size(path, ec);
  if (ec) return badImage(path, "cannot read its size: " + ec.message());
  if (size == 0) return badImage(path, "empty file (0 bytes)");

  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    std::string why = firstLine(OIIO::geterror());
    return badImage(path, "not a readable image" + (why.empty() ? "" : " (" + why + ")"));
  }
  ImageInfo info;
  info.format = in->format_name();
  info.width = in->spec().width;
  info.height = in->spec().height;
  info.channels = in->spec().nchannels;
  info.bytes = size;
  info.exif = readExif(in->spec());
  if (info.width <= 0 || info.height <= 0) return badImage(path, "image has no pixels");

  std::string why;
  if (options.check == IntegrityCheck::FullDecode) {
    if (!allPixelsReadable(*in, why)) return badImage(path, "damaged image data (" + why + ")");
  } else if (info.format == "jpeg") {
    if (!jpegEndsWithEoi(path, size)) return badImage(path, "truncated JPEG (no end-of-image marker)");
  } else if (info.format != "raw") {
    // Raw decoding is a full demosaic; libraw's open already validated the container.
    if (!lastRowReadable(*in, why)) return badImage(path, "truncated or damaged image (" + why + ")");
  }
  return info;
}

}  // namespace recto::capture
