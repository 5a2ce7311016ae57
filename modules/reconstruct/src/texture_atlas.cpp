#include "recto/reconstruct/texture_atlas.h"

#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "recto/reconstruct/camera_sampling.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;
namespace {

// A triangle laid out in the atlas: corner positions in texels, relative to its cell.
struct Cell {
  Eigen::Vector2d corner[3];
  int width = 0, height = 0;  // including padding
  int x = 0, y = 0;           // top-left in the atlas
};

// Barycentric coordinates of q in triangle (a, b, c), clamped onto the triangle so padding
// texels repeat the nearest edge colour.
Eigen::Vector3d clampedBarycentric(const Eigen::Vector2d& q, const Eigen::Vector2d* t) {
  const Eigen::Vector2d v0 = t[1] - t[0], v1 = t[2] - t[0], v2 = q - t[0];
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denom = d00 * d11 - d01 * d01;
  double b = (d11 * d20 - d01 * d21) / denom, c = (d00 * d21 - d01 * d20) / denom;
  double a = 1 - b - c;
  a = std::max(0.0, a);
  b = std::max(0.0, b);
  c = std::max(0.0, c);
  const double sum = a + b + c;
  return Eigen::Vector3d(a, b, c) / sum;
}

}  // namespace

Status TextureAtlasOptions::Check() const {
  if (!(maxTexelsPerMm > 0)) return Error{ErrorCode::BadInput, "texel density must be positive"};
  if (!(maxTexels >= 1e4)) return Error{ErrorCode::BadInput, "atlas must allow at least 10 000 texels"};
  if (padding < 1 || padding > 16) return Error{ErrorCode::BadInput, "atlas padding must be 1–16 texels"};
  if (!(mmPerUnit > 0)) return Error{ErrorCode::BadInput, "mmPerUnit must be positive"};
  return {};
}

Result<TextureAtlas> buildTextureAtlas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                       const std::vector<Camera>& cameras, const fs::path& imageFolder,
                                       const ViewSelection& views, const TextureAtlasOptions& options,
                                       const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  if (views.cameras.rows() != V.rows()) return Error{ErrorCode::BadInput, "view selection does not match the mesh"};
  for (const Camera& c : cameras) {
    if (!fs::exists(imageFolder / c.imageName)) {
      return Error{ErrorCode::NotFound, "photograph " + (imageFolder / c.imageName).string() + " is missing"};
    }
  }
  const Eigen::Index nf = F.rows();
  // Density per face: what its best camera delivers at the centroid, capped.
  Eigen::VectorXd density(nf);
  const Eigen::MatrixX3d faceN = [&] {
    Eigen::MatrixX3d n(nf, 3);
    for (Eigen::Index f = 0; f < nf; ++f) {
      const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      n.row(f) = (b - a).cross(c - a).normalized();
    }
    return n;
  }();
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int best = views.best(F(f, 0)) >= 0 ? views.best(F(f, 0)) : views.best(F(f, 1)) >= 0 ? views.best(F(f, 1)) : views.best(F(f, 2));
    const Eigen::Vector3d centroid = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;
    double perMm = 1.0;
    if (best >= 0) {
      Eigen::Vector3d n = faceN.row(f);
      if (n.dot(cameras[std::size_t(best)].centre() - centroid) < 0) n = -n;
      perMm = samplingAt(cameras[std::size_t(best)], centroid, n, options.mmPerUnit).dpiMajor / 25.4;
    }
    density(f) = std::min(perMm, options.maxTexelsPerMm);
  }
  // Lay each triangle out with its own shape; shrink all densities until the atlas fits.
  std::vector<Cell> cells(static_cast<std::size_t>(nf));
  double shrink = 1.0;
  double texels = 0;
  for (int attempt = 0; attempt < 30; ++attempt) {
    texels = 0;
    for (Eigen::Index f = 0; f < nf; ++f) {
      const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      const double s = density(f) * shrink * options.mmPerUnit;  // texels per model unit
      const Eigen::Vector3d e0 = (b - a).normalized();
      const Eigen::Vector3d e1 = ((c - a) - (c - a).dot(e0) * e0).normalized();
      Eigen::Vector2d p[3] = {{0, 0}, {(b - a).dot(e0) * s, 0}, {(c - a).dot(e0) * s, (c - a).dot(e1) * s}};
      const double minX = std::min({p[0].x(), p[1].x(), p[2].x()});
      Cell& cell = cells[std::size_t(f)];
      for (int k = 0; k < 3; ++k) cell.corner[k] = p[k] - Eigen::Vector2d(minX, 0) + Eigen::Vector2d(options.padding, options.padding);
      cell.width = int(std::ceil(std::max({p[0].x(), p[1].x(), p[2].x()}) - minX)) + 2 * options.padding + 1;
      cell.height = int(std::ceil(p[2].y())) + 2 * options.padding + 1;
      texels += double(cell.width) * cell.height;
    }
    if (texels <= options.maxTexels * 0.85) break;
    shrink *= std::sqrt(options.maxTexels * 0.85 / texels);
  }
  // Shelf packing, tallest first.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(nf));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Eigen::Index i, Eigen::Index j) {
    return cells[std::size_t(i)].height > cells[std::size_t(j)].height;
  });
  TextureAtlas atlas;
  atlas.width = std::max(64, int(std::ceil(std::sqrt(texels) * 1.05)));
  int x = 0, y = 0, shelf = 0;
  for (Eigen::Index f : order) {
    Cell& cell = cells[std::size_t(f)];
    if (x + cell.width > atlas.width) {
      x = 0;
      y += shelf;
      shelf = 0;
    }
    cell.x = x;
    cell.y = y;
    x += cell.width;
    shelf = std::max(shelf, cell.height);
  }
  atlas.height = y + shelf;
  atlas.texelsPerMm = density.maxCoeff() * shrink;
  atlas.rgb.assign(std::size_t(atlas.width) * atlas.height * 3, 0);
  atlas.TC.resize(nf * 3, 2);
  atlas.FTC.resize(nf, 3);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Cell& cell = cells[std::size_t(f)];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d texel = cell.corner[k] + Eigen::Vector2d(cell.x, cell.y);
      atlas.TC.row(3 * f + k) << texel.x() / atlas.width, 1.0 - texel.y() / atlas.height;
      atlas.FTC(f, k) = int(3 * f + k);
    }
  }

  // Fill texels by blending the photographs through OIIO's texture system (tiled, cached).
  OIIO::TextureSystem* ts = OIIO::TextureSystem::create(/*shared=*/false);
  ts->attribute("max_memory_MB", 1024.0f);
  struct Destroy {
    OIIO::TextureSystem* ts;
    ~Destroy() { OIIO::TextureSystem::destroy(ts); }
  } destroy{ts};
  std::vector<OIIO::TextureSystem::TextureHandle*> handles;
  for (const Camera& c : cameras) {
    handles.push_back(ts->get_texture_handle(OIIO::ustring((imageFolder / c.imageName).string())));
    if (handles.back() == nullptr) return Error{ErrorCode::BadInput, "cannot read photograph " + c.imageName};
  }
  int done = 0;
  bool stopped = false;
