#include "recto/synth/scene.h"

#include <cmath>

#include "random.h"

namespace recto::synth {

using Eigen::Vector3d;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Status SceneOptions::Check() const {
  if (!(checkerPatchMm > 1 && checkerPitchMm >= checkerPatchMm && checkerBorderMm >= 0)) {
    return Error{ErrorCode::BadInput, "colour checker patches must be > 1 mm and no larger than their pitch"};
  }
  if (bearingCount < 0 || bearingCount > 64) return Error{ErrorCode::BadInput, "ball bearings must number 0–64"};
  if (!(bearingDiameterMm > 0.5 && bearingDiameterMm < 50)) return Error{ErrorCode::BadInput, "ball bearing diameter must be 0.5–50 mm"};
  if (!(lightSizeMm > 10 && lightHeightMm > 200)) return Error{ErrorCode::BadInput, "lights must be > 10 mm wide and > 200 mm high"};
  return {};
}

Vector3d ColourChecker::patchCentre(int i) const {
  const int row = i / kColumns, col = i % kColumns;
  return origin + axisX * (borderMm + col * pitchMm + 0.5 * patchMm) + axisY * (borderMm + row * pitchMm + 0.5 * patchMm);
}

const std::array<std::array<std::uint8_t, 3>, 24>& ColourChecker::patchSrgb() {
  static const std::array<std::array<std::uint8_t, 3>, 24> values = {{
      {115, 82, 68},  {194, 150, 130}, {98, 122, 157},  {87, 108, 67},   {133, 128, 177}, {103, 189, 170},
      {214, 126, 44}, {80, 91, 166},   {193, 90, 99},   {94, 60, 108},   {157, 188, 64},  {224, 163, 46},
      {56, 61, 150},  {70, 148, 73},   {175, 54, 60},   {231, 199, 31},  {187, 86, 149},  {8, 133, 161},
      {243, 243, 242}, {200, 200, 200}, {160, 160, 160}, {122, 122, 121}, {85, 85, 85},   {52, 52, 52},
  }};
  return values;
}

Scene makeScene(const SceneOptions& options, const mesh::TriangleMesh& sheet, std::uint64_t seed) {
  RECTO_CHECK(options.Check().isOk(), "invalid SceneOptions");
  RECTO_CHECK(sheet.V.rows() > 0, "empty sheet");
  detail::Rng rng(detail::hashWords(seed, 0x5CE7E));
  Scene scene;
  for (Eigen::Index v = 0; v < sheet.V.rows(); ++v) scene.sheetBounds.extend(sheet.V.row(v).transpose());
  scene.bounds = scene.sheetBounds;
  const Eigen::AlignedBox3d& sb = scene.sheetBounds;

  ColourChecker& ck = scene.checker;
  if (options.colourChecker) {
    ck.present = true;
    ck.patchMm = options.checkerPatchMm;
    ck.pitchMm = options.checkerPitchMm;
    ck.borderMm = options.checkerBorderMm;
    const double a = rng.uniform(-0.08, 0.08);
    const Vector3d centre(sb.max().x() + 30 + 0.5 * ck.heightMm(), sb.center().y() + rng.uniform(-0.25, 0.25) * sb.sizes().y(), 0.8);
    // Stand the card on its long side next to the sheet: rows run down the table.
    ck.axisX = Vector3d(std::sin(a), -std::cos(a), 0);
    ck.axisY = Vector3d(-std::cos(a), -std::sin(a), 0);
    ck.origin = centre - 0.5 * ck.widthMm() * ck.axisX - 0.5 * ck.heightMm() * ck.axisY;
    ck.origin.z() = 0.8;
    for (double u : {0.0, 1.0}) {
      for (double v : {0.0, 1.0}) scene.bounds.extend(ck.origin + u * ck.widthMm() * ck.axisX + v * ck.heightMm() * ck.axisY);
    }
  }
  if (options.ballBearings) {
    const double r = 0.5 * options.bearingDiameterMm;
    const double ax = 0.5 * sb.sizes().x() + 22, ay = 0.5 * sb.sizes().y() + 22;
    for (int k = 0; k < options.bearingCount; ++k) {
      const double angle = 2 * kPi * (k + rng.uniform(-0.15, 0.15)) / options.bearingCount;
      const Vector3d c(sb.center().x() + ax * std::cos(angle), sb.center().y() + ay * std::sin(angle), r);
      if (ck.present) {
        const Vector3d d = c - ck.origin;
        const double u = d.dot(ck.axisX), v = d.dot(ck.axisY);
        if (u > -12 && u < ck.widthMm() + 12 && v > -12 && v < ck.heightMm() + 12) continue;
      }
      scene.bearings.emplace_back(c.x(), c.y(), c.z(), r);
      scene.bounds.extend(c + Vector3d::Constant(r));
      scene.bounds.extend(c - Vector3d::Constant(r));
    }
  }
  const Vector3d target(scene.bounds.center().x(), scene.bounds.center().y(), 0);
  const double base = rng.uniform(0, 2 * kPi);
  const double radiance[3] = {1.15, 1.0, 0.8};
  for (int k = 0; k < 3; ++k) {
    const double az = base + 2 * kPi * k / 3 + rng.uniform(-0.2, 0.2);
    AreaLight light;
    light.centre = target + Vector3d(750 * std::cos(az), 750 * std::sin(az), options.lightHeightMm);
    light.normal = (target - light.centre).normalized();
    const Vector3d u = light.normal.cross(Vector3d::UnitZ()).normalized();
    const Vector3d v = light.normal.cross(u).normalized();
    light.halfU = 0.5 * options.lightSizeMm * u;
    light.halfV = 0.5 * options.lightSizeMm * v;
    light.radiance = radiance[k];
    scene.lights.push_back(light);
  }
  return scene;
}

}  // namespace recto::synth
