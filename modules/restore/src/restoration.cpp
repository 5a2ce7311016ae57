#include "recto/restore/restoration.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>

#include "recto/mesh/topology.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/param/poisson.h"
#include "recto/param/triangle_frames.h"
#include "recto/restore/constraint_io.h"
#include "recto/restore/fill_holes.h"

namespace recto::restore {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

RestoreOptions RestoreOptions::forEditing() {
  RestoreOptions o;
  o.field.directionContinuationMm = 0.0;
  return o;
}

Status RestoreOptions::Check() const {
  if (auto s = field.Check(); !s) return s;
  return injective.Check();
}

struct Restorer::Impl {
  RestoreOptions options;
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;       // the input's faces
  Eigen::MatrixX3i Ffill;   // F followed by the hole-filling faces
  int holes = 0;
  param::TriangleFrames frames;  // of Ffill
  JacobianFieldSolver fieldSolver;
  param::InjectiveSolver injective;
  bool injectiveAnalysed = false;
  ConstraintSet set;
  JacobianField field;
  bool directionsDirty = true, scalesDirty = true, hardDirty = true;
  Eigen::MatrixX2d last;  // last raw (unscaled, untranslated) solution on all vertices
  bool hasLast = false;

  [[nodiscard]] param::FlatConstraints hardConstraints() const {
    param::FlatConstraints c;
    for (const auto& l : set.lines) c.sameV.push_back(l.points);
    for (const auto& v : set.verticals) c.sameU.push_back(v.points);
    return c;
  }
  Status validated(const ConstraintSet& candidate) const { return validateConstraints(candidate, int(F.rows())); }
};

Restorer::Restorer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Restorer::~Restorer() = default;
Restorer::Restorer(Restorer&&) noexcept = default;
Restorer& Restorer::operator=(Restorer&&) noexcept = default;

Result<Restorer> Restorer::create(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const RestoreOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  if (V.rows() == 0 || F.rows() == 0) return Error{ErrorCode::BadInput, "the mesh is empty"};
  if (!V.allFinite()) return Error{ErrorCode::BadInput, "the mesh has non-finite vertex positions"};
  if (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()) return Error{ErrorCode::BadInput, "face indices out of range"};
  const auto summary = mesh::describeTopology(F, int(V.rows()));
  if (auto s = mesh::checkConnectedManifold(summary); !s) return s.error();
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->V = V;
  impl->F = F;
  auto filled = fillHoles(V, F, &impl->holes);
  if (!filled) return filled.error();
  impl->Ffill = std::move(*filled);
  if (auto s = mesh::checkDisc(impl->Ffill, int(V.rows())); !s) {
    return Error{ErrorCode::BadInput, "after closing its holes the mesh is still not a disc: " + s.error().message};
  }
  impl->frames = param::triangleFrames(V, impl->Ffill);
  impl->fieldSolver = JacobianFieldSolver(options.field);
  if (auto s = impl->fieldSolver.analyze(V, impl->Ffill); !s) return s.error();
  impl->injective = param::InjectiveSolver(options.injective);
  return Restorer(std::move(impl));
}

Status Restorer::setConstraints(const ConstraintSet& set) {
  if (auto s = impl_->validated(set); !s) return s;
  impl_->set = set;
  impl_->directionsDirty = impl_->scalesDirty = impl_->hardDirty = true;
  return {};
}

Status Restorer::addLine(const TextLine& line) {
  ConstraintSet candidate = impl_->set;
  candidate.lines.push_back(line);
  if (auto s = impl_->validated(candidate); !s) return s;
  impl_->set = std::move(candidate);
  impl_->directionsDirty = impl_->hardDirty = true;
  return {};
}

Status Restorer::moveLine(const std::string& id, const std::vector<SurfacePoint>& points) {
  ConstraintSet candidate = impl_->set;
  auto it = std::find_if(candidate.lines.begin(), candidate.lines.end(), [&](const TextLine& l) { return l.id == id; });
  if (it == candidate.lines.end()) return Error{ErrorCode::NotFound, "no text line with id " + id};
  it->points = points;
  if (auto s = impl_->validated(candidate); !s) return s;
  impl_->set = std::move(candidate);
  impl_->directionsDirty = impl_->hardDirty = true;
  return {};
}

Status Restorer::removeLine(const std::string& id) {
  auto& lines = impl_->set.lines;
  auto it = std::find_if(lines.begin(), lines.end(), [&](const TextLine& l) { return l.id == id; });
  if (it == lines.end()) return Error{ErrorCode::NotFound, "no text line with id " + id};
  lines.erase(it);
  impl_->directionsDirty = impl_->hardDirty = true;
  return {};
}

Status Restorer::addVertical(const Vertical& vertical) {
  ConstraintSet candidate = impl_->set;
  candidate.verticals.push_back(vertical);
  if (auto s = impl_->validated(candidate); !s) return s;
  impl_->set = std::move(candidate);
  impl_->directionsDirty = impl_->hardDirty = true;
  return {};
}

Status Restorer::removeVertical(const std::string& id) {
  auto& list = impl_->set.verticals;
  auto it = std::find_if(list.begin(), list.end(), [&](const Vertical& l) { return l.id == id; });
  if (it == list.end()) return Error{ErrorCode::NotFound, "no vertical with id " + id};
  list.erase(it);
  impl_->directionsDirty = impl_->hardDirty = true;
  return {};
}

Status Restorer::addScale(const ScaleSample& sample) {
  ConstraintSet candidate = impl_->set;
  candidate.scales.push_back(sample);
  if (auto s = impl_->validated(candidate); !s) return s;
  impl_->set = std::move(candidate);
  impl_->scalesDirty = true;
  return {};
}

Status Restorer::removeScale(const std::string& id) {
  auto& list = impl_->set.scales;
  auto it = std::find_if(list.begin(), list.end(), [&](const ScaleSample& s) { return s.id == id; });
  if (it == list.end()) return Error{ErrorCode::NotFound, "no scale sample with id " + id};
  list.erase(it);
  impl_->scalesDirty = true;
  return {};
}

Status Restorer::setNominalXHeight(double mm) {
  if (!(std::isnan(mm) || (std::isfinite(mm) && mm > 0))) {
    return Error{ErrorCode::BadInput, "the nominal x-height must be a positive number of mm"};
  }
  impl_->set.nominalXHeightMm = mm;
  impl_->scalesDirty = true;  // h0 fixes the absolute β of letters
  return {};
}

const ConstraintSet& Restorer::constraints() const { return impl_->set; }
const JacobianField& Restorer::field() const { return impl_->field; }
void Restorer::forgetSolution() { impl_->hasLast = false; }

Result<Restoration> Restorer::solve(const JobContext& context) {
  Impl& m = *impl_;
  const auto t0 = Clock::now();
  if (m.set.useBorder) {
    return Error{ErrorCode::BadInput, "use_border (the sheet outline as a weak constraint) is not supported by this solver"};
  }
  RestoreReport report;
  report.lines = int(m.set.lines.size());
  report.verticals = int(m.set.verticals.size());
  for (const auto& s : m.set.scales) {
    switch (s.kind) {
      case ScaleSample::Kind::Letter: ++report.letterSamples; break;
      case ScaleSample::Kind::LinePitch: ++report.linePitchSamples; break;
      case ScaleSample::Kind::Ellipse: ++report.ellipseSamples; break;
      case ScaleSample::Kind::Slant: ++report.slantSamples; break;
    }
  }
  report.filledHoles = m.holes;
  report.fillFaces = int(m.Ffill.rows() - m.F.rows());
  context.progress(0.0, "text direction and scale fields");
  // The inversion's constrained system depends on the hard constraints only, not on the field:
  // its elimination and factorization run beside the field's (an edit pays the longer of the
  // two, not their sum).
  std::future<Status> hardReady;
  if (!m.injectiveAnalysed || m.hardDirty) {
    hardReady = std::async(std::launch::async, [&m]() -> Status {
      if (!m.injectiveAnalysed) {
        if (auto s = m.injective.analyze(m.V, m.Ffill, m.hardConstraints()); !s) return s;
        m.injectiveAnalysed = true;
      } else if (auto s = m.injective.setConstraints(m.hardConstraints()); !s) {
        return s;
      }
      m.hardDirty = false;
      return {};
    });
  }
  if (m.directionsDirty) {
    auto d = m.fieldSolver.textDirections(m.set, context);
    if (!d) return d.error();
    m.field.direction = std::move(*d);
    m.directionsDirty = false;
  }
  if (m.scalesDirty) {
    if (auto s = m.fieldSolver.scales(m.set, m.field, context); !s) return s.error();
    m.scalesDirty = false;
  }
  report.fieldSeconds = secondsSince(t0);
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "stopped"};

