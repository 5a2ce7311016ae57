#include "flat_system.h"

#include <algorithm>
#include <string>

#include "mesh_checks.h"

namespace recto::param::detail {

void ReducedAssembler::build(const Eigen::MatrixX3i& F, int axes, const std::array<const ConstraintElimination*, 2>& elim,
                             const std::vector<char>* coupled) {
  RECTO_CHECK(coupled == nullptr || coupled->size() == std::size_t(F.rows()), "ReducedAssembler: one coupling flag per triangle");
  axes_ = axes;
  elim_ = elim;
  nv_ = elim[0]->variables();
  size_ = 0;
  for (int a = 0; a < axes; ++a) {
    offset_[std::size_t(a)] = size_;
    size_ += elim[std::size_t(a)]->freeCount();
  }
  const int local = 3 * axes;
  // Every (row ≥ column) product of two basis entries of one triangle's block, in triangle
  // order (the assembly pass reads them so).
  std::vector<int> rowOf, colOf;
  rowOf.reserve(std::size_t(F.rows()) * std::size_t(local * local));
  colOf.reserve(rowOf.capacity());
  coef_.clear();
  coef_.reserve(rowOf.capacity());
  local_.clear();
  local_.reserve(rowOf.capacity());
  triStart_.assign(std::size_t(F.rows()) + 1, 0);
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const bool crossAxes = coupled == nullptr || (*coupled)[std::size_t(t)] != 0;
    for (int q = 0; q < local; ++q) {
      const auto& rowsQ = elim[std::size_t(q / 3)]->basisRows()[std::size_t(F(t, q % 3))];
      const int offQ = offset_[std::size_t(q / 3)];
      for (int p = 0; p < local; ++p) {
        if (!crossAxes && p / 3 != q / 3) continue;
        const auto& rowsP = elim[std::size_t(p / 3)]->basisRows()[std::size_t(F(t, p % 3))];
        const int offP = offset_[std::size_t(p / 3)];
        for (const auto& [fi, ci] : rowsP) {
          for (const auto& [fj, cj] : rowsQ) {
            const int i = offP + fi, j = offQ + fj;
            if (i < j) continue;
            rowOf.push_back(i);
            colOf.push_back(j);
            local_.push_back(p + q * local);
            coef_.push_back(ci * cj);
          }
        }
      }
    }
    triStart_[std::size_t(t) + 1] = int(rowOf.size());
  }
  // The pattern column by column: the contributions bucketed by column (counting sort), each
  // column's distinct rows (and the diagonal) found with a stamp array, sorted, and every
  // contribution's value index read from a row → position array: linear work, no search.
  const std::size_t count = rowOf.size();
  std::vector<int> columnStart(std::size_t(size_) + 1, 0);
  for (std::size_t k = 0; k < count; ++k) ++columnStart[std::size_t(colOf[k]) + 1];
  for (int j = 0; j < size_; ++j) columnStart[std::size_t(j) + 1] += columnStart[std::size_t(j)];
  std::vector<int> byColumn(count);
  {
    std::vector<int> fill(columnStart.begin(), columnStart.end() - 1);
    for (std::size_t k = 0; k < count; ++k) byColumn[std::size_t(fill[std::size_t(colOf[k])]++)] = int(k);
  }
  std::vector<int> outer(std::size_t(size_) + 1, 0), inner;
  inner.reserve(count / 2 + std::size_t(size_));
  std::vector<int> stamp(std::size_t(size_), -1), position(std::size_t(size_), 0), rows;
  target_.resize(count);
  for (int j = 0; j < size_; ++j) {
    rows.clear();
    rows.push_back(j);  // the diagonal is always stored
    stamp[std::size_t(j)] = j;
    for (int b = columnStart[std::size_t(j)]; b < columnStart[std::size_t(j) + 1]; ++b) {
      const int i = rowOf[std::size_t(byColumn[std::size_t(b)])];
      if (stamp[std::size_t(i)] != j) {
        stamp[std::size_t(i)] = j;
        rows.push_back(i);
      }
    }
    std::sort(rows.begin(), rows.end());
    const int base = int(inner.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      position[std::size_t(rows[r])] = base + int(r);
      inner.push_back(rows[r]);
    }
    outer[std::size_t(j) + 1] = int(inner.size());
    for (int b = columnStart[std::size_t(j)]; b < columnStart[std::size_t(j) + 1]; ++b) {
      const int k = byColumn[std::size_t(b)];
      target_[std::size_t(k)] = position[std::size_t(rowOf[std::size_t(k)])];
    }
  }
  pattern_.resize(size_, size_);
  pattern_.resizeNonZeros(Eigen::Index(inner.size()));
  std::copy(outer.begin(), outer.end(), pattern_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), pattern_.innerIndexPtr());
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + inner.size(), 1.0);
}

