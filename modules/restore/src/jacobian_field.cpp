#include "recto/restore/jacobian_field.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <limits>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "recto/mesh/topology.h"
#include "recto/param/direction_field.h"
#include "recto/param/harmonic.h"
#include "recto/param/triangle_frames.h"

namespace recto::restore {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  const double upper = *mid;
  return 0.5 * (upper + *std::max_element(v.begin(), mid));
}

bool validPoint(const SurfacePoint& p, Eigen::Index faces) { return p.face >= 0 && p.face < faces; }

}  // namespace

Status JacobianFieldOptions::Check() const {
  if (!(lambda >= 0) || !std::isfinite(lambda)) return Error{ErrorCode::BadInput, "lambda must be a finite number ≥ 0"};
  if (!(directionContinuationMm >= 0) || !std::isfinite(directionContinuationMm)) {
    return Error{ErrorCode::BadInput, "the text direction's continuation length must be a finite number ≥ 0"};
  }
  return {};
}

std::vector<Eigen::Matrix2d> JacobianField::targets() const {
  std::vector<Eigen::Matrix2d> out(std::size_t(direction.rows()));
  for (Eigen::Index t = 0; t < direction.rows(); ++t) {
    const double c = direction(t, 0), s = direction(t, 1);
    Eigen::Matrix2d rt;  // R(γ)ᵀ: rows d and d⊥
    rt << c, s, -s, c;
    const double sh = shear.size() == direction.rows() ? shear(t) : 0.0;
    Eigen::Matrix2d inverse;  // [α, β·s; 0, β]⁻¹
    inverse << 1.0 / alpha(t), -sh / alpha(t), 0.0, 1.0 / beta(t);
    out[std::size_t(t)] = inverse * rt;
  }
  return out;
}

Eigen::Vector3d surfacePosition(const SurfacePoint& point, const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  const auto f = F.row(point.face);
  return point.barycentric[0] * V.row(f[0]).transpose() + point.barycentric[1] * V.row(f[1]).transpose() +
         point.barycentric[2] * V.row(f[2]).transpose();
}

struct JacobianFieldSolver::Impl {
  JacobianFieldOptions options;
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  param::TriangleFrames frames;
  Eigen::MatrixX2i edges;
  Eigen::VectorXd weights;
  // Every edit of a line or vertical refactorizes γ's system: nested dissection's costlier
  // analysis, paid once per mesh, makes each refactorization cheaper.
  param::DirectionFieldSolver directions;
  std::vector<int> directionFaces;  // the analysed constrained-face set
  bool directionsReady = false;
  int directionAnalyses = 0;
  // One harmonic solver per field, kept while its constrained vertex set is unchanged.
  struct Harmonic {
    param::HarmonicSolver solver;
    std::vector<int> vertices;
    bool ready = false;
  };
  Harmonic betaField, ratioField, leanField;

  Status checkPoints(const ConstraintSet& set) const {
    for (const auto& l : set.lines) {
      for (const auto& p : l.points) {
        if (!validPoint(p, F.rows())) return Error{ErrorCode::BadInput, "line " + l.id + ": face out of range"};
      }
    }
    for (const auto& l : set.verticals) {
      for (const auto& p : l.points) {
        if (!validPoint(p, F.rows())) return Error{ErrorCode::BadInput, "vertical " + l.id + ": face out of range"};
      }
    }
    for (const auto& s : set.scales) {
      if (!validPoint(s.at, F.rows())) return Error{ErrorCode::BadInput, "scale sample " + s.id + ": face out of range"};
    }
    return {};
  }

  /// Adds the tangents of a polyline (central differences of its 3D points) to the faces of its
  /// points; `rotate` turns them by `sign`·90° about the face normal first.
  // Eigen's fixed-size vectors are not zero-initialized: map::operator[] would start a face's
  // sum from whatever the heap held (results then depended on earlier solves).
  static void accumulate(std::map<int, Eigen::Vector3d>& acc, int face, const Eigen::Vector3d& t) {
    acc.try_emplace(face, Eigen::Vector3d::Zero()).first->second += t;
  }

