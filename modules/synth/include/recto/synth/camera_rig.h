#pragma once
/// Where the photographer stands: a ring of overview views that see the whole sheet and the
/// colour checker, then close-ups that cover the surface, including views into the fold, each
/// with jitter of position, orientation, zoom and focus distance, as with a hand-held DSLR.
#include <cstdint>
#include <vector>

#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/synth/camera.h"
#include "recto/synth/damage.h"
#include "recto/synth/scene.h"

namespace recto::synth {

/// Options of makeCameraRig.
struct RigOptions {
  /// Number of photographs (default 24): 8–10 overviews from 24 images on, fewer below; two
  /// views into the fold when the sheet has one; close-ups for the rest.
  int images = 24;
  /// Image width in pixels (default 1600); height = width · 2 / 3 (a 36 × 24 mm sensor).
  int width = 1600;
  /// Sensor width in mm (full frame) and the zoom range of the lens.
  double sensorWidthMm = 36.0;
  double minFocalMm = 24.0;
  double maxFocalMm = 105.0;
  /// Largest |k1| of the radial distortion at the wide end (mild barrel/pincushion).
  double maxDistortion = 0.04;
  /// Hand-held jitter: position (mm) and orientation (degrees).
  double positionJitterMm = 12.0;
  double angleJitterDeg = 2.5;
  /// Exposure variation (standard deviation in stops) and the fraction of slightly blurred images.
  double exposureJitterStops = 0.12;
  double blurredFraction = 0.1;
  [[nodiscard]] Status Check() const;
};

/// The cameras, ids 1…N, names IMG_0001.jpg…; overviews first.
std::vector<Camera> makeCameraRig(const RigOptions& options, const mesh::TriangleMesh& sheet, const Fold& fold,
                                  const Scene& scene, std::uint64_t seed);

/// A camera at `centre` looking at `target`, its image up as close to `up` as possible, rolled
/// by `rollRad` about the viewing axis. Intrinsics are left untouched.
void lookAt(Camera& camera, const Eigen::Vector3d& centre, const Eigen::Vector3d& target,
            const Eigen::Vector3d& up, double rollRad = 0.0);

}  // namespace recto::synth
