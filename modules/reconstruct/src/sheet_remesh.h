#pragma once
// Private: CGAL's isotropic remeshing and hole fairing behind an Eigen interface, so that only
// one source file of recto_reconstruct compiles CGAL's headers.
#include <vector>

#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::reconstruct::detail {

// Remeshes V (#V×3), F (#F×3, manifold, consistently oriented) in place towards edges of
// `targetEdgeLength`; boundary edges are split and collapsed but their vertices stay on the
// boundary polylines. BadInput when CGAL cannot build a halfedge mesh from F.
Status remeshIsotropic(Eigen::MatrixX3d& V, Eigen::MatrixX3i& F, double targetEdgeLength, int iterations);

// Closes each hole of V, F (manifold, consistently oriented) that `loops` names by its boundary
// vertices: CGAL triangulates it, refines the patch to the density around it and fairs it (the
// new vertices minimise a discrete bending energy, so the patch continues the surface
// smoothly; Liepa 2003). New vertices are appended to V, new faces to F, hole after hole;
// facesAdded[i] is hole i's count (0 where CGAL could not close it). Existing rows keep their
// indices.
Status fillHolesFaired(Eigen::MatrixX3d& V, Eigen::MatrixX3i& F, const std::vector<std::vector<int>>& loops,
                       std::vector<Eigen::Index>& facesAdded);

}  // namespace recto::reconstruct::detail