  void addTangents(const std::vector<SurfacePoint>& pts, bool rotate, double sign, std::map<int, Eigen::Vector3d>& acc) const {
    std::vector<Eigen::Vector3d> P;
    P.reserve(pts.size());
    for (const auto& p : pts) P.push_back(surfacePosition(p, V, F));
    for (std::size_t k = 0; k < pts.size(); ++k) {
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      if (k + 1 < pts.size() && (P[k + 1] - P[k]).norm() > 0) t += (P[k + 1] - P[k]).normalized();
      if (k > 0 && (P[k] - P[k - 1]).norm() > 0) t += (P[k] - P[k - 1]).normalized();
      const int f = pts[k].face;
      const Eigen::Vector3d n = frames.normal.row(f).transpose();
      t -= n * n.dot(t);
      if (t.norm() == 0) continue;
      t.normalize();
      if (rotate) t = sign * n.cross(t);
      accumulate(acc, f, t);
    }
  }

  Result<Eigen::MatrixX3d> solveDirections(const std::map<int, Eigen::Vector3d>& acc, const JobContext& context) {
    std::vector<int> faces;
    Eigen::MatrixX3d dirs(Eigen::Index(acc.size()), 3);
    for (const auto& [f, d] : acc) {
      // In the face's own frame, so the constraint is exactly tangent; opposite tangents that
      // cancelled leave the face free.
      const Eigen::Vector2d z(d.dot(frames.e1.row(f).transpose()), d.dot(frames.e2.row(f).transpose()));
      if (!(z.norm() > 1e-9 * std::max(1.0, d.norm()))) continue;
      const Eigen::Vector2d w = z.normalized();
      dirs.row(Eigen::Index(faces.size())) = w.x() * frames.e1.row(f) + w.y() * frames.e2.row(f);
      faces.push_back(f);
    }
    if (faces.empty()) {
      return Error{ErrorCode::BadInput, "the text direction needs at least one text line or vertical with distinct points"};
    }
    dirs.conservativeResize(Eigen::Index(faces.size()), 3);
    if (!directionsReady || faces != directionFaces) {
      directionsReady = false;
      if (auto s = directions.setConstrainedFaces(faces); !s) return s.error();
      directionFaces = faces;
      directionsReady = true;
      ++directionAnalyses;
    }
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "stopped"};
    auto r = directions.solve(dirs);
    if (!r) return r.error();
    return r->directions;
  }
};

JacobianFieldSolver::JacobianFieldSolver(JacobianFieldOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->directions = param::DirectionFieldSolver({.symmetry = 1,
                                                   .ordering = param::FactorOrdering::NestedDissection,
                                                   .continuationLength = options.directionContinuationMm});
}
JacobianFieldSolver::~JacobianFieldSolver() = default;
JacobianFieldSolver::JacobianFieldSolver(JacobianFieldSolver&&) noexcept = default;
JacobianFieldSolver& JacobianFieldSolver::operator=(JacobianFieldSolver&&) noexcept = default;

int JacobianFieldSolver::directionAnalyzeCount() const { return impl_->directionAnalyses; }

Status JacobianFieldSolver::analyze(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  if (auto s = impl_->options.Check(); !s) return s;
  if (V.rows() == 0 || F.rows() == 0 || !V.allFinite()) return Error{ErrorCode::BadInput, "the mesh is empty or not finite"};
  if (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()) return Error{ErrorCode::BadInput, "face indices out of range"};
  impl_->V = V;
  impl_->F = F;
  impl_->frames = param::triangleFrames(V, F);
  impl_->edges = mesh::edgeTopology(F, int(V.rows())).edges;
  impl_->weights = param::restorationEdgeWeights(V, F, impl_->edges, impl_->options.lambda);
  impl_->directionsReady = false;
  if (auto s = impl_->directions.setMesh(V, F); !s) return s;
  impl_->betaField.ready = impl_->ratioField.ready = impl_->leanField.ready = false;
  return {};
}

