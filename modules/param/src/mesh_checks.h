#pragma once
// Input checks shared by the solvers: data problems become BadInput with a reason.
#include <Eigen/Core>

#include "recto/core/result.h"

namespace recto::param::detail {

enum class TopologyRequirement {
  Disc,                 // one component, manifold, one boundary loop, genus 0
  ConnectedWithBoundary, // one component, manifold, at least one boundary loop
  ManifoldEdges          // any number of pieces and boundaries; no edge with more than two faces
};

/// Finite positions, indices in range, no repeated corner, no zero-area face (relative to the
/// bounding box), then the topology requirement.
Status validateForParam(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, TopologyRequirement requirement);

}  // namespace recto::param::detail
