#include "recto/synth/effective_dpi.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace recto::synth {

double viewCost(const Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double nearestDistance,
                const BestViewWeights& weights) {
  const Eigen::Vector3d toCamera = camera.centre() - p;
  const double distance = toCamera.norm();
  const double cosine = std::clamp(n.dot(toCamera / distance), -1.0, 1.0);
  return weights.angle * std::acos(cosine) + weights.distance * distance / nearestDistance;
}

Eigen::Matrix2d samplingJacobian(const Camera& camera, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t1 = (axis - axis.dot(n) * n).normalized();
  const Eigen::Vector3d t2 = n.cross(t1);
  Eigen::Matrix<double, 3, 2> T;
  T.col(0) = t1;
  T.col(1) = t2;
  return 25.4 * camera.projectionJacobian(p) * T;
}

double effectiveDpi(const Eigen::Matrix2d& J) { return std::sqrt(std::abs(J.determinant())); }

double anisotropy(const Eigen::Matrix2d& J) {
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(J);
  const double smin = svd.singularValues()(1);
  return smin > 0 ? svd.singularValues()(0) / smin : std::numeric_limits<double>::infinity();
}

std::vector<char> erodeVisibility(const Eigen::MatrixX3i& F, const std::vector<char>& rawVisible) {
  std::vector<char> out = rawVisible;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const bool seen = rawVisible[std::size_t(F(f, 0))] && rawVisible[std::size_t(F(f, 1))] && rawVisible[std::size_t(F(f, 2))];
    if (!seen) for (int k = 0; k < 3; ++k) out[std::size_t(F(f, k))] = 0;
  }
  return out;
}

VertexSampling vertexSampling(const mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras,
                              const std::vector<std::vector<char>>& visible, const BestViewWeights& weights) {
  RECTO_CHECK(visible.size() == cameras.size(), "one visibility list per camera");
  const Eigen::Index n = sheet.V.rows();
  const Eigen::MatrixX3d normals = mesh::vertexNormals(sheet.V, sheet.F);
  VertexSampling out;
  out.bestCamera = Eigen::VectorXi::Constant(n, -1);
  out.dpi = Eigen::VectorXd::Zero(n);
  out.anisotropy = Eigen::VectorXd::Zero(n);
  for (Eigen::Index v = 0; v < n; ++v) {
    const Eigen::Vector3d p = sheet.V.row(v).transpose(), nv = normals.row(v).transpose();
    double best = std::numeric_limits<double>::infinity(), nearest = best;
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (visible[c][std::size_t(v)]) nearest = std::min(nearest, (cameras[c].centre() - p).norm());
    }
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      if (!visible[c][std::size_t(v)]) continue;
      const double cost = viewCost(cameras[c], p, nv, nearest, weights);
      if (cost < best) { best = cost; out.bestCamera(v) = int(c); }
    }
    if (out.bestCamera(v) < 0) continue;
    const Eigen::Matrix2d J = samplingJacobian(cameras[std::size_t(out.bestCamera(v))], p, nv);
    out.dpi(v) = effectiveDpi(J);
    out.anisotropy(v) = anisotropy(J);
  }
  return out;
}

}  // namespace recto::synth