Result<Eigen::MatrixX2d> JacobianFieldSolver::textDirections(const ConstraintSet& set, const JobContext& context) {
  Impl& m = *impl_;
  RECTO_CHECK(m.F.rows() > 0, "JacobianFieldSolver::textDirections before analyze");
  if (auto s = m.checkPoints(set); !s) return s.error();
  std::map<int, Eigen::Vector3d> acc;
  for (const auto& l : set.lines) m.addTangents(l.points, false, 1.0, acc);
  if (!set.verticals.empty()) {
    // A vertical's sense is not known from the writing: orient each to agree with the text
    // lines' tangents nearest its points (text direction = tangent turned −90°, i.e. top →
    // bottom rotated to the right), else take the points as listed top to bottom. Nearest
    // tangents, not a lines-only field: that would cost a factorization per edit.
    const auto faceCentre = [&](int f) -> Eigen::Vector3d {
      return (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3.0;
    };
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> lineTangents;  // face centre, tangent
    for (const auto& [f, d] : acc) lineTangents.emplace_back(faceCentre(f), d);
    const auto nearestLineTangent = [&](int f) -> Eigen::Vector3d {
      const Eigen::Vector3d c = faceCentre(f);
      double best = std::numeric_limits<double>::infinity();
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      for (const auto& [p, d] : lineTangents) {
        if (const double d2 = (p - c).squaredNorm(); d2 < best) best = d2, t = d;
      }
      return t;
    };
    for (const auto& v : set.verticals) {
      std::map<int, Eigen::Vector3d> own;
      m.addTangents(v.points, true, 1.0, own);
      double agreement = 0;
      if (!lineTangents.empty()) {
        for (const auto& [f, d] : own) agreement += nearestLineTangent(f).dot(d);
      }
      const double sign = agreement < 0 ? -1.0 : 1.0;
      for (const auto& [f, d] : own) Impl::accumulate(acc, f, sign * d);
    }
  }
  auto field = m.solveDirections(acc, context);
  if (!field) return field.error();
  Eigen::MatrixX2d out(m.F.rows(), 2);
  for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
    Eigen::Vector2d d(field->row(t).dot(m.frames.e1.row(t)), field->row(t).dot(m.frames.e2.row(t)));
    const double n = d.norm();
    out.row(t) = n > 0 ? (d / n).transpose() : Eigen::RowVector2d(1, 0);
  }
  return out;
}

