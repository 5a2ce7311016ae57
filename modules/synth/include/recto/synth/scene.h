#pragma once
/// The photographic set-up around the sheet: a black velvet table (z = 0), a 24-patch colour
/// checker at real size beside the sheet, an optional ring of ball bearings and three large
/// diffuse area lights overhead. World millimetres as in damage.h.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"

namespace recto::synth {

/// Options of makeScene.
struct SceneOptions {
  /// Place the colour checker beside the sheet (default on).
  bool colourChecker = true;
  /// Checker geometry, mm: square patches of this size on this pitch, with a black border
  /// (defaults: a ColorChecker Classic Mini-sized card, 6 × 4 patches, 16 mm on an 18 mm pitch).
  double checkerPatchMm = 16.0;
  double checkerPitchMm = 18.0;
  double checkerBorderMm = 6.0;
  /// A ring of steel ball bearings round the sheet (default on, 8 of 6.35 mm = 1/4 inch).
  bool ballBearings = true;
  int bearingCount = 8;
  double bearingDiameterMm = 6.35;
  /// Three square area lights of this side, this high above the table (mm).
  double lightSizeMm = 700.0;
  double lightHeightMm = 1200.0;
  [[nodiscard]] Status Check() const;
};

/// A 6 × 4 colour checker lying on the table, printed side up. Patches are numbered row-major
/// as printed (0 = dark skin … 5 = bluish green in the top row, 18–23 the grey row at the bottom).
struct ColourChecker {
  bool present = false;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< top-left corner of the card (world, mm)
  Eigen::Vector3d axisX = Eigen::Vector3d::UnitX();  ///< unit, along a row (left to right)
  Eigen::Vector3d axisY = -Eigen::Vector3d::UnitY(); ///< unit, down the columns (top to bottom)
  double patchMm = 16, pitchMm = 18, borderMm = 6;
  static constexpr int kColumns = 6, kRows = 4;
  [[nodiscard]] double widthMm() const { return 2 * borderMm + (kColumns - 1) * pitchMm + patchMm; }
  [[nodiscard]] double heightMm() const { return 2 * borderMm + (kRows - 1) * pitchMm + patchMm; }
  /// World centre of patch index i (row-major, 0–23).
  [[nodiscard]] Eigen::Vector3d patchCentre(int i) const;
  /// The standard sRGB (D50-adapted, 8-bit) values of the 24 patches, row-major.
  static const std::array<std::array<std::uint8_t, 3>, 24>& patchSrgb();
};

/// A rectangular diffuse emitter: centre ± halfU ± halfV, emitting towards `normal`.
struct AreaLight {
  Eigen::Vector3d centre, halfU, halfV, normal;
  double radiance = 1.0;
};

/// Everything besides the sheet that the renderer draws.
struct Scene {
  ColourChecker checker;
  std::vector<Eigen::Vector4d> bearings;  ///< centre x, y, z and radius, mm
  std::vector<AreaLight> lights;
  double velvetAlbedo = 0.006;
  Eigen::AlignedBox3d sheetBounds;  ///< of the sheet mesh
  Eigen::AlignedBox3d bounds;       ///< of sheet, checker and bearings
};

/// Lays out the set-up around `sheet` (world mm).
Scene makeScene(const SceneOptions& options, const mesh::TriangleMesh& sheet, std::uint64_t seed);

}  // namespace recto::synth
