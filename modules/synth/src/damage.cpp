#include "recto/synth/damage.h"

#include <algorithm>
#include <cmath>

#include "random.h"

namespace recto::synth {

using detail::fbm;
using detail::hashWords;
using detail::smoothstep;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

const char* presetName(Preset preset) {
  switch (preset) {
    case Preset::Flat: return "flat";
    case Preset::Curled: return "curled";
    case Preset::Shrunk: return "shrunk";
    case Preset::Crumpled: return "crumpled";
  }
  return "?";
}

std::optional<Preset> parsePreset(std::string_view name) {
  for (Preset p : {Preset::Flat, Preset::Curled, Preset::Shrunk, Preset::Crumpled}) {
    if (name == presetName(p)) return p;
  }
  return std::nullopt;
}

Status DamageOptions::Check() const {
  if (!(pageWidthMm >= 50 && pageWidthMm <= 1000 && pageHeightMm >= 50 && pageHeightMm <= 1000)) {
    return Error{ErrorCode::BadInput, "page size must be between 50 and 1000 mm"};
  }
  if (!(minShrink >= 0.2 && minShrink <= 1.0)) return Error{ErrorCode::BadInput, "minShrink must be in [0.2, 1]"};
  if (holes < 0 || holes > 20) return Error{ErrorCode::BadInput, "holes must be in [0, 20]"};
  if (!(foldAngleDeg >= 0 && foldAngleDeg <= 175)) return Error{ErrorCode::BadInput, "fold angle must be in [0, 175] degrees"};
  if (!(foldRadiusMm >= 0.5 && foldRadiusMm <= 50)) return Error{ErrorCode::BadInput, "fold radius must be in [0.5, 50] mm"};
  return {};
}

DamageModel::DamageModel(const DamageOptions& options, std::uint64_t seed) : options_(options), seed_(seed) {
  RECTO_CHECK(options.Check().isOk(), "invalid DamageOptions");
  const double W = options.pageWidthMm, H = options.pageHeightMm;
  detail::Rng rng(hashWords(seed, 0xDA4A6E));
  const bool damaged = options.preset == Preset::Shrunk || options.preset == Preset::Crumpled;

  // Burnt edges: two adjacent sides, sometimes a third; the fold goes at the opposite corner.
  const int burntCorner = rng.integer(0, 3);  // corner k joins sides k and (k+3)%4 (top, right, bottom, left)
  if (damaged) {
    edges_.push_back({burntCorner, rng.uniform(60, 110), rng.next()});
    edges_.push_back({(burntCorner + 3) % 4, rng.uniform(50, 100), rng.next()});
    if (rng.uniform() < 0.5) edges_.push_back({(burntCorner + 1) % 4, rng.uniform(25, 50), rng.next()});
  }
  // Sample burn and material on a grid (both are needed per page pixel).
  gridW_ = int(std::ceil((W + 4) / gridStep_)) + 1;
  gridH_ = int(std::ceil((H + 4) / gridStep_)) + 1;
  burnGrid_.assign(std::size_t(gridW_) * gridH_, 0.f);
  if (damaged) {
    // Notches bite into the burnt edges; holes sit where the parchment is weakened.
    for (const Edge& e : edges_) {
      const int count = rng.integer(1, 2);
      for (int i = 0; i < count; ++i) {
        const double along = rng.uniform(0.2, 0.8);
        Vector2d c;
        switch (e.side) {
          case 0: c = {along * W, 0}; break;
          case 1: c = {W, along * H}; break;
          case 2: c = {along * W, H}; break;
          default: c = {0, along * H}; break;
        }
        notches_.push_back({c, rng.uniform(10, 24)});
      }
    }
    for (int i = 0; i < options.holes; ++i) {
      holes_.push_back({Vector2d(rng.uniform(0.2, 0.8) * W, rng.uniform(0.2, 0.8) * H), rng.uniform(5, 12)});
    }
  }
  for (int j = 0; j < gridH_; ++j) {
    for (int i = 0; i < gridW_; ++i) {
      burnGrid_[std::size_t(j) * gridW_ + i] = float(burnExact(Vector2d(i * gridStep_ - 2, j * gridStep_ - 2)));
    }
  }
  materialGrid_.assign(burnGrid_.size(), 0.f);
  for (int j = 0; j < gridH_; ++j) {
    for (int i = 0; i < gridW_; ++i) {
      materialGrid_[std::size_t(j) * gridW_ + i] = float(materialExact(Vector2d(i * gridStep_ - 2, j * gridStep_ - 2)));
    }
  }

  if (damaged) {
    const double base = rng.uniform(0, kPi / 3);
    for (int i = 0; i < 3; ++i) {
      const double a = base + i * kPi / 3 + rng.uniform(-0.15, 0.15);
      // Shrinking along neighbouring axes compounds, so each takes a root of the target.
      warps_.push_back({Vector2d(std::cos(a), std::sin(a)), (1 - std::pow(options.minShrink, 0.4)) * rng.uniform(0.85, 1.0), rng.next()});
    }
    mildShrink_ = rng.uniform(0.04, 0.08);
  }

  if (options.preset == Preset::Curled) {
    const double angle = rng.uniform(-0.4, 0.4);
    curlAxis_ = Vector2d(std::cos(angle), std::sin(angle));
    const double reach = 0.5 * (std::abs(curlAxis_.x()) * W + std::abs(curlAxis_.y()) * H) + 5;
    const double lenR = rng.uniform(70, 120), lenL = rng.uniform(70, 120);
    const double thetaR = rng.uniform(50, 95) * kPi / 180, thetaL = rng.uniform(40, 90) * kPi / 180;
    const double kR = 2 * thetaR / lenR, kL = 2 * thetaL / lenL;
    const int n = int(std::ceil(reach / curlStep_));
    curlOrigin_ = -n * curlStep_;
    std::vector<double> theta(std::size_t(2 * n + 1));
    auto kappa = [&](double s) {
      return kR * smoothstep(reach - lenR, reach, s) + kL * smoothstep(reach - lenL, reach, -s);
    };
    theta[std::size_t(n)] = 0;
    for (int i = n + 1; i <= 2 * n; ++i) {
      const double s = (i - n) * curlStep_;
      theta[std::size_t(i)] = theta[std::size_t(i - 1)] + 0.5 * curlStep_ * (kappa(s) + kappa(s - curlStep_));
    }
    for (int i = n - 1; i >= 0; --i) {
      const double s = (i - n) * curlStep_;
      theta[std::size_t(i)] = theta[std::size_t(i + 1)] - 0.5 * curlStep_ * (kappa(s) + kappa(s + curlStep_));
    }
    curlX_.assign(theta.size(), 0);
    curlZ_.assign(theta.size(), 0);
    for (int i = n + 1; i <= 2 * n; ++i) {
      const double mid = 0.5 * (theta[std::size_t(i)] + theta[std::size_t(i - 1)]);
      curlX_[std::size_t(i)] = curlX_[std::size_t(i - 1)] + curlStep_ * std::cos(mid);
      curlZ_[std::size_t(i)] = curlZ_[std::size_t(i - 1)] + curlStep_ * std::sin(mid);
    }
    for (int i = n - 1; i >= 0; --i) {
      const double mid = 0.5 * (theta[std::size_t(i)] + theta[std::size_t(i + 1)]);
      curlX_[std::size_t(i)] = curlX_[std::size_t(i + 1)] - curlStep_ * std::cos(mid);
      curlZ_[std::size_t(i)] = curlZ_[std::size_t(i + 1)] - curlStep_ * std::sin(mid);
    }
  }

  if (options.preset == Preset::Crumpled) {
    heightScale_ = 1.0;
    const int nBumps = rng.integer(5, 8);
    for (int i = 0; i < nBumps; ++i) {
      bumps_.push_back({Vector2d(rng.uniform(-0.4, 0.4) * W, rng.uniform(-0.4, 0.4) * H), rng.uniform(18, 45),
                        rng.uniform(-4, 6)});
    }
    crater_ = {Vector2d(rng.uniform(-0.2, 0.2) * W, rng.uniform(-0.2, 0.2) * H), rng.uniform(22, 32), rng.uniform(5, 8)};
    hasCrater_ = true;
    const int nCreases = rng.integer(3, 5);
    for (int i = 0; i < nCreases; ++i) {
      const double a = rng.uniform(0, kPi);
      creases_.push_back({Vector2d(rng.uniform(-0.3, 0.3) * W, rng.uniform(-0.3, 0.3) * H), Vector2d(std::cos(a), std::sin(a)),
                          rng.uniform(2.5, 6), rng.uniform(2, 5) * (rng.uniform() < 0.6 ? 1 : -1), rng.uniform(60, 160)});
    }
    // The fold turns over the corner opposite the burnt one.
    const int corner = (burntCorner + 2) % 4;
    const Vector2d corners[4] = {{0, 0}, {W, 0}, {W, H}, {0, H}};
    const Vector2d c = corners[corner], next = corners[(corner + 1) % 4], prev = corners[(corner + 3) % 4];
    const double a = rng.uniform(95, 130), b = rng.uniform(95, 130);
    const Vector2d p1 = c + a * (next - c).normalized(), p2 = c + b * (prev - c).normalized();
    const Vector2d u1 = shrink(p1), u2 = shrink(p2), uc = shrink(c);
    const Vector2d dir = (u2 - u1).normalized();
    Vector2d normal(-dir.y(), dir.x());
    if ((uc - u1).dot(normal) < 0) normal = -normal;
    fold_ = {true, u1, normal, options.foldRadiusMm, options.foldAngleDeg * kPi / 180};
  }

  // Lift the sheet so that it rests on the table.
  double minZ = 1e9;
  for (double y = 0; y <= H; y += 4) {
    for (double x = 0; x <= W; x += 4) {
      if (hasMaterial({x, y})) minZ = std::min(minZ, deform({x, y}).z());
    }
  }
  lift_ = minZ < 1e8 ? 0.2 - minZ : 0.0;
}

double DamageModel::burnExact(const Vector2d& p) const {
  const double W = options_.pageWidthMm, H = options_.pageHeightMm;
  double intact = 1.0;
  for (const Edge& e : edges_) {
    const double d[4] = {p.y(), W - p.x(), H - p.y(), p.x()};
    const double noisy = d[e.side] + 14 * fbm(e.noiseSeed, p.x(), p.y(), 45, 3);
    const double b = 1 - smoothstep(0, e.depth, noisy);
    intact *= 1 - b;
  }
  return 1 - intact;
}

double DamageModel::materialExact(const Vector2d& p) const {
  const double W = options_.pageWidthMm, H = options_.pageHeightMm;
  double m = std::min({p.x(), W - p.x(), p.y(), H - p.y()});
  for (const Edge& e : edges_) {
    const double d[4] = {p.y(), W - p.x(), H - p.y(), p.x()};
    const double ragged = 2.5 + 9 * (0.5 + 0.5 * fbm(e.noiseSeed + 17, p.x(), p.y(), 16, 3));
    m = std::min(m, d[e.side] + 6 * fbm(e.noiseSeed, p.x(), p.y(), 45, 3) - ragged);
  }
  for (const Notch& n : notches_) {
    const double r = (p - n.centre).norm() / n.radius + 0.3 * fbm(hashWords(seed_, 51), p.x(), p.y(), 8, 2);
    m = std::min(m, (r - 1) * n.radius);
  }
  for (const Hole& h : holes_) {
    const double r = (p - h.centre).norm() / h.radius + 0.3 * fbm(hashWords(seed_, 52), p.x(), p.y(), 5, 2);
    m = std::min(m, (r - 1) * h.radius);
  }
  return m;
}

double DamageModel::gridSample(const std::vector<float>& grid, const Vector2d& p) const {
  const double gx = std::clamp((p.x() + 2) / gridStep_, 0.0, double(gridW_ - 1) - 1e-9);
  const double gy = std::clamp((p.y() + 2) / gridStep_, 0.0, double(gridH_ - 1) - 1e-9);
  const int i = int(gx), j = int(gy);
  const double tx = gx - i, ty = gy - j;
  const std::size_t k = std::size_t(j) * gridW_ + i;
  const double a = grid[k] + tx * (grid[k + 1] - grid[k]);
  const double b = grid[k + gridW_] + tx * (grid[k + gridW_ + 1] - grid[k + gridW_]);
  return a + ty * (b - a);
}

double DamageModel::burn(const Vector2d& flat) const { return gridSample(burnGrid_, flat); }

bool DamageModel::hasMaterial(const Vector2d& flat) const {
  const double W = options_.pageWidthMm, H = options_.pageHeightMm;
  if (flat.x() < 0 || flat.y() < 0 || flat.x() > W || flat.y() > H) return false;
  return gridSample(materialGrid_, flat) > 0;
}

double DamageModel::warpScale(const Warp& warp, const Vector2d& q) const {
  const Vector2d flat(q.x() + 0.5 * options_.pageWidthMm, 0.5 * options_.pageHeightMm - q.y());
  const double w = burn(flat) * (0.75 + 0.25 * detail::valueNoise(warp.noiseSeed, q.x() / 90, q.y() / 90));
  const double mild = mildShrink_ * (0.5 + 0.5 * detail::valueNoise(warp.noiseSeed + 1, q.x() / 120, q.y() / 120));
  return 1 - warp.strength * w - mild;
}

Vector2d DamageModel::shrink(const Vector2d& flat) const {
  Vector2d q(flat.x() - 0.5 * options_.pageWidthMm, 0.5 * options_.pageHeightMm - flat.y());
  for (const Warp& w : warps_) {
    // A monotone 1D remapping along the warp's axis, varying smoothly across it: its Jacobian
    // scales the axis direction only, so it is injective, and the three axes make it anisotropic.
    const Vector2d b(-w.axis.y(), w.axis.x());
    const double s = q.dot(w.axis), t = q.dot(b);
    const int n = std::max(8, int(std::abs(s) / 3.0));
    const double h = s / n;
    double integral = 0;
    for (int k = 0; k < n; ++k) integral += warpScale(w, ((k + 0.5) * h) * w.axis + t * b);
    q += (integral * h - s) * w.axis;
  }
  return q;
}

Vector3d DamageModel::curl(const Vector2d& q) const {
  const double s = q.dot(curlAxis_);
  const double g = std::clamp((s - curlOrigin_) / curlStep_, 0.0, double(curlX_.size() - 1) - 1e-9);
  const int i = int(g);
  const double t = g - i;
  const double x = curlX_[std::size_t(i)] + t * (curlX_[std::size_t(i) + 1] - curlX_[std::size_t(i)]);
  const double z = curlZ_[std::size_t(i)] + t * (curlZ_[std::size_t(i) + 1] - curlZ_[std::size_t(i)]);
  const Vector2d p = q + (x - s) * curlAxis_;
  return {p.x(), p.y(), z};
}

double DamageModel::height(const Vector2d& u, const Vector2d& flat) const {
  if (options_.preset == Preset::Shrunk) {
    return 1.2 * fbm(hashWords(seed_, 61), u.x(), u.y(), 120, 2) + 4 * std::pow(burn(flat), 2);
  }
  double h = 4 * fbm(hashWords(seed_, 62), u.x(), u.y(), 110, 3) + 11 * std::pow(burn(flat), 2);
  for (const Bump& b : bumps_) h += b.amplitude * std::exp(-(u - b.centre).squaredNorm() / (b.radius * b.radius));
  if (hasCrater_) {
    const double r = (u - crater_.centre).norm(), R = crater_.radius;
    h += crater_.amplitude * (std::exp(-std::pow((r - R) / (0.35 * R), 2)) - 0.8 * std::exp(-std::pow(r / (0.6 * R), 2)));
  }
  for (const Crease& c : creases_) {
    const Vector2d d = u - c.point;
    const double across = d.dot(Vector2d(-c.direction.y(), c.direction.x())), along = d.dot(c.direction);
    h += c.amplitude * std::exp(-std::abs(across) / c.width) * (1 - smoothstep(0.6 * c.halfLength, c.halfLength, std::abs(along)));
  }
  return h * heightScale_;
}

Vector3d DamageModel::deform(const Vector2d& flat) const {
  const Vector2d q(flat.x() - 0.5 * options_.pageWidthMm, 0.5 * options_.pageHeightMm - flat.y());
  switch (options_.preset) {
    case Preset::Flat: return {q.x(), q.y(), lift_};
    case Preset::Curled: { Vector3d p = curl(q); p.z() += lift_; return p; }
    case Preset::Shrunk: { const Vector2d u = shrink(flat); return {u.x(), u.y(), height(u, flat) + lift_}; }
    case Preset::Crumpled: break;
  }
  const Vector2d u = shrink(flat);
  double h = height(u, flat);
  if (!fold_.active) return {u.x(), u.y(), h + lift_};
  const double d = (u - fold_.point).dot(fold_.normal);
  if (d <= 0) {
    // Flatten the shape near the fold so the flap never cuts through the sheet under it.
    h *= smoothstep(0, 45, -d);
    return {u.x(), u.y(), h + lift_};
  }
  // Isometric bend: a cylinder of radius r for arc length r·angle, then a straight flap.
  const double r = fold_.radiusMm, arc = r * fold_.angleRad;
  const Vector2d base = u - d * fold_.normal;
  double across, up;
  if (d < arc) {
    const double phi = d / r;
    across = r * std::sin(phi);
    up = r * (1 - std::cos(phi));
  } else {
    const double rest = d - arc;
    across = r * std::sin(fold_.angleRad) + rest * std::cos(fold_.angleRad);
    up = r * (1 - std::cos(fold_.angleRad)) + rest * std::sin(fold_.angleRad);
  }
  const Vector2d xy = base + across * fold_.normal;
  return {xy.x(), xy.y(), up + lift_};
}

}  // namespace recto::synth
