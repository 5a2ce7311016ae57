#include "recto/capture/image_thumbnail.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <random>

namespace recto::capture {
namespace fs = std::filesystem;

Result<RgbImage> readThumbnail(const fs::path& path, int maxEdge) {
  RECTO_CHECK(maxEdge > 0, "maxEdge must be positive");
  OIIO::ImageBuf source(path.string());
  if (!source.read(0, 0, /*force=*/true, OIIO::TypeDesc::UINT8)) {
    return Error{ErrorCode::BadInput, path.string() + ": cannot read image (" + source.geterror() + ")"};
  }
  const OIIO::ImageSpec& spec = source.spec();
  const double scale = std::min(1.0, double(maxEdge) / std::max(spec.width, spec.height));
  const int w = std::max(1, int(spec.width * scale + 0.5));
  const int h = std::max(1, int(spec.height * scale + 0.5));

  OIIO::ImageBuf rgb = source;
  if (spec.nchannels != 3) {
    // Grey becomes three equal channels; alpha and extra channels are dropped.
    const bool grey = spec.nchannels < 3;
    const int order[3] = {0, grey ? 0 : 1, grey ? 0 : 2};
    rgb = OIIO::ImageBufAlgo::channels(source, 3, order);
  }
  OIIO::ImageBuf small = (w == spec.width && h == spec.height)
                             ? rgb
                             : OIIO::ImageBufAlgo::resize(rgb, "", 0.0f, OIIO::ROI(0, w, 0, h, 0, 1, 0, 3));
  if (small.has_error()) {
    return Error{ErrorCode::Internal, path.string() + ": cannot scale (" + small.geterror() + ")"};
  }
  RgbImage image;
  image.width = w;
  image.height = h;
  image.pixels.resize(std::size_t(w) * h * 3);
  small.get_pixels(OIIO::ROI(0, w, 0, h, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, image.pixels.data());
  return image;
}

Status writeRgbImage(const fs::path& path, const RgbImage& image) {
  RECTO_CHECK(image.pixels.size() == std::size_t(image.width) * image.height * 3,
              "RgbImage pixel count does not match its size");
  static thread_local std::mt19937 rng{std::random_device{}()};
  // Keep the real extension at the end so OpenImageIO picks the format from it.
  const fs::path tmp = path.parent_path() /
                       (".recto-tmp-" + std::to_string(rng()) + path.extension().string());
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) return Error{ErrorCode::BadInput, path.string() + ": no writer for this extension"};
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(tmp.string(), spec) ||
      !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) || !out->close()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    return Error{ErrorCode::Io, path.string() + ": cannot write (" + out->geterror() + ")"};
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return Error{ErrorCode::Io, path.string() + ": cannot rename (" + ec.message() + ")"};
  return {};
}

}  // namespace recto::capture
