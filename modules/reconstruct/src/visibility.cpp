#include "recto/reconstruct/visibility.h"

#include <embree3/rtcore.h>

#include <limits>

#include "recto/mesh/triangle_mesh.h"

namespace recto::reconstruct {
namespace {

// Owns an Embree device and a committed scene of one triangle mesh.
class EmbreeScene {
 public:
  EmbreeScene(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) : device_(rtcNewDevice("threads=0")) {
    scene_ = rtcNewScene(device_);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), std::size_t(V.rows())));
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      for (int k = 0; k < 3; ++k) vertices[3 * v + k] = float(V(v, k));
    }
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), std::size_t(F.rows())));
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      for (int k = 0; k < 3; ++k) indices[3 * f + k] = unsigned(F(f, k));
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  [[nodiscard]] bool ok() const { return device_ != nullptr && rtcGetDeviceError(device_) == RTC_ERROR_NONE; }

  /// True when the segment from `origin` along unit `direction` up to `length` hits nothing.
  bool clear(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double tnear, double length) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = float(origin.x());
    ray.org_y = float(origin.y());
    ray.org_z = float(origin.z());
    ray.dir_x = float(direction.x());
    ray.dir_y = float(direction.y());
    ray.dir_z = float(direction.z());
    ray.tnear = float(tnear);
    ray.tfar = float(length);
    ray.mask = 0xFFFFFFFF;
    ray.flags = 0;
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar >= 0;  // Embree sets tfar to −∞ on a hit
  }

 private:
  RTCDevice device_;
  RTCScene scene_ = nullptr;
};

}  // namespace

Status VisibilityOptions::Check() const {
  if (!(rayOffset >= 0 && rayOffset < 0.1)) return Error{ErrorCode::BadInput, "VisibilityOptions.rayOffset must be in [0, 0.1)"};
  if (borderPixels < 0) return Error{ErrorCode::BadInput, "VisibilityOptions.borderPixels must not be negative"};
  return {};
}

Eigen::MatrixX3d normalsFacingCameras(const Eigen::MatrixX3d& V, const Eigen::MatrixX3d& N,
                                      const std::vector<Camera>& cameras) {
  Eigen::Index front = 0, back = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    bool anyFront = false, anyBack = false;
    for (const Camera& c : cameras) {
      const double side = N.row(v).dot(c.centre() - V.row(v).transpose());
      anyFront |= side > 0;
      anyBack |= side < 0;
    }
    front += anyFront;
    back += anyBack;
  }
  return back > front ? Eigen::MatrixX3d(-N) : N;
}

Result<Visibility> computeVisibility(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& N,
                                     const std::vector<Camera>& cameras, const VisibilityOptions& options,
                                     const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  if (N.rows() != V.rows()) return Error{ErrorCode::BadInput, "visibility needs one normal per vertex"};
  if (F.rows() == 0) return Error{ErrorCode::BadInput, "visibility needs a mesh with faces"};
  EmbreeScene scene(V, F);
  if (!scene.ok()) return Error{ErrorCode::Internal, "Embree could not build the ray-casting scene"};
  const double offset = options.rayOffset * mesh::boundingBoxDiagonal(V);

  Visibility result;
  result.visible.assign(cameras.size(), std::vector<bool>(std::size_t(V.rows()), false));
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "visibility cancelled"};
    context.progress(double(c) / double(cameras.size()), "visibility of " + cameras[c].imageName);
    const Camera& camera = cameras[c];
    const Eigen::Vector3d centre = camera.centre();
    std::vector<bool> raw(std::size_t(V.rows()), false);
#pragma omp parallel for schedule(dynamic, 1024)
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      const Eigen::Vector3d p = V.row(v);
      bool front = false;
      const Eigen::Vector2d px = camera.project(p, &front);
      const double b = options.borderPixels;
      if (!front || px.x() < b || px.y() < b || px.x() > camera.intrinsics.width - b || px.y() > camera.intrinsics.height - b) {
        continue;
      }
      const Eigen::Vector3d toCamera = centre - p;
      const double distance = toCamera.norm();
      const Eigen::Vector3d n = N.row(v);
      if (n.dot(toCamera) <= 0) continue;
      raw[std::size_t(v)] = scene.clear(p + offset * n, toCamera / distance, 0.0, distance - offset);
    }
    if (!options.erode) {
      result.visible[c] = raw;
      continue;
    }
    // A face is visible when its three vertices are; a vertex when all its faces are.
    std::vector<bool>& eroded = result.visible[c];
    std::vector<bool> blocked(std::size_t(V.rows()), false);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const bool faceVisible = raw[std::size_t(F(f, 0))] && raw[std::size_t(F(f, 1))] && raw[std::size_t(F(f, 2))];
      if (!faceVisible) {
        for (int k = 0; k < 3; ++k) blocked[std::size_t(F(f, k))] = true;
      }
    }
    for (Eigen::Index v = 0; v < V.rows(); ++v) eroded[std::size_t(v)] = raw[std::size_t(v)] && !blocked[std::size_t(v)];
  }
  context.progress(1.0, "visibility done");
  return result;
}

}  // namespace recto::reconstruct