void ReducedAssembler::assemble(const std::vector<double>& blocks, SpMat& out) const {
  if (out.nonZeros() != pattern_.nonZeros() || out.rows() != pattern_.rows()) out = pattern_;
  double* values = out.valuePtr();
  std::fill(values, values + out.nonZeros(), 0.0);
  const int local2 = 9 * axes_ * axes_;
  for (std::size_t t = 0; t + 1 < triStart_.size(); ++t) {
    const double* block = blocks.data() + t * std::size_t(local2);
    for (int k = triStart_[t]; k < triStart_[t + 1]; ++k) {
      values[target_[std::size_t(k)]] += coef_[std::size_t(k)] * block[local_[std::size_t(k)]];
    }
  }
}

Eigen::VectorXd ReducedAssembler::reduce(const Eigen::VectorXd& g) const {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(size_);
  for (int a = 0; a < axes_; ++a) {
    const auto& rows = elim_[std::size_t(a)]->basisRows();
    for (int v = 0; v < nv_; ++v) {
      const double gv = g(a * nv_ + v);
      for (const auto& [fi, c] : rows[std::size_t(v)]) r(offset_[std::size_t(a)] + fi) += c * gv;
    }
  }
  return r;
}

Eigen::VectorXd ReducedAssembler::expandDirection(const Eigen::VectorXd& y) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(axes_ * nv_);
  for (int a = 0; a < axes_; ++a) {
    const auto& rows = elim_[std::size_t(a)]->basisRows();
    for (int v = 0; v < nv_; ++v) {
      double s = 0;
      for (const auto& [fi, c] : rows[std::size_t(v)]) s += c * y(offset_[std::size_t(a)] + fi);
      x(a * nv_ + v) = s;
    }
  }
  return x;
}

Status FlatSystem::setMesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  if (auto s = validateForParam(V, F, TopologyRequirement::Disc); !s) return s;
  nv_ = int(V.rows());
  F_ = F;
  hasStructure_ = structureReused_ = false;
  elim_ = {};  // a new mesh: no last order to adapt (analyzeReduced)
  vertexDegree_ = {};
  frames_ = triangleFrames(V, F);
  laplacianBlocks_.assign(std::size_t(F.rows()) * 9, 0.0);
  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(std::size_t(F.rows()) * 9 + std::size_t(nv_));
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    for (int q = 0; q < 3; ++q) {
      for (int p = 0; p < 3; ++p) {
        const double v = frames_.area(t) * (frames_.gradient(t, p) * frames_.gradient(t, q) +
                                            frames_.gradient(t, 3 + p) * frames_.gradient(t, 3 + q));
        laplacianBlocks_[std::size_t(t) * 9 + std::size_t(p + 3 * q)] = v;
        trip.emplace_back(F(t, p), F(t, q), v);
      }
    }
  }
  L_.resize(nv_, nv_);
  L_.setFromTriplets(trip.begin(), trip.end());
  L_.makeCompressed();
  return {};
}

namespace {

bool samePoint(const SurfacePoint& a, const SurfacePoint& b) {
  return a.face == b.face && a.barycentric == b.barycentric;
}

bool sameSets(const std::vector<std::vector<SurfacePoint>>& a, const std::vector<std::vector<SurfacePoint>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].size() != b[i].size()) return false;
    for (std::size_t j = 0; j < a[i].size(); ++j) {
      if (!samePoint(a[i][j], b[i][j])) return false;
    }
  }
  return true;
}

// The same pinned points (their positions only enter the right-hand side).
bool samePins(const FlatConstraints& a, const FlatConstraints& b) {
  if (a.pinned.size() != b.pinned.size()) return false;
  for (std::size_t i = 0; i < a.pinned.size(); ++i) {
    if (!samePoint(a.pinned[i].point, b.pinned[i].point)) return false;
  }
  return true;
}


}  // namespace

