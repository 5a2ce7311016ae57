#include <Eigen/Dense>

#include "recto/param/distortion.h"

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <string>

#include "recto/param/triangle_frames.h"

namespace recto::param {

Result<Distortion> distortion(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv) {
  if (uv.rows() != V.rows()) return Error{ErrorCode::BadInput, "the flat map needs one (u, v) per vertex"};
  if (!uv.allFinite() || !V.allFinite()) return Error{ErrorCode::BadInput, "the positions are not all finite"};
  for (Eigen::Index i = 0; i < F.size(); ++i) {
    if (F.data()[i] < 0 || F.data()[i] >= V.rows()) return Error{ErrorCode::BadInput, "a face index is out of range"};
  }
  const TriangleFrames frames = triangleFrames(V, F);
  const auto J = mapJacobians(frames, F, uv);
  const Eigen::Index nf = F.rows();
  Distortion d;
  d.sigmaMax.resize(nf);
  d.sigmaMin.resize(nf);
  d.areaRatio.resize(nf);
  d.conformal.resize(nf);
  double l2 = 0, linf = 0;
  for (Eigen::Index t = 0; t < nf; ++t) {
    if (!(frames.area(t) > 0)) return Error{ErrorCode::BadInput, "face " + std::to_string(t) + " has zero area"};
    const Eigen::Matrix2d& j = J[std::size_t(t)];
    const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix2d>(j).singularValues();
    const double det = j.determinant();
    d.sigmaMax(t) = sv(0);
    d.sigmaMin(t) = det < 0 ? -sv(1) : sv(1);
    d.areaRatio(t) = det;
    d.conformal(t) = sv(1) > 0 ? sv(0) / sv(1) : std::numeric_limits<double>::infinity();
    if (!(det > 0)) ++d.flipped;
    d.flatArea += det * frames.area(t);
    d.surfaceArea += frames.area(t);
    // Inverse map plane → surface has singular values 1/σmin ≥ 1/σmax (Sander's Γ, γ).
    const double G = sv(1) > 0 ? 1 / sv(1) : std::numeric_limits<double>::infinity();
    const double g = sv(0) > 0 ? 1 / sv(0) : std::numeric_limits<double>::infinity();
    l2 += frames.area(t) * 0.5 * (G * G + g * g);
    linf = std::max(linf, G);
  }
  const double scale = d.surfaceArea > 0 && d.flatArea > 0 ? std::sqrt(std::abs(d.flatArea) / d.surfaceArea) : 1.0;
  d.l2Stretch = std::sqrt(l2 / d.surfaceArea) * scale;
  d.lInfStretch = linf * scale;
  return d;
}

}  // namespace recto::param