Status JacobianFieldSolver::scales(const ConstraintSet& set, JacobianField& field, const JobContext& context) {
  Impl& m = *impl_;
  RECTO_CHECK(m.F.rows() > 0, "JacobianFieldSolver::scales before analyze");
  if (auto s = m.checkPoints(set); !s) return s;
  const auto nearestVertex = [&](const SurfacePoint& p) {
    int k = 0;
    p.barycentric.maxCoeff(&k);
    return m.F(p.face, k);
  };
  // Reference x-height and the common factor of the template-relative scales.
  std::vector<double> xh, ratioToTemplate, pitchAcross, letterAcross;
  for (const auto& s : set.scales) {
    if (s.kind == ScaleSample::Kind::Letter && std::isfinite(s.xHeightMm)) xh.push_back(s.xHeightMm);
    if (s.kind == ScaleSample::Kind::LinePitch && std::isfinite(s.across)) pitchAcross.push_back(s.across);
    if (s.kind == ScaleSample::Kind::Letter && std::isfinite(s.across)) letterAcross.push_back(s.across);
  }
  const double h0 = std::isfinite(set.nominalXHeightMm) ? set.nominalXHeightMm : median(xh);
  for (const auto& s : set.scales) {
    if (s.kind == ScaleSample::Kind::Letter && std::isfinite(s.xHeightMm) && std::isfinite(s.across)) {
      ratioToTemplate.push_back(s.xHeightMm / h0 / s.across);
    }
  }
  double k = 1.0;
  if (!ratioToTemplate.empty()) {
    k = median(ratioToTemplate);
  } else if (!pitchAcross.empty() && !letterAcross.empty()) {
    k = median(pitchAcross) / median(letterAcross);
  }
  // Each sample's log β and log(α/β) (NaN where it gives none).
  struct Sample {
    int vertex;
    double weight, logBeta, logRatio;
  };
  std::vector<Sample> samples;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& s : set.scales) {
    Sample x{nearestVertex(s.at), s.weight, nan, nan};
    switch (s.kind) {
      case ScaleSample::Kind::Letter:
        if (std::isfinite(s.xHeightMm) && std::isfinite(h0)) {
          x.logBeta = std::log(s.xHeightMm / h0);
        } else if (std::isfinite(s.across)) {
          x.logBeta = std::log(k * s.across);
        }
        if (std::isfinite(s.along) && std::isfinite(s.across)) x.logRatio = std::log(s.along / s.across);
        break;
      case ScaleSample::Kind::LinePitch:
        x.logBeta = std::log(s.across);
        break;
      case ScaleSample::Kind::Ellipse:
        x.logRatio = std::log(s.along / s.across);
        break;
      case ScaleSample::Kind::Slant:
        break;
    }
    samples.push_back(x);
  }
  // A letter's along/across is relative to the template, whose own aspect is not known (it
  // is the average of letters cut from this sheet, and fitting boxes skews it by up to 15 %):
  // the letters' ratios are brought to the median of the ellipses' absolute ones where there
  // are ellipses, else to 1 (the sheet's median anisotropy is the template's).
  std::vector<double> letterRatios, ellipseRatios;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!std::isfinite(samples[i].logRatio)) continue;
    (set.scales[i].kind == ScaleSample::Kind::Letter ? letterRatios : ellipseRatios).push_back(samples[i].logRatio);
  }
  if (!letterRatios.empty()) {
    const double shift = (ellipseRatios.empty() ? 0.0 : median(ellipseRatios)) - median(letterRatios);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (set.scales[i].kind == ScaleSample::Kind::Letter) samples[i].logRatio += shift;
    }
  }
  // Weighted means of log values (and of leans) per vertex.
  std::map<int, std::pair<double, double>> betaAcc, ratioAcc, leanAcc;  // vertex → (Σ w·value, Σ w)
  std::vector<double> leans;
  for (const auto& s : set.scales) {
    if (s.kind != ScaleSample::Kind::Slant || !std::isfinite(s.lean)) continue;
    auto& [sum, w] = leanAcc[nearestVertex(s.at)];
    sum += s.weight * s.lean;
    w += s.weight;
    leans.push_back(s.lean);
  }
  for (const Sample& x : samples) {
    if (std::isfinite(x.logBeta)) {
      auto& [sum, w] = betaAcc[x.vertex];
      sum += x.weight * x.logBeta;
      w += x.weight;
    }
    if (std::isfinite(x.logRatio)) {
      auto& [sum, w] = ratioAcc[x.vertex];
      sum += x.weight * x.logRatio;
      w += x.weight;
    }
  }
  const Eigen::Index nv = m.V.rows();
  const auto interpolate = [&](Impl::Harmonic& h, const std::map<int, std::pair<double, double>>& acc,
                               Eigen::VectorXd& out) -> Status {
    if (acc.empty()) {
      out = Eigen::VectorXd::Zero(nv);
      return {};
    }
    std::vector<int> vertices;
    Eigen::MatrixXd values(Eigen::Index(acc.size()), 1);
    for (const auto& [v, sw] : acc) {
      values(Eigen::Index(vertices.size()), 0) = sw.first / sw.second;
      vertices.push_back(v);
    }
    if (!h.ready || vertices != h.vertices) {
      h.ready = false;
      if (auto s = h.solver.analyze(int(nv), m.edges, vertices); !s) return s;
      if (auto s = h.solver.factorize(m.weights); !s) return s;
      h.vertices = vertices;
      h.ready = true;
    }
    auto r = h.solver.solve(values);
    if (!r) return r.error();
    out = r->values.col(0);
    return {};
  };
  Eigen::VectorXd logBeta, logRatio;
  if (auto s = interpolate(m.betaField, betaAcc, logBeta); !s) return s;
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "stopped"};
  if (auto s = interpolate(m.ratioField, ratioAcc, logRatio); !s) return s;
  Eigen::VectorXd lean;
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "stopped"};
  if (auto s = interpolate(m.leanField, leanAcc, lean); !s) return s;
  const double hand = leans.empty() ? 0.0 : std::isfinite(set.handLean) ? set.handLean : median(leans);
  const Eigen::Index nf = m.F.rows();
  field.alpha.resize(nf);
  field.beta.resize(nf);
  field.shear = Eigen::VectorXd::Zero(nf);
  for (Eigen::Index t = 0; t < nf; ++t) {
    double lb = 0, lr = 0, l = 0;
    for (int c = 0; c < 3; ++c) {
      lb += logBeta(m.F(t, c)) / 3.0;
      lr += logRatio(m.F(t, c)) / 3.0;
      l += lean(m.F(t, c)) / 3.0;
    }
    field.beta(t) = std::exp(lb);
    field.alpha(t) = std::exp(lb + lr);
    if (!leans.empty()) field.shear(t) = l - hand * std::exp(lr);
  }
  field.handLean = hand;
  field.leanVertices = int(leanAcc.size());
  field.referenceXHeightMm = h0;
  field.betaVertices = int(betaAcc.size());
  field.ratioVertices = int(ratioAcc.size());
  return {};
}

Result<JacobianField> JacobianFieldSolver::solve(const ConstraintSet& set, const JobContext& context) {
  JacobianField field;
  auto d = textDirections(set, context);
  if (!d) return d.error();
  field.direction = std::move(*d);
  if (auto s = scales(set, field, context); !s) return s.error();
  return field;
}

}  // namespace recto::restore
