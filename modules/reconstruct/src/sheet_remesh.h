#pragma once
// Private: CGAL's isotropic remeshing behind an Eigen interface, so that only one source file
// of recto_reconstruct compiles CGAL's headers.
#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::reconstruct::detail {

// Remeshes V (#V×3), F (#F×3, manifold, consistently oriented) in place towards edges of
// `targetEdgeLength`; boundary edges are split and collapsed but their vertices stay on the
// boundary polylines. BadInput when CGAL cannot build a halfedge mesh from F.
Status remeshIsotropic(Eigen::MatrixX3d& V, Eigen::MatrixX3i& F, double targetEdgeLength, int iterations);

}  // namespace recto::reconstruct::detail
