#include "recto/synth/renderer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "parallel.h"
#include "random.h"
#include "recto/synth/sheet_mesh.h"

namespace recto::synth {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kPi = 3.14159265358979323846;

float srgbToLinear(double c) { return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4)); }
double linearToSrgb(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

// One level of the page's mip pyramid (sRGB bytes, RGB).
struct MipLevel {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

enum GeometryKind : unsigned { kSheet = 0, kTable = 1, kChecker = 2, kBearings = 3 };

}  // namespace

Status RenderOptions::Check() const {
  if (samplesPerPixel < 4 || samplesPerPixel > 256) return Error{ErrorCode::BadInput, "samples per pixel must be 4–256"};
  if (threads < 0) return Error{ErrorCode::BadInput, "threads must be >= 0"};
  if (!(shotNoise >= 0 && readNoise >= 0 && ambient >= 0 && vignetting >= 0 && vignetting < 1)) {
    return Error{ErrorCode::BadInput, "noise, ambient light and vignetting must be non-negative (vignetting < 1)"};
  }
  return {};
}

struct Renderer::Impl {
  const Scene& scene;
  const mesh::TriangleMesh& sheet;
  const Page& page;
  RenderOptions options;
  std::uint64_t seed;
  RTCDevice device = nullptr;
  RTCScene rtc = nullptr;
  unsigned geomId[4] = {RTC_INVALID_GEOMETRY_ID, RTC_INVALID_GEOMETRY_ID, RTC_INVALID_GEOMETRY_ID, RTC_INVALID_GEOMETRY_ID};
  Eigen::MatrixX3d vertexNormals, faceNormals;
  Eigen::VectorXd areaScale;  // sqrt of the face Jacobian's area factor
  const Eigen::VectorXd* flatX = nullptr;
  const Eigen::VectorXd* flatY = nullptr;
  std::vector<MipLevel> mips;
  std::array<float, 256> toLinear{};
  std::array<Vector3d, 24> patchLinear;
  double exposureScale = 1.0;
  double referenceIrradiance = 1.0;

  Impl(const Scene& s, const mesh::TriangleMesh& m, const Page& p, const RenderOptions& o, std::uint64_t sd)
      : scene(s), sheet(m), page(p), options(o), seed(sd) {}
  ~Impl() {
    if (rtc != nullptr) rtcReleaseScene(rtc);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  void buildMips() {
    for (int i = 0; i < 256; ++i) toLinear[std::size_t(i)] = srgbToLinear(i / 255.0);
    std::array<std::uint8_t, 4096> toSrgb{};
    for (int i = 0; i < 4096; ++i) toSrgb[std::size_t(i)] = std::uint8_t(std::lround(linearToSrgb((i + 0.5) / 4096.0) * 255));
    MipLevel base;
    base.width = page.width;
    base.height = page.height;
    base.rgb.resize(std::size_t(page.width) * page.height * 3);
    for (std::size_t k = 0; k < std::size_t(page.width) * page.height; ++k) {
      for (int c = 0; c < 3; ++c) base.rgb[k * 3 + c] = page.rgba[k * 4 + c];
    }
    mips.push_back(std::move(base));
    while (mips.back().width > 1 || mips.back().height > 1) {
      const MipLevel& prev = mips.back();
      MipLevel next;
      next.width = std::max(1, prev.width / 2);
      next.height = std::max(1, prev.height / 2);
      next.rgb.resize(std::size_t(next.width) * next.height * 3);
      for (int y = 0; y < next.height; ++y) {
        for (int x = 0; x < next.width; ++x) {
          for (int c = 0; c < 3; ++c) {
            float sum = 0;
            for (int dy = 0; dy < 2; ++dy) {
              for (int dx = 0; dx < 2; ++dx) {
                const int sx = std::min(prev.width - 1, 2 * x + dx), sy = std::min(prev.height - 1, 2 * y + dy);
                sum += toLinear[prev.rgb[(std::size_t(sy) * prev.width + sx) * 3 + c]];
              }
            }
            next.rgb[(std::size_t(y) * next.width + x) * 3 + c] = toSrgb[std::size_t(std::min(4095.f, sum * 0.25f * 4096.f))];
          }
        }
      }
      mips.push_back(std::move(next));
    }
  }

  Vector3d bilinear(int level, double u, double v) const {
    const MipLevel& m = mips[std::size_t(level)];
    const double gx = std::clamp(u * m.width - 0.5, 0.0, double(m.width - 1));
    const double gy = std::clamp(v * m.height - 0.5, 0.0, double(m.height - 1));
    const int x0 = int(gx), y0 = int(gy);
    const int x1 = std::min(m.width - 1, x0 + 1), y1 = std::min(m.height - 1, y0 + 1);
    const double tx = gx - x0, ty = gy - y0;
    Vector3d out;
    for (int c = 0; c < 3; ++c) {
      const float a = toLinear[m.rgb[(std::size_t(y0) * m.width + x0) * 3 + c]];
      const float b = toLinear[m.rgb[(std::size_t(y0) * m.width + x1) * 3 + c]];
      const float d = toLinear[m.rgb[(std::size_t(y1) * m.width + x0) * 3 + c]];
      const float e = toLinear[m.rgb[(std::size_t(y1) * m.width + x1) * 3 + c]];
      out[c] = (1 - ty) * (a + tx * (b - a)) + ty * (d + tx * (e - d));
    }
    return out;
  }

  // Trilinear page albedo (linear RGB) at a flat position, `texels` = footprint in level-0 texels.
  Vector3d pageAlbedo(const Vector2d& flat, double texels) const {
    const double u = flat.x() / page.widthMm, v = flat.y() / page.heightMm;
    const double level = std::clamp(std::log2(std::max(1.0, texels)), 0.0, double(mips.size() - 1));
    const int l0 = int(level);
    const double t = level - l0;
    if (t < 1e-3 || l0 + 1 >= int(mips.size())) return bilinear(l0, u, v);
    return (1 - t) * bilinear(l0, u, v) + t * bilinear(l0 + 1, u, v);
  }

  Vector3d versoAlbedo(const Vector2d& flat) const {
    // The back carries the same scorch and stains (they go through the skin), but no writing.
    const double texels = page.pixelsPerMm() * 6.0;
    Vector3d a = pageAlbedo(flat, texels) * 1.06;
    const double n = detail::fbm(detail::hashWords(seed, 0xBAC), flat.x(), flat.y(), 40, 2);
    return a * (1 + 0.06 * n);
  }

  void build() {
    const int threads = detail::resolveThreads(options.threads);
    const std::string config = "threads=" + std::to_string(threads) + ",set_affinity=0";
    device = rtcNewDevice(config.c_str());
    RECTO_CHECK(device != nullptr, "cannot create the Embree device");
    rtc = rtcNewScene(device);
    rtcSetSceneFlags(rtc, RTC_SCENE_FLAG_ROBUST);
    // The sheet.
    {
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), std::size_t(sheet.V.rows())));
      for (Eigen::Index i = 0; i < sheet.V.rows(); ++i) for (int c = 0; c < 3; ++c) v[i * 3 + c] = float(sheet.V(i, c));
      auto* f = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), std::size_t(sheet.F.rows())));
      for (Eigen::Index i = 0; i < sheet.F.rows(); ++i) for (int c = 0; c < 3; ++c) f[i * 3 + c] = unsigned(sheet.F(i, c));
      rtcCommitGeometry(g);
      geomId[kSheet] = rtcAttachGeometry(rtc, g);
      rtcReleaseGeometry(g);
    }
    auto addQuad = [&](const std::array<Vector3d, 4>& p) {
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
      for (int i = 0; i < 4; ++i) for (int c = 0; c < 3; ++c) v[i * 3 + c] = float(p[std::size_t(i)][c]);
      auto* f = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 2));
      const unsigned idx[6] = {0, 1, 2, 0, 2, 3};
      std::copy(idx, idx + 6, f);
      rtcCommitGeometry(g);
      const unsigned id = rtcAttachGeometry(rtc, g);
      rtcReleaseGeometry(g);
      return id;
    };
    const double T = 20000;
    geomId[kTable] = addQuad({Vector3d(-T, -T, 0), Vector3d(T, -T, 0), Vector3d(T, T, 0), Vector3d(-T, T, 0)});
    if (scene.checker.present) {
      const ColourChecker& c = scene.checker;
      const Vector3d a = c.origin, b = a + c.widthMm() * c.axisX, d = a + c.heightMm() * c.axisY;
      geomId[kChecker] = addQuad({a, b, b + (d - a), d});
    }
    if (!scene.bearings.empty()) {
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), scene.bearings.size()));
      for (std::size_t i = 0; i < scene.bearings.size(); ++i) for (int c = 0; c < 4; ++c) v[i * 4 + c] = float(scene.bearings[i][c]);
      rtcCommitGeometry(g);
      geomId[kBearings] = rtcAttachGeometry(rtc, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(rtc);

    vertexNormals = mesh::vertexNormals(sheet.V, sheet.F);
    faceNormals = mesh::faceNormals(sheet.V, sheet.F);
    flatX = &sheet.vertexScalars.at(kFlatX);
    flatY = &sheet.vertexScalars.at(kFlatY);
    areaScale.resize(sheet.F.rows());
    const auto smax = sheet.faceScalars.find(kStretchMax), smin = sheet.faceScalars.find(kStretchMin);
    for (Eigen::Index f = 0; f < sheet.F.rows(); ++f) {
      areaScale(f) = (smax != sheet.faceScalars.end() && smin != sheet.faceScalars.end())
                         ? std::sqrt(std::max(1e-6, smax->second(f) * smin->second(f))) : 1.0;
    }
    for (int i = 0; i < 24; ++i) {
      const auto& s = ColourChecker::patchSrgb()[std::size_t(i)];
      patchLinear[std::size_t(i)] = Vector3d(srgbToLinear(s[0] / 255.0), srgbToLinear(s[1] / 255.0), srgbToLinear(s[2] / 255.0));
    }
    // Meter on the middle of the sheet: parchment should come out a little below white.
    const Vector3d centre(scene.sheetBounds.center().x(), scene.sheetBounds.center().y(), scene.sheetBounds.min().z());
    double E = 0;
    for (const AreaLight& light : scene.lights) {
      const int n = 24;
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          const Vector3d p = light.centre + (2 * (a + 0.5) / n - 1) * light.halfU + (2 * (b + 0.5) / n - 1) * light.halfV;
          const Vector3d w = p - centre;
          const double d2 = w.squaredNorm();
          const Vector3d wn = w / std::sqrt(d2);
          E += light.radiance * std::max(0.0, wn.z()) * std::max(0.0, -light.normal.dot(wn)) / d2 *
               (4 * light.halfU.norm() * light.halfV.norm()) / (n * n);
        }
      }
    }
    referenceIrradiance = E;
    exposureScale = 0.60 * kPi / (0.69 * E * (1 + options.ambient));
  }

  bool occludedSegment(const Vector3d& from, const Vector3d& dir, double distance) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay ray{};
    ray.org_x = float(from.x()); ray.org_y = float(from.y()); ray.org_z = float(from.z());
    ray.dir_x = float(dir.x()); ray.dir_y = float(dir.y()); ray.dir_z = float(dir.z());
    ray.tnear = 0.0f;
    ray.tfar = float(distance);
    ray.mask = 0xFFFFFFFFu;
    ray.flags = 0;
    rtcOccluded1(rtc, &ctx, &ray);
    return ray.tfar < 0.0f;
  }

  // Irradiance from the lamps at p with normal n, one stratified sample per lamp.
  double irradiance(const Vector3d& p, const Vector3d& n, std::uint64_t sampleHash, bool shadows = true) const {
    double E = 0;
    for (std::size_t k = 0; k < scene.lights.size(); ++k) {
      const AreaLight& light = scene.lights[k];
      const std::uint64_t h = detail::hashWords(sampleHash, k);
      const double a = detail::unitFromHash(h) * 2 - 1, b = detail::unitFromHash(detail::mix64(h)) * 2 - 1;
      const Vector3d q = light.centre + a * light.halfU + b * light.halfV;
      Vector3d w = q - p;
      const double d2 = w.squaredNorm(), d = std::sqrt(d2);
      w /= d;
      const double cs = n.dot(w), cl = -light.normal.dot(w);
      if (cs <= 0 || cl <= 0) continue;
      if (shadows && occludedSegment(p, w, d)) continue;
      E += light.radiance * cs * cl / d2 * (4 * light.halfU.norm() * light.halfV.norm());
    }
    return E;
  }

  // Radiance (before exposure) along one camera ray.
  Vector3d trace(const Vector3d& origin, const Vector3d& dir, double pixelAngle, std::uint64_t sampleHash) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = float(origin.x()); rh.ray.org_y = float(origin.y()); rh.ray.org_z = float(origin.z());
    rh.ray.dir_x = float(dir.x()); rh.ray.dir_y = float(dir.y()); rh.ray.dir_z = float(dir.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = 1e30f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtc, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return Vector3d::Zero();
    const double t = rh.ray.tfar;
    const Vector3d p = origin + t * dir;
    const double ambient = options.ambient * referenceIrradiance;
    if (rh.hit.geomID == geomId[kSheet]) {
      const Eigen::Index f = rh.hit.primID;
      const double u = rh.hit.u, v = rh.hit.v, w0 = 1 - u - v;
      const int a = sheet.F(f, 0), b = sheet.F(f, 1), c = sheet.F(f, 2);
      const Vector3d fn = faceNormals.row(f).transpose();
      const bool front = fn.dot(dir) < 0;
      Vector3d n = (w0 * vertexNormals.row(a) + u * vertexNormals.row(b) + v * vertexNormals.row(c)).transpose().normalized();
      Vector3d g = fn;
      if (!front) { n = -n; g = -g; }
      if (n.dot(dir) >= 0) n = g;
      const Vector2d flat(w0 * (*flatX)(a) + u * (*flatX)(b) + v * (*flatX)(c), w0 * (*flatY)(a) + u * (*flatY)(b) + v * (*flatY)(c));
      Vector3d albedo;
      if (front) {
        const double cosine = std::max(0.05, -n.dot(dir));
        const double surfaceMm = t * pixelAngle / std::sqrt(cosine);
        const double texels = surfaceMm / areaScale(f) * page.pixelsPerMm() / std::sqrt(double(options.samplesPerPixel));
        albedo = pageAlbedo(flat, texels);
      } else {
        albedo = versoAlbedo(flat);
      }
      const double E = irradiance(p + 0.02 * g, n, sampleHash);
      return albedo * ((E + ambient) / kPi);
    }
    if (rh.hit.geomID == geomId[kChecker]) {
      const ColourChecker& ck = scene.checker;
      const Vector3d d = p - ck.origin;
      const double x = d.dot(ck.axisX) - ck.borderMm, y = d.dot(ck.axisY) - ck.borderMm;
      Vector3d albedo = Vector3d::Constant(0.012);
      if (x >= 0 && y >= 0) {
        const int col = int(x / ck.pitchMm), row = int(y / ck.pitchMm);
        if (col < ColourChecker::kColumns && row < ColourChecker::kRows && x - col * ck.pitchMm < ck.patchMm &&
            y - row * ck.pitchMm < ck.patchMm) {
          albedo = patchLinear[std::size_t(row * ColourChecker::kColumns + col)];
        }
      }
      const Vector3d n = Vector3d::UnitZ();
      return albedo * ((irradiance(p + 0.02 * n, n, sampleHash) + ambient) / kPi);
    }
    if (rh.hit.geomID == geomId[kBearings]) {
      const Eigen::Vector4d& s = scene.bearings[rh.hit.primID];
      const Vector3d n = (p - s.head<3>()).normalized();
      const Vector3d r = dir - 2 * dir.dot(n) * n;
      double mirror = 0.015 * referenceIrradiance / kPi;
      for (const AreaLight& light : scene.lights) {
        const double dn = r.dot(light.normal);
        if (dn >= 0) continue;
        const double tl = (light.centre - p).dot(light.normal) / dn;
        if (tl <= 0) continue;
        const Vector3d q = p + tl * r - light.centre;
        if (std::abs(q.dot(light.halfU)) <= light.halfU.squaredNorm() && std::abs(q.dot(light.halfV)) <= light.halfV.squaredNorm()) {
          mirror = light.radiance * 0.8;
        }
      }
      const double diffuse = 0.04 * (irradiance(p + 0.02 * n, n, sampleHash, false) + ambient) / kPi;
      return Vector3d::Constant(mirror + diffuse);
    }
    // Black velvet: very dark, with a faint pile texture; shadows on it are too dark to see, so
    // its lighting skips the shadow rays (most of an overview is velvet).
    const double pile = 1 + 0.35 * detail::valueNoise(detail::hashWords(seed, 0x7E1), p.x() / 0.7, p.y() / 0.7);
    const Vector3d albedo = Vector3d(1.0, 0.97, 1.02) * (scene.velvetAlbedo * pile);
    const Vector3d n = Vector3d::UnitZ();
    return albedo * ((irradiance(p + 0.02 * n, n, sampleHash, false) + ambient) / kPi);
  }
};