#pragma omp parallel for schedule(dynamic, 256)
  for (Eigen::Index f = 0; f < nf; ++f) {
    if (stopped) continue;
    const Cell& cell = cells[std::size_t(f)];
    // Cameras used by any corner, with each corner's weight for them.
    std::map<int, Eigen::Vector3d> weights;
    for (int k = 0; k < 3; ++k) {
      for (Eigen::Index j = 0; j < views.cameras.cols(); ++j) {
        const int c = views.cameras(F(f, k), j);
        if (c >= 0) weights.try_emplace(c, Eigen::Vector3d::Zero()).first->second(k) = views.weights(F(f, k), j);
      }
    }
    OIIO::TextureOpt opt;
    opt.interpmode = OIIO::TextureOpt::InterpBilinear;
    opt.mipmode = OIIO::TextureOpt::MipModeNoMIP;
    opt.swrap = opt.twrap = OIIO::TextureOpt::WrapClamp;
    auto* perThread = ts->get_perthread_info();
    for (int ty = 0; ty < cell.height; ++ty) {
      for (int tx = 0; tx < cell.width; ++tx) {
        const Eigen::Vector3d bary = clampedBarycentric(Eigen::Vector2d(tx + 0.5, ty + 0.5), cell.corner);
        const Eigen::Vector3d p = bary(0) * V.row(F(f, 0)) + bary(1) * V.row(F(f, 1)) + bary(2) * V.row(F(f, 2));
        Eigen::Vector3d colour = Eigen::Vector3d::Zero();
        double total = 0;
        for (const auto& [c, w] : weights) {
          const double weight = bary.dot(w);
          if (weight <= 0) continue;
          const Camera& camera = cameras[std::size_t(c)];
          const Eigen::Vector2d px = camera.project(p);
          float rgb[3] = {0, 0, 0};
          if (!ts->texture(handles[std::size_t(c)], perThread, opt, float(px.x() / camera.intrinsics.width),
                           float(px.y() / camera.intrinsics.height), 0, 0, 0, 0, 3, rgb)) {
            continue;
          }
          colour += weight * Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
          total += weight;
        }
        if (total > 0) colour /= total;
        else colour.setConstant(0.5);
        std::uint8_t* out = &atlas.rgb[(std::size_t(cell.y + ty) * atlas.width + std::size_t(cell.x + tx)) * 3];
        for (int i = 0; i < 3; ++i) out[i] = std::uint8_t(std::lround(255 * std::clamp(colour(i), 0.0, 1.0)));
      }
    }
#pragma omp critical
    {
      if (++done % 2000 == 0) {
        context.progress(double(done) / double(nf), "texturing");
        if (context.stopRequested()) stopped = true;
      }
    }
  }
  if (stopped) return Error{ErrorCode::Cancelled, "texturing cancelled"};
  context.progress(1.0, "texture done");
  return atlas;
}

}  // namespace recto::reconstruct
