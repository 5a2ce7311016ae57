#pragma once
/// Sub-meshes within a surface radius of a point: the patch that local flattening (DESIGN.md,
/// "Local flattening") hands to LSCM.
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"
#include "recto/param/flat_constraints.h"

namespace recto::param {

/// A patch cut out of a mesh.
struct Patch {
  Eigen::MatrixX3d V;        ///< #Vp×3 positions (copied, same unit as the mesh)
  Eigen::MatrixX3i F;        ///< #Fp×3 faces over the patch's vertices
  std::vector<int> vertices; ///< patch vertex → mesh vertex
  std::vector<int> faces;    ///< patch face → mesh face
  int centreFace = -1;       ///< the patch face holding the centre point
};

/// Options of PatchExtractor::extract.
struct PatchOptions {
  /// Surface radius around the centre, in the mesh's unit; faces whose three corners lie
  /// within it are taken (distance along mesh edges by Dijkstra, an upper bound of the
  /// geodesic distance, exact along straight edge paths).
  double radius = 10.0;
  [[nodiscard]] Status Check() const;
};

/// Precomputes vertex–face adjacency of one mesh once, so each extraction touches only the
/// patch (a 3k-triangle patch of a 50k mesh in well under a millisecond).
class PatchExtractor {
 public:
  /// V #V×3, F #F×3; both are referenced, not copied, and must outlive the extractor.
  PatchExtractor(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

  /// The edge-connected set of faces within options.radius of `centre` that contains the
  /// centre's face. BadInput for a centre face out of range or a non-positive radius.
  [[nodiscard]] Result<Patch> extract(const SurfacePoint& centre, const PatchOptions& options) const;

 private:
  const Eigen::MatrixX3d& V_;
  const Eigen::MatrixX3i& F_;
  std::vector<int> vertexFaceStart_, vertexFaces_;  // CSR vertex → incident faces
};

}  // namespace recto::param
