#include "recto/synth/camera_rig.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "random.h"

namespace recto::synth {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
}  // namespace

Status RigOptions::Check() const {
  if (images < 1 || images > 1000) return Error{ErrorCode::BadInput, "--images must be between 1 and 1000"};
  if (width < 64 || width > 12000) return Error{ErrorCode::BadInput, "--width must be between 64 and 12000 pixels"};
  if (!(sensorWidthMm > 1 && minFocalMm > 1 && maxFocalMm >= minFocalMm)) {
    return Error{ErrorCode::BadInput, "sensor width and focal range must be positive and ordered"};
  }
  if (!(maxDistortion >= 0 && maxDistortion < 0.2)) return Error{ErrorCode::BadInput, "distortion must be in [0, 0.2)"};
  if (!(positionJitterMm >= 0 && angleJitterDeg >= 0 && exposureJitterStops >= 0)) {
    return Error{ErrorCode::BadInput, "jitter must be non-negative"};
  }
  if (!(blurredFraction >= 0 && blurredFraction <= 1)) return Error{ErrorCode::BadInput, "blurred fraction must be in [0, 1]"};
  return {};
}

void lookAt(Camera& camera, const Vector3d& centre, const Vector3d& target, const Vector3d& up, double rollRad) {
  const Vector3d z = (target - centre).normalized();
  Vector3d upProjected = up - up.dot(z) * z;
  if (upProjected.norm() < 1e-6) upProjected = Vector3d::UnitY() - Vector3d::UnitY().dot(z) * z;
  const Vector3d y0 = -upProjected.normalized();
  const Vector3d x0 = y0.cross(z);
  const Vector3d x = std::cos(rollRad) * x0 + std::sin(rollRad) * y0;
  const Vector3d y = z.cross(x);
  camera.R.row(0) = x.transpose();
  camera.R.row(1) = y.transpose();
  camera.R.row(2) = z.transpose();
  camera.t = -camera.R * centre;
  camera.focusDistanceMm = (target - centre).norm();
}

namespace {

// Random small rotation of the viewing direction (hand-held aim error).
Vector3d jitterTarget(detail::Rng& rng, const Vector3d& centre, const Vector3d& target, double angleRad) {
  const double d = (target - centre).norm();
  return target + Vector3d(rng.normal(), rng.normal(), 0.3 * rng.normal()) * (angleRad * d / std::sqrt(2.0));
}

// Largest |normalised coordinate| of the points over the half field of view, in the worse axis.
double fieldUse(const Camera& c, const std::vector<Vector3d>& points) {
  double worst = 0;
  for (const Vector3d& p : points) {
    const Vector3d q = c.R * p + c.t;
    if (q.z() <= 1) return 1e9;
    worst = std::max({worst, std::abs(c.f * q.x() / q.z()) / (0.5 * c.width), std::abs(c.f * q.y() / q.z()) / (0.5 * c.height)});
  }
  return worst;
}

}  // namespace

