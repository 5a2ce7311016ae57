#pragma once
/// The restoration's per-face Jacobian field J_f (page → surface, in each face's frame of
/// triangle_frames.h): J_f = R(γ) [α, β·s; 0, β], R(γ) = [d d⊥] with d = (cos γ, sin γ) the
/// text direction and d⊥ its 90° counter-clockwise rotation (the page's "up"), and s the
/// shear: the page's vertical lands on the surface along d⊥ + s·d. DESIGN.md writes the
/// matrix by rows (its transpose convention). The Poisson / injective inversion gets
/// T_t = J_f⁻¹ = [1/α, −s/α; 0, 1/β] R(γ)ᵀ, so the flat map has text along +u and lines
/// stacked along +v (v up, faces counter-clockwise in (u, v)).
///
/// γ: the smoothest direction field (direction_field.h, symmetry 1) through the tangents of
/// the text lines at their points, and of the verticals rotated by −90° (a vertical runs
/// top → bottom; with text lines present each vertical is oriented to agree with them).
///
/// α, β: harmonic interpolation (harmonic.h, weights ((n_i·n_j + 1)/2)^λ) of two fields
/// in logarithms — log β and log(α/β) — each fixed at the mesh vertex nearest to its samples
/// (several samples on one vertex: their weighted mean). How the samples combine:
///  - the reference x-height h0 = ConstraintSet::nominalXHeightMm, or the median of the
///    Letter samples' xHeightMm when that is NaN;
///  - Letter with xHeightMm: β = xHeightMm / h0 (absolute);
///  - Letter with only `across` (relative to its template): β = k · across, with the common
///    factor k = median of (xHeightMm / h0) / across over letters that have both, else
///    median(LinePitch across) / median(Letter across), else 1;
///  - LinePitch: β = across (the book's pitch is in page mm, so this is absolute);
///  - Letter with `along` and `across`, and Ellipse: α/β = along / across; the letters'
///    ratios (relative to the template's unknown aspect) shifted in log so their median is
///    the ellipses' median, or 1 without ellipses;
///  - no β samples: β = 1; no ratio samples: α = β.
///
/// s: the Slant samples' leans L, interpolated the same way (one more harmonic field), less
/// what the hand's own lean h (ConstraintSet::handLean, or the samples' median) becomes on
/// the surface: a stem page-vertical + h·page-along lands along β(d⊥ + s·d) + hα·d, so
/// s = L − h·α/β. No Slant samples: s = 0.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/restore/constraints.h"

namespace recto::restore {

/// Options of JacobianFieldSolver.
struct JacobianFieldOptions {
  double lambda = 4.0;  ///< exponent of the harmonic weights ((n_i·n_j + 1)/2)^λ
  /// How far beyond the lines and verticals γ keeps turning as it turned at them, mm
  /// (DirectionFieldOptions::continuationLength; default 15, about two line pitches). The
  /// margins have no text: a γ that levels off there (0, the harmonic field) leaves their
  /// horizontals bent by the damage the text block's edge shows. Measured on four synthetic
  /// folios (bench/restore/README.md): 15 mm took --auto from 1.28–1.55 % to 1.11–1.32 % of the
  /// page width.
  double directionContinuationMm = 15.0;
  [[nodiscard]] Status Check() const;
};

/// α, β, γ per face and the inversion targets they imply.
struct JacobianField {
  Eigen::MatrixX2d direction;  ///< #F×2 unit text direction (cos γ, sin γ) in each face's frame
  Eigen::VectorXd alpha;       ///< #F surface length / page length along the text
  Eigen::VectorXd beta;        ///< #F surface length / page length across the text
  Eigen::VectorXd shear;       ///< #F shear s (zero, or empty, without Slant samples)
  double handLean = 0;         ///< h, the hand's lean the shear is measured against
  double referenceXHeightMm = 0;  ///< h0 (NaN when no Letter sample and no nominal value)
  int betaVertices = 0;        ///< vertices the β field is fixed at
  int ratioVertices = 0;       ///< vertices the α/β field is fixed at
  int leanVertices = 0;        ///< vertices the lean field is fixed at
  /// T_t = J_f⁻¹(t) for poisson.h / injective.h (#F 2×2, flat mm per surface mm).
  [[nodiscard]] std::vector<Eigen::Matrix2d> targets() const;
};

/// Computes the field on one mesh, caching what edits do not change: frames, edges, the
/// harmonic weights and factorizations, and the direction field's analysis while the set of
/// constrained faces stays the same.
class JacobianFieldSolver {
 public:
  explicit JacobianFieldSolver(JacobianFieldOptions options = {});
  ~JacobianFieldSolver();
  JacobianFieldSolver(JacobianFieldSolver&&) noexcept;
  JacobianFieldSolver& operator=(JacobianFieldSolver&&) noexcept;

  /// V #V×3 (mm), F #F×3, one connected manifold piece. BadInput for bad options or input.
  Status analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
  /// γ only: #F×2 unit text directions in the faces' frames. BadInput without any line or
  /// vertical, or for points out of range.
  Result<Eigen::MatrixX2d> textDirections(const ConstraintSet& set, const JobContext& context = JobContext::none());
  /// α, β only (into `field`, with referenceXHeightMm and the vertex counts); needs
  /// `field.direction` only to be sized. BadInput for points out of range.
  Status scales(const ConstraintSet& set, JacobianField& field, const JobContext& context = JobContext::none());
  /// The whole field.
  Result<JacobianField> solve(const ConstraintSet& set, const JobContext& context = JobContext::none());
  /// Direction-field factorizations run so far, one per new set of constrained faces (tests
  /// check that unchanged faces reuse it).
  [[nodiscard]] int directionAnalyzeCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The surface position (#3, V's unit) of a surface point.
Eigen::Vector3d surfacePosition(const SurfacePoint& point, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

}  // namespace recto::restore
