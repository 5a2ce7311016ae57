#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cmath>

#include "recto/synth/renderer.h"

namespace recto::synth {

namespace {

Result<std::string> encode(const char* fakeName, const OIIO::ImageSpec& spec, const std::uint8_t* pixels) {
  std::vector<unsigned char> buffer;
  OIIO::Filesystem::IOVecOutput proxy(buffer);
  auto out = OIIO::ImageOutput::create(fakeName, &proxy);
  if (!out) return Error{ErrorCode::Internal, std::string("no image writer for ") + fakeName};
  if (!out->open(fakeName, spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels) || !out->close()) {
    return Error{ErrorCode::Internal, "cannot encode image: " + out->geterror()};
  }
  return std::string(buffer.begin(), buffer.end());
}

}  // namespace

Result<std::string> encodeJpeg(const RgbImage& image, const Camera& camera, const PhotoMetadata& metadata) {
  RECTO_CHECK(image.rgb.size() == std::size_t(image.width) * image.height * 3, "image size mismatch");
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("Make", metadata.make);
  spec.attribute("Model", metadata.model);
  spec.attribute("Exif:LensModel", metadata.lens);
  spec.attribute("Exif:FocalLength", float(camera.focalMm));
  spec.attribute("Exif:FocalLengthIn35mmFilm", int(std::lround(camera.focalMm * 36.0 / camera.sensorWidthMm)));
  // Pixels per inch of sensor, so focal length in pixels = focal mm · resolution / 25.4.
  const float perInch = float(image.width / (camera.sensorWidthMm / 25.4));
  spec.attribute("Exif:FocalPlaneXResolution", perInch);
  spec.attribute("Exif:FocalPlaneYResolution", perInch);
  spec.attribute("Exif:FocalPlaneResolutionUnit", 2);
  spec.attribute("ExposureTime", float(metadata.exposureTimeS));
  spec.attribute("FNumber", float(metadata.fNumber));
  spec.attribute("Exif:PhotographicSensitivity", metadata.iso);
  spec.attribute("Exif:SubjectDistance", float(camera.focusDistanceMm / 1000.0));
  spec.attribute("Exif:DateTimeOriginal", metadata.timestamp);
  spec.attribute("DateTime", metadata.timestamp);
  spec.attribute("Software", "Recto synth");
  spec.attribute("CompressionQuality", metadata.jpegQuality);
  return encode("photo.jpg", spec, image.rgb.data());
}

Result<std::string> encodePng(int width, int height, int channels, const std::uint8_t* pixels) {
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  spec.attribute("Software", "Recto synth");
  return encode("image.png", spec, pixels);
}

}  // namespace recto::synth