// A text line added to the v axis (or a margin to u) changes the reduced pattern only around
// its points, and couples the few variables its points now share (hubs) to all of them. So
// the last order, with the new hubs moved to the end, stays close to a fresh one at a fraction
// of its cost (on a 47k-triangle folio: 6 ms against 16 for minimum degree and about 100 for
// nested dissection, 1–6 % more fill per added line). A fresh order (chol_'s ordering) is
// taken when there is no last one, or when the adapted one fills more than kOrderFillSlack
// times the last fresh one.
constexpr int kHubDegree = 24;  // a mesh vertex has about 7 neighbours, a hub hundreds
constexpr double kOrderFillSlack = 1.2;

void FlatSystem::analyzeReduced(int axis, const std::vector<int>& lastFree, const std::vector<int>& lastOrder) {
  const auto a = std::size_t(axis);
  const SpMat& A = reduced_[a];
  const int n = int(A.rows());
  std::vector<int> degree(std::size_t(n), 0);
  for (int j = 0; j < n; ++j) {
    for (int k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
      const int i = A.innerIndexPtr()[k];
      ++degree[std::size_t(j)];
      if (i != j) ++degree[std::size_t(i)];
    }
  }
  const auto& freeIndex = elim_[a].freeIndices();
  bool analysed = chol_[a].samePattern(A);
  if (!analysed && !lastOrder.empty() && vertexDegree_[a].size() == std::size_t(nv_)) {
    std::vector<int> released, kept, hubs;
    std::vector<char> placed(std::size_t(n), 0);
    for (const int k : lastOrder) {
      const int v = lastFree[std::size_t(k)];
      const int i = freeIndex[std::size_t(v)];
      if (i < 0) continue;
      placed[std::size_t(i)] = 1;
      const bool newHub = degree[std::size_t(i)] > kHubDegree && vertexDegree_[a][std::size_t(v)] <= kHubDegree;
      (newHub ? hubs : kept).push_back(i);
    }
    for (int i = 0; i < n; ++i) {
      if (placed[std::size_t(i)] == 0) released.push_back(i);  // a pivot before: few neighbours
    }
    std::vector<int> order = std::move(released);
    order.insert(order.end(), kept.begin(), kept.end());
    order.insert(order.end(), hubs.begin(), hubs.end());
    chol_[a].analyze(A, std::move(order));
    analysed = chol_[a].factorNonZeros() <= kOrderFillSlack * freshFill_[a];
  }
  if (!analysed) {
    chol_[a].analyze(A);
    freshFill_[a] = chol_[a].factorNonZeros();
  }
  vertexDegree_[a].assign(std::size_t(nv_), 0);
  for (int v = 0; v < nv_; ++v) {
    if (freeIndex[std::size_t(v)] >= 0) vertexDegree_[a][std::size_t(v)] = degree[std::size_t(freeIndex[std::size_t(v)])];
  }
}

Status FlatSystem::setConstraints(const FlatConstraints& constraints) {
  RECTO_CHECK(nv_ > 0, "FlatSystem::setConstraints before setMesh");
  // An axis whose rows did not change keeps its elimination and factorization: an added text
  // line (same v) leaves the u axis as it was, an added margin (same u) the v axis; when both
  // stand, only values changed.
  std::array<bool, 2> keep{false, false};
  if (hasStructure_ && samePins(structure_, constraints)) {
    keep[0] = sameSets(structure_.sameU, constraints.sameU);
    keep[1] = sameSets(structure_.sameV, constraints.sameV);
  }
  structureReused_ = false;
  if (keep[0] && keep[1]) {
    if (auto s = setValues(constraints, {}); !s) return s;
    structureReused_ = true;
    return {};
  }
  hasStructure_ = false;
  gaugeVertex_ = constraints.pinned.empty() ? F_(0, 0) : -1;
  for (int a = 0; a < 2; ++a) {
    if (keep[std::size_t(a)]) continue;
    std::vector<SparseRow> rows;
    std::vector<double> rhs;
    if (auto s = constraintRows(constraints, F_, FlatAxis(a), rows, rhs); !s) return s;
    gaugeRow_[std::size_t(a)] = -1;
    if (gaugeVertex_ >= 0) {
      // Nothing pins the translation: hold one vertex so the system is definite.
      gaugeRow_[std::size_t(a)] = int(rows.size());
      rows.push_back({{{gaugeVertex_, 1.0}}});
    }
    // What adapting the last fill-reducing order needs, before the elimination is rebuilt.
    std::vector<int> lastFree, lastOrder;
    if (chol_[std::size_t(a)].analyzed() && elim_[std::size_t(a)].freeCount() > 0) {
      lastFree = elim_[std::size_t(a)].freeVariables();
      lastOrder = chol_[std::size_t(a)].ordering();
    }
    elim_[std::size_t(a)].build(nv_, rows);
    d_[std::size_t(a)] = Eigen::VectorXd::Zero(Eigen::Index(rows.size()));
    assembler_[std::size_t(a)].build(F_, 1, {&elim_[std::size_t(a)], nullptr});
    assembler_[std::size_t(a)].assemble(laplacianBlocks_, reduced_[std::size_t(a)]);
    if (elim_[std::size_t(a)].freeCount() == 0) continue;
    analyzeReduced(a, lastFree, lastOrder);
    if (auto s = chol_[std::size_t(a)].factorize(reduced_[std::size_t(a)]); !s) {
      return Error{ErrorCode::BadInput, "the constrained Poisson system is singular"};
    }
  }
  if (auto s = setValues(constraints, {}); !s) return s;
  structure_ = constraints;
  hasStructure_ = true;
  return {};
}