Renderer::Renderer(const Scene& scene, const mesh::TriangleMesh& sheet, const Page& page, const RenderOptions& options,
                   std::uint64_t seed)
    : impl_(std::make_unique<Impl>(scene, sheet, page, options, seed)) {
  RECTO_CHECK(options.Check().isOk(), "invalid RenderOptions");
  RECTO_CHECK(sheet.vertexScalars.count(kFlatX) && sheet.vertexScalars.count(kFlatY), "sheet needs flat_x / flat_y");
  impl_->buildMips();
  impl_->build();
}

Renderer::~Renderer() = default;

bool Renderer::occluded(const Vector3d& from, const Vector3d& to, double epsilonMm) const {
  const Vector3d d = to - from;
  const double len = d.norm();
  if (len <= epsilonMm) return false;
  return impl_->occludedSegment(from, d / len, len - epsilonMm);
}

std::vector<char> Renderer::vertexVisibility(const Camera& camera) const {
  const Eigen::Index n = impl_->sheet.V.rows();
  std::vector<char> visible(std::size_t(n), 0);
  const Vector3d c = camera.centre();
  const int chunk = 1024;
  detail::parallelFor(int((n + chunk - 1) / chunk), impl_->options.threads, [&](int item) {
    for (Eigen::Index v = Eigen::Index(item) * chunk; v < std::min<Eigen::Index>(n, Eigen::Index(item + 1) * chunk); ++v) {
      const Vector3d p = impl_->sheet.V.row(v).transpose();
      const auto pixel = camera.project(p);
      if (!pixel || !camera.inside(*pixel)) continue;
      if (impl_->vertexNormals.row(v).dot((c - p).transpose()) <= 0) continue;
      const double eps = 0.1 + 5e-4 * (p - c).norm();
      visible[std::size_t(v)] = occluded(c, p, eps) ? 0 : 1;
    }
  });
  return visible;
}

