#include "constraint_elimination.h"

#include <cmath>
#include <map>
#include <string>

namespace recto::param::detail {
namespace {

using Combo = std::map<int, double>;

void axpy(Combo& target, double a, const Combo& x) {
  for (const auto& [k, v] : x) target[k] += a * v;
}

void prune(Combo& c, double eps) {
  for (auto it = c.begin(); it != c.end();) it = std::abs(it->second) <= eps ? c.erase(it) : std::next(it);
}

}  // namespace

void ConstraintElimination::build(int n, const std::vector<SparseRow>& rows) {
  n_ = n;
  rowCount_ = int(rows.size());
  original_ = rows;
  struct PivotRow {
    int var;
    Combo coef;   // free-variable coefficients (pivot's own coefficient is 1, not stored)
    Combo combo;  // combination of original rows giving the rhs
  };
  std::vector<PivotRow> pivots;
  std::vector<int> pivotOf(std::size_t(n), -1);
  redundant_.clear();
  for (int r = 0; r < int(rows.size()); ++r) {
    Combo coef, combo{{r, 1.0}};
    double scale = 0;
    for (const auto& [var, c] : rows[std::size_t(r)].terms) {
      RECTO_CHECK(var >= 0 && var < n, "constraint variable out of range");
      coef[var] += c;
      scale = std::max(scale, std::abs(c));
    }
    std::vector<std::pair<int, double>> hits;
    for (const auto& [var, c] : coef) {
      if (pivotOf[std::size_t(var)] >= 0) hits.emplace_back(var, c);
    }
    for (const auto& [var, c] : hits) {
      const PivotRow& p = pivots[std::size_t(pivotOf[std::size_t(var)])];
      coef.erase(var);
      axpy(coef, -c, p.coef);
      axpy(combo, -c, p.combo);
    }
    prune(coef, 1e-14 * std::max(scale, 1.0));
    int best = -1;
    double bestAbs = 0;
    for (const auto& [var, c] : coef) {
      if (std::abs(c) > bestAbs) bestAbs = std::abs(c), best = var;
    }
    if (best < 0 || bestAbs <= 1e-10 * std::max(scale, 1e-300)) {
      prune(combo, 1e-14);
      redundant_.emplace_back(combo.begin(), combo.end());
      continue;
    }
    const double a = coef[best];
    coef.erase(best);
    for (auto& [k, v] : coef) v /= a;
    for (auto& [k, v] : combo) v /= a;
    // Keep the pivot rows reduced: no pivot variable appears in another pivot row.
    for (PivotRow& q : pivots) {
      auto it = q.coef.find(best);
      if (it == q.coef.end()) continue;
      const double c = it->second;
      q.coef.erase(it);
      axpy(q.coef, -c, coef);
      axpy(q.combo, -c, combo);
      prune(q.coef, 1e-15);
    }
    pivotOf[std::size_t(best)] = int(pivots.size());
    pivots.push_back({best, std::move(coef), std::move(combo)});
  }
  freeVars_.clear();
  freeIndex_.assign(std::size_t(n), -1);
  for (int v = 0; v < n; ++v) {
    if (pivotOf[std::size_t(v)] < 0) {
      freeIndex_[std::size_t(v)] = int(freeVars_.size());
      freeVars_.push_back(v);
    }
  }
  pivotVars_.clear();
  pivotRhs_.clear();
  nRows_.assign(std::size_t(n), {});
  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(std::size_t(n) + pivots.size() * 8);
  for (int v : freeVars_) {
    nRows_[std::size_t(v)].emplace_back(freeIndex_[std::size_t(v)], 1.0);
    trip.emplace_back(v, freeIndex_[std::size_t(v)], 1.0);
  }
  for (const PivotRow& p : pivots) {
    pivotVars_.push_back(p.var);
    pivotRhs_.emplace_back(p.combo.begin(), p.combo.end());
    for (const auto& [var, c] : p.coef) {
      const int fi = freeIndex_[std::size_t(var)];
      RECTO_CHECK(fi >= 0, "pivot row refers to a pivot variable");
      nRows_[std::size_t(p.var)].emplace_back(fi, -c);
      trip.emplace_back(p.var, fi, -c);
    }
  }
  N_.resize(n, Eigen::Index(freeVars_.size()));
  N_.setFromTriplets(trip.begin(), trip.end());
  N_.makeCompressed();
}

Status ConstraintElimination::consistent(const Eigen::VectorXd& d, double tolerance) const {
  RECTO_CHECK(d.size() == rowCount_, "constraint rhs has the wrong size");
  const double scale = std::max(1.0, d.cwiseAbs().maxCoeff() * (d.size() > 0));
  for (const auto& combo : redundant_) {
    double r = 0;
    for (const auto& [k, c] : combo) r += c * d(k);
    if (!(std::abs(r) <= tolerance * scale)) {
      return Error{ErrorCode::BadInput, "the constraints conflict (e.g. two pins on one text line at different "
                                        "heights, or a point pinned to two places)"};
    }
  }
  return {};
}

Eigen::VectorXd ConstraintElimination::particular(const Eigen::VectorXd& d) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n_);
  for (std::size_t i = 0; i < pivotVars_.size(); ++i) {
    double value = 0;
    for (const auto& [k, c] : pivotRhs_[i]) value += c * d(k);
    x(pivotVars_[i]) = value;
  }
  return x;
}