Status FlatSystem::setValues(const FlatConstraints& constraints, const Eigen::MatrixX2d& gaugeUv, double tolerance) {
  for (int a = 0; a < 2; ++a) {
    std::vector<SparseRow> rows;
    std::vector<double> rhs;
    if (auto s = constraintRows(constraints, F_, FlatAxis(a), rows, rhs); !s) return s;
    if (gaugeRow_[std::size_t(a)] >= 0) rhs.push_back(gaugeUv.rows() == nv_ ? gaugeUv(gaugeVertex_, a) : 0.0);
    RECTO_CHECK(Eigen::Index(rhs.size()) == d_[std::size_t(a)].size(), "constraint structure changed in setValues");
    d_[std::size_t(a)] = Eigen::Map<const Eigen::VectorXd>(rhs.data(), Eigen::Index(rhs.size()));
    if (auto s = elim_[std::size_t(a)].consistent(d_[std::size_t(a)], tolerance); !s) return s;
  }
  return {};
}

Eigen::VectorXd FlatSystem::linearTerm(const std::vector<Eigen::Matrix2d>& targets, int axis) const {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nv_);
  for (Eigen::Index t = 0; t < F_.rows(); ++t) {
    const Eigen::Matrix2d& T = targets[std::size_t(t)];
    for (int k = 0; k < 3; ++k) {
      b(F_(t, k)) += frames_.area(t) * (frames_.gradient(t, k) * T(axis, 0) + frames_.gradient(t, 3 + k) * T(axis, 1));
    }
  }
  return b;
}

Eigen::VectorXd FlatSystem::applyLaplacian(const Eigen::VectorXd& x) const { return L_ * x; }

Eigen::MatrixX2d FlatSystem::solveLinear(const std::vector<Eigen::Matrix2d>& targets, double* residual) const {
  Eigen::MatrixX2d uv(nv_, 2);
  double res = 0;
  for (int a = 0; a < 2; ++a) {
    const auto& e = elim_[std::size_t(a)];
    const Eigen::VectorXd p = e.particular(d_[std::size_t(a)]);
    if (e.freeCount() == 0) {
      uv.col(a) = p;
      continue;
    }
    const Eigen::VectorXd rhs = assembler_[std::size_t(a)].reduce(linearTerm(targets, a) - L_ * p);
    const Eigen::VectorXd y = chol_[std::size_t(a)].solve(rhs);
    const Eigen::VectorXd r = reduced_[std::size_t(a)].selfadjointView<Eigen::Lower>() * y - rhs;
    res = std::max(res, rhs.norm() > 0 ? r.norm() / rhs.norm() : r.norm());
    uv.col(a) = e.expand(y, d_[std::size_t(a)]);
  }
  if (residual != nullptr) *residual = res;
  return uv;
}

double FlatSystem::dataEnergy(const Eigen::MatrixX2d& uv, const std::vector<Eigen::Matrix2d>& targets) const {
  const std::vector<Eigen::Matrix2d> J = mapJacobians(frames_, F_, uv);
  double e = 0;
  for (Eigen::Index t = 0; t < F_.rows(); ++t) e += frames_.area(t) * (J[std::size_t(t)] - targets[std::size_t(t)]).squaredNorm();
  return e;
}

Eigen::MatrixX2d FlatSystem::project(const Eigen::MatrixX2d& uv) const {
  Eigen::MatrixX2d out(nv_, 2);
  for (int a = 0; a < 2; ++a) {
    const auto& e = elim_[std::size_t(a)];
    out.col(a) = e.expand(e.restrictToFree(uv.col(a)), d_[std::size_t(a)]);
  }
  return out;
}

}  // namespace recto::param::detail
