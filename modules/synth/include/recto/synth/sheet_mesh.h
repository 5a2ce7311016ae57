#pragma once
/// The ground-truth triangle mesh of the damaged sheet: a jittered triangular lattice over the
/// flat page, cut by the holes and ragged edges, mapped through the damage, with vertices and
/// faces shuffled by the seed so that nothing in the indices reveals the page grid.
#include <cstdint>

#include <Eigen/Core>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/synth/damage.h"

namespace recto::synth {

/// Options of makeSheetMesh.
struct SheetMeshOptions {
  /// About how many triangles the sheet gets (default 50,000; holes remove a few).
  int targetTriangles = 50000;
  /// Random displacement of interior lattice vertices, as a fraction of the spacing (default 0.2).
  double jitter = 0.2;
  /// Threads for mapping vertices through the damage (0: all cores).
  int threads = 0;
  [[nodiscard]] Status Check() const;
};

/// Names of the per-vertex flat position (mm) and per-face Jacobian properties in the meshes.
inline constexpr const char* kFlatX = "flat_x";
inline constexpr const char* kFlatY = "flat_y";
/// Per-face true deformation Jacobian D = ∂(x, y, z)_world / ∂(flat_x, flat_y), a 3×2 matrix
/// stored as j_xu j_xv j_yu j_yv j_zu j_zv (u = flat_x, v = flat_y), and its singular values
/// stretch_max ≥ stretch_min (1, 1 for an isometry; unequal for a non-conformal map).
inline constexpr const char* kJacobianNames[6] = {"j_xu", "j_xv", "j_yu", "j_yv", "j_zu", "j_zv"};
inline constexpr const char* kStretchMax = "stretch_max";
inline constexpr const char* kStretchMin = "stretch_min";

/// Builds the sheet: V is #V×3 world millimetres, F #F×3 counter-clockwise seen from the front
/// (the written side), vertexScalars flat_x / flat_y (flat page mm), faceScalars as above.
/// The mesh is one connected manifold component: a disc apart from interior holes.
Result<mesh::TriangleMesh> makeSheetMesh(const DamageModel& damage, const SheetMeshOptions& options,
                                         std::uint64_t seed, const JobContext& context = JobContext::none());

/// The 3×2 Jacobian of the piecewise-linear deformation on face f, from the mesh's V, F and
/// flat_x / flat_y.
Eigen::Matrix<double, 3, 2> faceDeformationJacobian(const mesh::TriangleMesh& sheet, Eigen::Index f);

/// Fills the per-face Jacobian properties of `sheet` from its positions and flat coordinates.
void computeFaceJacobians(mesh::TriangleMesh& sheet);

}  // namespace recto::synth