Eigen::VectorXd ConstraintElimination::expand(const Eigen::VectorXd& y, const Eigen::VectorXd& d) const {
  Eigen::VectorXd x = particular(d);
  for (int v = 0; v < n_; ++v) {
    const int fi = freeIndex_[std::size_t(v)];
    if (fi >= 0) {
      x(v) = y(fi);
    }
  }
  for (int p : pivotVars_) {
    for (const auto& [fi, c] : nRows_[std::size_t(p)]) x(p) += c * y(fi);
  }
  return x;
}

Eigen::VectorXd ConstraintElimination::restrictToFree(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y(Eigen::Index(freeVars_.size()));
  for (std::size_t i = 0; i < freeVars_.size(); ++i) y(Eigen::Index(i)) = x(freeVars_[i]);
  return y;
}

Eigen::VectorXd ConstraintElimination::apply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd r(rowCount_);
  for (int i = 0; i < rowCount_; ++i) {
    double s = 0;
    for (const auto& [var, c] : original_[std::size_t(i)].terms) s += c * x(var);
    r(i) = s;
  }
  return r;
}

Status constraintRows(const FlatConstraints& constraints, const Eigen::MatrixX3i& F, FlatAxis axis,
                      std::vector<SparseRow>& rows, std::vector<double>& rhs) {
  auto checkPoint = [&](const SurfacePoint& p) -> Status {
    if (p.face < 0 || p.face >= F.rows()) {
      return Error{ErrorCode::BadInput, "a constraint point refers to face " + std::to_string(p.face) + " of " +
                                            std::to_string(F.rows())};
    }
    if (!p.barycentric.allFinite() || std::abs(p.barycentric.sum() - 1.0) > 1e-6 ||
        p.barycentric.minCoeff() < -1e-9) {
      return Error{ErrorCode::BadInput, "a constraint point on face " + std::to_string(p.face) +
                                            " has barycentric weights that are not in [0,1] summing to 1"};
    }
    return {};
  };
  auto addPoint = [&](SparseRow& row, const SurfacePoint& p, double sign) {
    for (int c = 0; c < 3; ++c) row.terms.emplace_back(F(p.face, c), sign * p.barycentric(c));
  };
  const auto& sets = axis == FlatAxis::U ? constraints.sameU : constraints.sameV;
  for (const auto& set : sets) {
    if (set.size() < 2) return Error{ErrorCode::BadInput, "a line or margin constraint needs at least two points"};
    for (const auto& p : set) {
      if (auto s = checkPoint(p); !s) return s;
    }
    for (std::size_t i = 1; i < set.size(); ++i) {
      SparseRow row;
      addPoint(row, set[i], 1.0);
      addPoint(row, set[0], -1.0);
      rows.push_back(std::move(row));
      rhs.push_back(0.0);
    }
  }
  for (const auto& pin : constraints.pinned) {
    if (auto s = checkPoint(pin.point); !s) return s;
    if (!pin.uv.allFinite()) return Error{ErrorCode::BadInput, "a pinned point has a non-finite position"};
    SparseRow row;
    addPoint(row, pin.point, 1.0);
    rows.push_back(std::move(row));
    rhs.push_back(pin.uv(int(axis)));
  }
  return {};
}

}  // namespace recto::param::detail
