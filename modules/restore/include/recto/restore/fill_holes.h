#pragma once
/// Closing a sheet's holes for the restoration's solves. The field and the inversion need a
/// disc; a hole (a tear, a gap in the reconstruction) is closed by faces between its own
/// boundary vertices, so the vertices stay those of the input and the fill faces can be
/// dropped from the result.
#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::restore {

/// Closes every boundary loop of (V, F) except the longest. A loop that is simple on its
/// best-fitting plane is closed by ear clipping there; one whose outline folds over itself on
/// every plane (a hole across a fold) by the triangulation of its 3D outline that bends least
/// against the faces around it and between its own (then has the least area; Liepa 2003).
/// The result has V unchanged and F followed by the new faces, oriented like F; no new face
/// repeats an edge the mesh has. `holes` receives the number of loops closed. BadInput when a
/// loop cannot be closed at all (every way needs a degenerate triangle or an existing edge).
Result<Eigen::MatrixX3i> fillHoles(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, int* holes = nullptr);

}  // namespace recto::restore