  context.progress(0.3, "locally injective inversion");
  const auto t1 = Clock::now();
  const auto targets = m.field.targets();
  if (hardReady.valid()) {
    if (auto s = hardReady.get(); !s) return s.error();
  }
  Result<param::InjectiveResult> solved = Error{ErrorCode::Internal, "not solved"};
  if (m.hasLast) {
    // Warm start from the last map (or the new linear solution when that is flip-free).
    solved = m.injective.solveFrom(m.last, targets, context);
    report.warmStart = solved && solved->start == param::InjectiveStart::Given;
  }
  if (!solved) {
    if (solved.error().code == ErrorCode::Cancelled) return solved.error();
    solved = m.injective.solve(targets, context);
  }
  if (!solved) {
    return Error{solved.error().code, "the constraints cannot be met without folding the sheet: " + solved.error().message};
  }
  report.inversionSeconds = secondsSince(t1);
  const Eigen::MatrixX2d& raw = solved->uv;
  if (const int folded = param::countFlipped(m.Ffill, raw); folded > 0) {
    return Error{ErrorCode::Internal, "the injective inversion returned " + std::to_string(folded) + " folded triangles"};
  }
  m.last = raw;
  m.hasLast = true;

  // Scale to the reference x-height, measured in the solved map: a letter's restored height is
  // its surface x-height times the map's stretch across the text at that face.
  std::vector<double> restored;
  for (const auto& s : m.set.scales) {
    if (s.kind != ScaleSample::Kind::Letter || !std::isfinite(s.xHeightMm)) continue;
    const int t = s.at.face;
    Eigen::Vector2d grad[2];
    for (int a = 0; a < 2; ++a) {
      grad[a].setZero();
      for (int c = 0; c < 3; ++c) {
        grad[a].x() += m.frames.gradient(t, c) * raw(m.Ffill(t, c), a);
        grad[a].y() += m.frames.gradient(t, 3 + c) * raw(m.Ffill(t, c), a);
      }
    }
    const Eigen::Vector2d across(-m.field.direction(t, 1), m.field.direction(t, 0));
    const Eigen::Vector2d image(grad[0].dot(across), grad[1].dot(across));
    restored.push_back(s.xHeightMm * image.norm());
  }
  const double h0 = m.field.referenceXHeightMm;
  const double measured = median(restored);
  report.scale = std::isfinite(h0) && std::isfinite(measured) && measured > 0 ? h0 / measured : 1.0;
  report.referenceXHeightMm = h0;
  report.restoredXHeightMm = measured * report.scale;

  Restoration out;
  out.uv = raw * report.scale;
  const Eigen::RowVector2d lo = out.uv.colwise().minCoeff();
  out.uv.rowwise() -= lo;
  report.energy = solved->energy;
  report.linearEnergy = solved->linearEnergy;
  report.linearFlipped = solved->linearFlipped;
  report.constraintResidual = solved->constraintResidual * report.scale;
  report.iterations = solved->report.iterations;
  report.substeps = solved->substeps;
  report.flipped = param::countFlipped(m.F, out.uv);
  double minDet = std::numeric_limits<double>::infinity();
  const auto J = param::mapJacobians(m.frames, m.Ffill, out.uv);
  for (Eigen::Index t = 0; t < m.F.rows(); ++t) minDet = std::min(minDet, J[std::size_t(t)].determinant());
  report.minDeterminant = minDet;
  report.totalSeconds = secondsSince(t0);
  out.report = report;
  context.progress(1.0, "restored");
  return out;
}

}  // namespace recto::restore
