#pragma once
/// Restoration constraints: what the writing says about the undamaged page, each tied to
/// points on the surface (param::SurfacePoint: a face and barycentric weights), so they
/// survive re-solving and remeshing-free edits. A ConstraintSet is what the solver consumes
/// and what constraints.json stores (see constraint_io.h for the file format).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "recto/param/flat_constraints.h"

namespace recto::restore {

using param::SurfacePoint;

/// Who made a constraint: the automatic detectors or a person (user constraints win where
/// they disagree, and are never replaced by a re-detection).
enum class Origin { Automatic, User };

/// A text baseline: points along one written line. In the restored page they share v.
struct TextLine {
  std::string id;
  std::vector<SurfacePoint> points;  ///< in reading order, at least two
  Origin origin = Origin::Automatic;
};

/// A margin or another line that was vertical on the page. In the restored page the points
/// share u.
struct Vertical {
  std::string id;
  std::vector<SurfacePoint> points;  ///< at least two
  Origin origin = Origin::User;
};

/// A local measurement of how much the parchment shrank at one point, along and across the
/// text: α = surface length / page length along the text, β the same across it.
///  - Letter: a letter-template detection. `along`, `across` are its horizontal and vertical
///    scale relative to the template (α, β up to one factor common to the whole set), and
///    `xHeightMm` the x-height it implies on the surface.
///  - LinePitch: the distance to the neighbouring baselines against the book's line pitch;
///    only `across` is set.
///  - Ellipse: a user ellipse whose axes lie along and across the text; only the ratio
///    along/across is used (its isotropic part comes from the other samples).
///  - Slant: the lean of the stems on the surface (slant.h): they run along d⊥ + lean · d,
///    d the text direction and d⊥ the page's up there. Only `lean` is set; what of it is
///    shear is decided against ConstraintSet::handLean.
struct ScaleSample {
  enum class Kind { Letter, LinePitch, Ellipse, Slant };
  std::string id;
  Kind kind = Kind::Letter;
  SurfacePoint at;
  double along = std::numeric_limits<double>::quiet_NaN();   ///< α (relative), NaN if not measured
  double across = std::numeric_limits<double>::quiet_NaN();  ///< β (relative), NaN if not measured
  double xHeightMm = std::numeric_limits<double>::quiet_NaN();  ///< Letter: x-height on the surface, mm
  double lean = std::numeric_limits<double>::quiet_NaN();       ///< Slant: tan of the stems' lean on the surface
  double weight = 1.0;  ///< confidence in (0, 1], e.g. the detection's NCC
  Origin origin = Origin::Automatic;
};

/// Every constraint of one restoration of a side, with the revision it was saved as.
struct ConstraintSet {
  int revision = 0;
  std::vector<TextLine> lines;
  std::vector<Vertical> verticals;
  std::vector<ScaleSample> scales;
  /// The book's nominal x-height in mm, to which the restored page is scaled; NaN = the
  /// median of the Letter samples' xHeightMm.
  double nominalXHeightMm = std::numeric_limits<double>::quiet_NaN();
  /// The lean of the book's hand on the undamaged page (tan of the stems' angle from the
  /// baseline's normal, forward positive); a Slant sample's lean beyond it is shear. NaN = the
  /// median of the Slant samples' leans (the sheet as a whole not sheared).
  double handLean = std::numeric_limits<double>::quiet_NaN();
  /// Whether the sheet outline is used as a weak constraint (keeps the border's shape).
  bool useBorder = false;
};

}  // namespace recto::restore
