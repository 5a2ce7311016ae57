#pragma once
/// The global restoration of one folio side: from a ConstraintSet, the Jacobian field
/// (jacobian_field.h) and its locally injective inversion (param/injective.h), giving flat
/// page positions in millimetres without a single folded triangle.
///
/// Built for an editor: construct a Restorer once per mesh (it fills the holes, caches the
/// frames, the harmonic and direction-field analyses and the injective solver's symbolic
/// factorization), then edit (addLine, moveLine, …) and solve() again; each solve starts from
/// the previous solution and recomputes only what the edit touched (an added line re-solves γ
/// and the inversion; α and β stay).
///
/// Holes: the injective solver needs a disc, so every boundary loop but the longest is closed
/// by an ear-clipping triangulation (on its best-fitting plane) before solving; those faces
/// receive the interpolated field like any other (the page went on where the parchment is
/// missing) and are dropped from the result, which has the input's vertices.
///
/// Orientation of the result: u to the right along the text, v UP (faces counter-clockwise in
/// (u, v), as param's flatteners give them); the page frame of a raster (v down) is (u, −v).
/// The map is translated so that min u = min v = 0 and scaled so the median restored
/// x-height of the Letter samples equals the reference x-height (jacobian_field.h's h0).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/param/injective.h"
#include "recto/restore/constraints.h"
#include "recto/restore/jacobian_field.h"

namespace recto::restore {

/// Options of Restorer.
struct RestoreOptions {
  JacobianFieldOptions field;        ///< λ of the harmonic weights
  /// Barrier and Newton settings of the inversion; nested dissection, as the restorer is
  /// re-solved on every edit.
  param::InjectiveOptions injective{.ordering = param::FactorOrdering::NestedDissection};
  /// An editor's options: γ harmonic (field.directionContinuationMm = 0), whose face system
  /// refactorizes about seven times faster than the carried-on one (50k triangles: 60–85 ms
  /// against 600 ms per added line, bench/restore), at the margins' accuracy of before
  /// (bench_restore_eval: 1.28–1.55 % of the page width against 1.11–1.32 %). A final solve
  /// with the defaults gives the batch result.
  static RestoreOptions forEditing();
  [[nodiscard]] Status Check() const;
};

/// What one solve did.
struct RestoreReport {
  int lines = 0, verticals = 0;
  int letterSamples = 0, linePitchSamples = 0, ellipseSamples = 0, slantSamples = 0;
  int filledHoles = 0;              ///< holes closed for the solve
  int fillFaces = 0;                ///< faces added to close them
  double energy = 0;                ///< Σ_t A_t ‖J_t − T_t‖²_F of the solution before scaling (mm²)
  double linearEnergy = 0;          ///< the same of the linear (fold-permitting) solution
  int linearFlipped = 0;            ///< triangles the linear solution would fold
  double minDeterminant = 0;        ///< min det J_t over the input's faces, after scaling
  int flipped = 0;                  ///< folded input faces in the result (0 unless an error)
  double constraintResidual = 0;    ///< max violation of the hard line / vertical constraints (mm)
  double referenceXHeightMm = 0;    ///< h0 the page is scaled to (NaN without one)
  double restoredXHeightMm = 0;     ///< median restored x-height of the Letter samples after scaling (NaN without)
  double scale = 1;                 ///< uniform factor applied after the inversion
  bool warmStart = false;           ///< the result came from the previous solution (not a cold solve)
  int iterations = 0, substeps = 0; ///< Newton iterations and constraint sub-steps
  double fieldSeconds = 0;          ///< γ, α, β (only what the edits touched)
  /// The injective solve after the field: the rest of its constrained factorization, which
  /// runs beside the field's, and the solve itself.
  double inversionSeconds = 0;
  double totalSeconds = 0;
};

/// A restored flat map of the input mesh.
struct Restoration {
  Eigen::MatrixX2d uv;  ///< #V×2 page position in mm (u right, v up)
  RestoreReport report;
};

/// The restoration engine of one mesh (see the file comment).
class Restorer {
 public:
  /// V #V×3 (mm), F #F×3: one connected, manifold, oriented piece with holes allowed.
  /// BadInput for anything the solvers reject (with their reason).
  static Result<Restorer> create(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const RestoreOptions& options = {});
  ~Restorer();
  Restorer(Restorer&&) noexcept;
  Restorer& operator=(Restorer&&) noexcept;

  /// Replaces every constraint (validated against the mesh: BadInput naming the entry).
  Status setConstraints(const ConstraintSet& set);
  /// Adds a text line (BadInput for a duplicate id or invalid points).
  Status addLine(const TextLine& line);
  /// Replaces the points of line `id` (NotFound when there is none).
  Status moveLine(const std::string& id, const std::vector<SurfacePoint>& points);
  Status removeLine(const std::string& id);
  Status addVertical(const Vertical& vertical);
  Status removeVertical(const std::string& id);
  Status addScale(const ScaleSample& sample);
  Status removeScale(const std::string& id);
  /// The nominal x-height (NaN: median of the Letter samples).
  Status setNominalXHeight(double mm);
  [[nodiscard]] const ConstraintSet& constraints() const;

  /// Solves for the current constraints, warm-starting from the last solution (falling back
  /// to a cold start if the warm one fails). BadInput when the constraints cannot be met
  /// without folding (the message says why), Cancelled when stopped.
  Result<Restoration> solve(const JobContext& context = JobContext::none());
  /// Forgets the last solution, so the next solve starts cold (for comparisons).
  void forgetSolution();
  /// The field of the last solve (#F of the hole-filled mesh; the input's faces come first).
  [[nodiscard]] const JacobianField& field() const;

 private:
  struct Impl;
  explicit Restorer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace recto::restore