Result<RgbImage> Renderer::render(const Camera& camera, const JobContext& context) const {
  const Impl& im = *impl_;
  const int W = camera.width, H = camera.height;
  const int spp = im.options.samplesPerPixel;
  const int grid = int(std::lround(std::sqrt(double(spp))));
  const bool stratified = grid * grid == spp;
  std::vector<float> linear(std::size_t(W) * H * 3, 0.f);
  const Vector3d origin = camera.centre();
  const double pixelAngle = 1.0 / camera.f;
  const std::uint64_t imageSeed = detail::hashWords(im.seed, 0x1A6E, std::uint64_t(camera.id));
  const int rowsPerItem = 4;
  const int items = (H + rowsPerItem - 1) / rowsPerItem;
  std::atomic<int> done{0};
  std::atomic<bool> cancelled{false};
  detail::parallelFor(items, im.options.threads, [&](int item) {
    if (cancelled.load(std::memory_order_relaxed)) return;
    for (int j = item * rowsPerItem; j < std::min(H, (item + 1) * rowsPerItem); ++j) {
      for (int i = 0; i < W; ++i) {
        Vector3d sum = Vector3d::Zero();
        for (int s = 0; s < spp; ++s) {
          const std::uint64_t h = detail::hashWords(imageSeed, std::uint64_t(j) * 65536u + std::uint64_t(i), std::uint64_t(s));
          double sx = detail::unitFromHash(h), sy = detail::unitFromHash(detail::mix64(h ^ 0x55));
          if (stratified) { sx = (s % grid + sx) / grid; sy = (s / grid + sy) / grid; }
          const Vector3d dir = camera.rayDirection(Vector2d(i + sx, j + sy));
          sum += im.trace(origin, dir, pixelAngle, detail::mix64(h + 1));
        }
        sum /= spp;
        float* o = &linear[(std::size_t(j) * W + i) * 3];
        for (int c = 0; c < 3; ++c) o[c] = float(sum[c]);
      }
    }
    const int finished = done.fetch_add(1) + 1;
    if (item % 32 == 0) {
      if (context.stopRequested()) cancelled.store(true);
      (void)finished;
    }
  });
  if (cancelled.load() || context.stopRequested()) return Error{ErrorCode::Cancelled, "rendering was cancelled"};

  if (camera.blurSigmaPx > 0) {
    const double sigma = camera.blurSigmaPx;
    const int radius = int(std::ceil(3 * sigma));
    std::vector<double> kernel(std::size_t(2 * radius + 1));
    double norm = 0;
    for (int k = -radius; k <= radius; ++k) norm += kernel[std::size_t(k + radius)] = std::exp(-0.5 * k * k / (sigma * sigma));
    for (double& k : kernel) k /= norm;
    std::vector<float> tmp(linear.size());
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<float>& src = pass == 0 ? linear : tmp;
      std::vector<float>& dst = pass == 0 ? tmp : linear;
      for (int j = 0; j < H; ++j) {
        for (int i = 0; i < W; ++i) {
          for (int c = 0; c < 3; ++c) {
            double acc = 0;
            for (int k = -radius; k <= radius; ++k) {
              const int x = pass == 0 ? std::clamp(i + k, 0, W - 1) : i, y = pass == 0 ? j : std::clamp(j + k, 0, H - 1);
              acc += kernel[std::size_t(k + radius)] * src[(std::size_t(y) * W + x) * 3 + c];
            }
            dst[(std::size_t(j) * W + i) * 3 + c] = float(acc);
          }
        }
      }
    }
  }

  RgbImage image;
  image.width = W;
  image.height = H;
  image.rgb.resize(std::size_t(W) * H * 3);
  const double scale = im.exposureScale * camera.exposure;
  const double halfDiag2 = 0.25 * (double(W) * W + double(H) * H);
  const std::uint64_t noiseSeed = detail::hashWords(imageSeed, 0x4015E);
  for (int j = 0; j < H; ++j) {
    for (int i = 0; i < W; ++i) {
      const double r2 = ((i + 0.5 - camera.cx) * (i + 0.5 - camera.cx) + (j + 0.5 - camera.cy) * (j + 0.5 - camera.cy)) / halfDiag2;
      const double vignette = 1 - im.options.vignetting * std::min(1.0, r2);
      for (int c = 0; c < 3; ++c) {
        const std::size_t k = (std::size_t(j) * W + i) * 3 + c;
        double v = linear[k] * scale * vignette;
        const std::uint64_t h = detail::hashWords(noiseSeed, k);
        const double u1 = 1 - detail::unitFromHash(h), u2 = detail::unitFromHash(detail::mix64(h));
        const double gauss = std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
        v += gauss * std::sqrt(im.options.shotNoise * std::max(0.0, v) + im.options.readNoise * im.options.readNoise);
        image.rgb[k] = std::uint8_t(std::lround(linearToSrgb(v) * 255));
      }
    }
  }
  return image;
}

}  // namespace recto::synth
