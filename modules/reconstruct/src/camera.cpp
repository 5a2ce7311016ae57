#include "recto/reconstruct/camera.h"

#include <Eigen/LU>

namespace recto::reconstruct {

const char* cameraModelName(CameraModel model) {
  switch (model) {
    case CameraModel::SimplePinhole: return "SIMPLE_PINHOLE";
    case CameraModel::Pinhole: return "PINHOLE";
    case CameraModel::SimpleRadial: return "SIMPLE_RADIAL";
    case CameraModel::Radial: return "RADIAL";
    case CameraModel::OpenCV: return "OPENCV";
  }
  return "SIMPLE_RADIAL";
}

int cameraModelParameterCount(CameraModel model) {
  switch (model) {
    case CameraModel::SimplePinhole: return 3;
    case CameraModel::Pinhole: return 4;
    case CameraModel::SimpleRadial: return 4;
    case CameraModel::Radial: return 5;
    case CameraModel::OpenCV: return 8;
  }
  return 4;
}

Result<CameraModel> cameraModelFromName(const std::string& name) {
  for (CameraModel m : {CameraModel::SimplePinhole, CameraModel::Pinhole, CameraModel::SimpleRadial,
                        CameraModel::Radial, CameraModel::OpenCV}) {
    if (name == cameraModelName(m)) return m;
  }
  return Error{ErrorCode::BadInput, "camera model " + name + " is not supported (use SIMPLE_PINHOLE, PINHOLE, "
                                    "SIMPLE_RADIAL, RADIAL or OPENCV)"};
}

Result<CameraModel> cameraModelFromId(int id) {
  if (id < 0 || id > 4) return Error{ErrorCode::BadInput, "camera model id " + std::to_string(id) + " is not supported"};
  return static_cast<CameraModel>(id);
}

double Intrinsics::focalLength() const {
  switch (model) {
    case CameraModel::Pinhole:
    case CameraModel::OpenCV: return 0.5 * (params[0] + params[1]);
    default: return params[0];
  }
}

Eigen::Vector2d Intrinsics::project(const Eigen::Vector3d& p) const {
  const double u = p.x() / p.z(), v = p.y() / p.z();
  const double u2 = u * u, v2 = v * v, uv = u * v, r2 = u2 + v2;
  switch (model) {
    case CameraModel::SimplePinhole: return {params[0] * u + params[1], params[0] * v + params[2]};
    case CameraModel::Pinhole: return {params[0] * u + params[2], params[1] * v + params[3]};
    case CameraModel::SimpleRadial: {
      const double radial = 1.0 + params[3] * r2;
      return {params[0] * u * radial + params[1], params[0] * v * radial + params[2]};
    }
    case CameraModel::Radial: {
      const double radial = 1.0 + params[3] * r2 + params[4] * r2 * r2;
      return {params[0] * u * radial + params[1], params[0] * v * radial + params[2]};
    }
    case CameraModel::OpenCV: {
      const double k1 = params[4], k2 = params[5], p1 = params[6], p2 = params[7];
      const double radial = k1 * r2 + k2 * r2 * r2;
      const double du = u * radial + 2 * p1 * uv + p2 * (r2 + 2 * u2);
      const double dv = v * radial + 2 * p2 * uv + p1 * (r2 + 2 * v2);
      return {params[0] * (u + du) + params[2], params[1] * (v + dv) + params[3]};
    }
  }
  return {0, 0};
}

Eigen::Vector2d Intrinsics::normalisedRay(const Eigen::Vector2d& pixel) const {
  const bool twoFocals = model == CameraModel::Pinhole || model == CameraModel::OpenCV;
  const double f = focalLength();
  const double cx = params.size() > 2 ? params[twoFocals ? 2 : 1] : width / 2.0;
  const double cy = params.size() > 2 ? params[twoFocals ? 3 : 2] : height / 2.0;
  Eigen::Vector2d x((pixel.x() - cx) / f, (pixel.y() - cy) / f);
  for (int it = 0; it < 10; ++it) {
    const Eigen::Vector2d r = project(Eigen::Vector3d(x.x(), x.y(), 1.0)) - pixel;
    if (r.norm() < 1e-9) break;
    const double h = 1e-7;
    Eigen::Matrix2d J;
    J.col(0) = (project(Eigen::Vector3d(x.x() + h, x.y(), 1.0)) - pixel - r) / h;
    J.col(1) = (project(Eigen::Vector3d(x.x(), x.y() + h, 1.0)) - pixel - r) / h;
    x -= J.fullPivLu().solve(r);
  }
  return x;
}

Eigen::Vector2d Camera::project(const Eigen::Vector3d& world, bool* inFront) const {
  const Eigen::Vector3d p = rotation * world + translation;
  if (inFront != nullptr) *inFront = p.z() > 0;
  return intrinsics.project(p);
}

}  // namespace recto::reconstruct
