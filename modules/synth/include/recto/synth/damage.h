#pragma once
/// The damage a folio suffered, as an explicit map from the flat page to the sheet lying on
/// the table: a burn field (scorch, ragged edges, holes), a smooth non-conformal shrink field,
/// and a 3D shape (height field, creases, a crater-like cockle and an overhanging fold).
///
/// Frames and units (used by every synth file):
///  - flat page: millimetres, origin at the top-left corner of the page, x to the right,
///    y downwards (the orientation of page.png); the page is [0, W] × [0, H].
///  - world (the sheet's metric frame, also COLMAP's frame in truth/): millimetres, table plane
///    z = 0, z up, the intact page centred on the origin with its top edge towards +y, so a
///    camera looking down reads the text upright.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::synth {

/// What kind of damage a synthetic folio gets.
enum class Preset {
  Flat,      ///< no damage: an intact page lying flat
  Curled,    ///< smooth bending only (developable, isometric to the page)
  Shrunk,    ///< burnt edges, holes, a non-conformal shrink field; nearly flat
  Crumpled,  ///< shrink field plus height field, creases, a cockle crater and an overhanging fold
};

/// "flat", "curled", "shrunk", "crumpled".
const char* presetName(Preset preset);
/// The preset of that name, or nullopt.
std::optional<Preset> parsePreset(std::string_view name);

/// Options of the damage model.
struct DamageOptions {
  /// Which damage to apply (default crumpled).
  Preset preset = Preset::Crumpled;
  /// Page size in millimetres (default 300 × 390, a Great Parchment Book-like folio).
  double pageWidthMm = 300.0;
  double pageHeightMm = 390.0;
  /// Smallest local scale factor of the shrink field, reached at the burnt edges (0.2–1).
  double minShrink = 0.45;
  /// Interior holes in the shrunk and crumpled presets.
  int holes = 2;
  /// Fold of the crumpled preset: how far the flap turns over (degrees, > 90 overhangs) and
  /// the radius of the bend (mm).
  double foldAngleDeg = 150.0;
  double foldRadiusMm = 4.0;
  [[nodiscard]] Status Check() const;
};

/// The overhanging fold, in the world's table plane (before lifting): points whose shrunk
/// position has signed distance d > 0 to the line are turned over about it.
struct Fold {
  bool active = false;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   ///< a point on the fold line (world x, y)
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX(); ///< unit, pointing into the flap
  double radiusMm = 4.0;
  double angleRad = 0.0;
};

/// The damage of one folio, fixed by (options, seed). Thread-safe to query.
class DamageModel {
 public:
  DamageModel(const DamageOptions& options, std::uint64_t seed);

  [[nodiscard]] const DamageOptions& options() const { return options_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }

  /// 0 for intact parchment, rising to 1 at a burnt edge (drives scorch, shrink and curl).
  [[nodiscard]] double burn(const Eigen::Vector2d& flatMm) const;
  /// Whether parchment exists at this flat position (false in holes, notches, outside the page).
  [[nodiscard]] bool hasMaterial(const Eigen::Vector2d& flatMm) const;
  /// The shrunk position in the table plane (world x, y in mm), before any 3D shape.
  [[nodiscard]] Eigen::Vector2d shrink(const Eigen::Vector2d& flatMm) const;
  /// The damaged sheet: world position (mm) of the material at this flat position.
  [[nodiscard]] Eigen::Vector3d deform(const Eigen::Vector2d& flatMm) const;
  /// The fold (inactive unless crumpled).
  [[nodiscard]] const Fold& fold() const { return fold_; }

 private:
  struct Edge { int side; double depth; std::uint64_t noiseSeed; };
  struct Hole { Eigen::Vector2d centre; double radius; };
  struct Notch { Eigen::Vector2d centre; double radius; };
  struct Warp { Eigen::Vector2d axis; double strength; std::uint64_t noiseSeed; };
  struct Bump { Eigen::Vector2d centre; double radius, amplitude; };
  struct Crease { Eigen::Vector2d point, direction; double width, amplitude, halfLength; };

  double burnExact(const Eigen::Vector2d& flat) const;
  double materialExact(const Eigen::Vector2d& flat) const;  // > 0 where material exists
  double gridSample(const std::vector<float>& grid, const Eigen::Vector2d& flat) const;
  double warpScale(const Warp& warp, const Eigen::Vector2d& p) const;
  double height(const Eigen::Vector2d& u, const Eigen::Vector2d& flat) const;
  Eigen::Vector3d curl(const Eigen::Vector2d& q) const;

  DamageOptions options_;
  std::uint64_t seed_;
  std::vector<Edge> edges_;
  std::vector<Hole> holes_;
  std::vector<Notch> notches_;
  std::vector<Warp> warps_;
  std::vector<Bump> bumps_;
  std::vector<Crease> creases_;
  Bump crater_{};
  bool hasCrater_ = false;
  double mildShrink_ = 0.0;
  double heightScale_ = 0.0;
  Fold fold_;
  // Curl (curled preset): a developable bend across direction curlAxis_, tabulated.
  Eigen::Vector2d curlAxis_ = Eigen::Vector2d::UnitX();
  double curlStep_ = 0.25, curlOrigin_ = 0.0;
  std::vector<double> curlX_, curlZ_;
  // Burn and material sampled on a 0.5 mm grid so page, mesh and renderer agree and stay fast.
  double gridStep_ = 0.5;
  int gridW_ = 0, gridH_ = 0;
  std::vector<float> burnGrid_, materialGrid_;
  double lift_ = 0.0;
};

}  // namespace recto::synth