std::vector<Camera> makeCameraRig(const RigOptions& options, const mesh::TriangleMesh& sheet, const Fold& fold,
                                  const Scene& scene, std::uint64_t seed) {
  RECTO_CHECK(options.Check().isOk(), "invalid RigOptions");
  detail::Rng rng(detail::hashWords(seed, 0xCA3E4A));
  const int N = options.images;
  int overviews = N >= 24 ? std::clamp(N / 3, 8, 10) : std::max(1, (N + 1) / 3);
  int foldViews = fold.active ? std::min(2, N - overviews) : 0;
  if (N == 1) foldViews = 0;
  const int closeUps = N - overviews - foldViews;
  const int height = int(std::lround(options.width * 2.0 / 3.0));

  auto makeIntrinsics = [&](double focalMm) {
    Camera c;
    c.width = options.width;
    c.height = height;
    c.sensorWidthMm = options.sensorWidthMm;
    c.focalMm = std::round(focalMm);  // EXIF focal lengths are whole millimetres
    c.f = c.focalMm * options.width / options.sensorWidthMm;
    c.cx = 0.5 * c.width + rng.uniform(-0.01, 0.01) * c.width;
    c.cy = 0.5 * c.height + rng.uniform(-0.01, 0.01) * c.height;
    // Barrel distortion at the wide end, turning mildly pincushion at the long end.
    const double zoom = (c.focalMm - options.minFocalMm) / std::max(1.0, options.maxFocalMm - options.minFocalMm);
    c.k1 = options.maxDistortion * (-1.0 + 1.3 * zoom) * rng.uniform(0.7, 1.0);
    c.k2 = 0.2 * options.maxDistortion * rng.uniform(-1, 1);
    c.exposure = std::exp2(options.exposureJitterStops * rng.normal());
    return c;
  };

  std::vector<Vector3d> corners;
  for (int k = 0; k < 8; ++k) {
    corners.emplace_back(k & 1 ? scene.bounds.max().x() : scene.bounds.min().x(),
                         k & 2 ? scene.bounds.max().y() : scene.bounds.min().y(),
                         k & 4 ? scene.bounds.max().z() : scene.bounds.min().z());
  }
  const Vector3d sceneCentre = scene.bounds.center();
  std::vector<Camera> cameras;
  const double ringBase = rng.uniform(0, 2 * kPi);
  for (int k = 0; k < overviews; ++k) {
    Camera c = makeIntrinsics(rng.uniform(options.minFocalMm, std::min(options.maxFocalMm, 45.0)));
    c.role = ImageRole::Overview;
    const double az = ringBase + 2 * kPi * (k + rng.uniform(-0.12, 0.12)) / overviews;
    const double el = rng.uniform(52, 72) * kDeg;
    const Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const Vector3d target = sceneCentre + Vector3d(rng.normal(), rng.normal(), 0) * 8.0;
    const double roll = rng.uniform(-4, 4) * kDeg + (rng.uniform() < 0.2 ? kPi / 2 : 0.0);
    // Back off until everything fits in 97% of the frame.
    double lo = 50, hi = 20000;
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      lookAt(c, target + mid * dir, target, Vector3d::UnitZ(), roll);
      (fieldUse(c, corners) > 0.97 ? lo : hi) = mid;
    }
    lookAt(c, target + hi * dir, target, Vector3d::UnitZ(), roll);
    cameras.push_back(c);
  }

  // Close-ups aimed at a grid of points over the sheet, each at a sheet vertex near the cell.
  const Eigen::AlignedBox3d& sb = scene.sheetBounds;
  const double aspect = sb.sizes().y() / std::max(1.0, sb.sizes().x());
  const int cols = std::max(1, int(std::lround(std::sqrt(std::max(1, closeUps) / aspect))));
  const int rows = std::max(1, (closeUps + cols - 1) / cols);
  const Eigen::MatrixX3d normals = mesh::vertexNormals(sheet.V, sheet.F);
  auto nearestVertex = [&](const Vector2d& xy) {
    Eigen::Index best = 0;
    double bestD = 1e300;
    for (Eigen::Index v = 0; v < sheet.V.rows(); ++v) {
      const double d = (sheet.V.row(v).head<2>().transpose() - xy).squaredNorm();
      if (d < bestD && normals(v, 2) > 0.3) { bestD = d; best = v; }
    }
    return best;
  };
  for (int k = 0; k < closeUps; ++k) {
    const int r = k / cols, col = k % cols;
    const Vector2d cell(sb.min().x() + (col + 0.5 + rng.uniform(-0.15, 0.15)) * sb.sizes().x() / cols,
                        sb.max().y() - (r + 0.5 + rng.uniform(-0.15, 0.15)) * sb.sizes().y() / rows);
    const Eigen::Index v = nearestVertex(cell);
    const Vector3d target = sheet.V.row(v).transpose();
    Camera c = makeIntrinsics(rng.uniform(std::max(options.minFocalMm, 50.0), options.maxFocalMm));
    c.role = ImageRole::CloseUp;
    const double tilt = rng.uniform(8, 30) * kDeg, az = rng.uniform(0, 2 * kPi);
    const Vector3d dir(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
    // Stand off so that the frame spans about a third of the sheet.
    const double span = rng.uniform(0.28, 0.4) * std::max(sb.sizes().x(), sb.sizes().y());
    const double distance = std::clamp(span * c.f / c.width, 150.0, 2500.0);
    const Vector3d centre = target + distance * dir + Vector3d(rng.normal(), rng.normal(), rng.normal()) * options.positionJitterMm;
    lookAt(c, centre, jitterTarget(rng, centre, target, options.angleJitterDeg * kDeg), Vector3d::UnitY(),
           rng.uniform(-12, 12) * kDeg);
    cameras.push_back(c);
  }

  // Views into the fold: low, from the open side of the flap, aimed under it.
  for (int k = 0; k < foldViews; ++k) {
    const Vector3d n(fold.normal.x(), fold.normal.y(), 0);
    const Vector3d along(-n.y(), n.x(), 0);
    const Vector3d under = Vector3d(fold.point.x(), fold.point.y(), 0) + along * rng.uniform(-15, 15) - n * rng.uniform(18, 30);
    // The nearest sheet vertex below the fold line is the target.
    Eigen::Index best = 0;
    double bestD = 1e300;
    for (Eigen::Index v = 0; v < sheet.V.rows(); ++v) {
      const Vector3d p = sheet.V.row(v).transpose();
      const double d = (p.head<2>() - under.head<2>()).squaredNorm() + 4 * p.z() * p.z();
      if (d < bestD) { bestD = d; best = v; }
    }
    const Vector3d target = sheet.V.row(best).transpose();
    Camera c = makeIntrinsics(rng.uniform(45, std::max(45.0, std::min(options.maxFocalMm, 80.0))));
    c.role = ImageRole::Fold;
    const double side = (k % 2 ? 1 : -1) * rng.uniform(10, 30) * kDeg;
    const Vector3d horizontal = -(std::cos(side) * n + std::sin(side) * along);
    const double el = rng.uniform(14, 22) * kDeg;
    const double distance = rng.uniform(260, 380);
    const Vector3d centre = target + distance * (std::cos(el) * horizontal + Vector3d(0, 0, std::sin(el)));
    lookAt(c, centre, jitterTarget(rng, centre, target, 0.5 * options.angleJitterDeg * kDeg), Vector3d::UnitZ(),
           rng.uniform(-5, 5) * kDeg);
    cameras.push_back(c);
  }

  for (std::size_t i = 0; i < cameras.size(); ++i) {
    Camera& c = cameras[i];
    c.id = int(i) + 1;
    char name[32];
    std::snprintf(name, sizeof name, "IMG_%04d.jpg", c.id);
    c.name = name;
    if (c.role != ImageRole::Overview && rng.uniform() < options.blurredFraction) c.blurSigmaPx = rng.uniform(0.7, 1.4);
  }
  return cameras;
}

}  // namespace recto::synth
