#include "recto/restore/restore_metrics.h"

#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "recto/mesh/mesh_io.h"
#include "recto/param/lscm.h"
#include "recto/param/poisson.h"
#include "recto/restore/flat_raster.h"

namespace recto::restore {
namespace fs = std::filesystem;

namespace {

/// Decodes the first UTF-8 code point of s.
char32_t firstCodePoint(const std::string& s) {
  if (s.empty()) return 0;
  const auto b = static_cast<unsigned char>(s[0]);
  if (b < 0x80) return b;
  int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : 1;
  char32_t c = b & (0x3F >> extra);
  for (int i = 1; i <= extra && i < int(s.size()); ++i) c = (c << 6) | (static_cast<unsigned char>(s[std::size_t(i)]) & 0x3F);
  return c;
}

Eigen::MatrixX2d pageFrame(const Eigen::MatrixX2d& uv) {
  Eigen::MatrixX2d p = uv;
  p.col(1) = -p.col(1);
  return p;
}

}  // namespace

bool isXHeightLetter(char32_t c) {
  static const std::u32string letters = U"acemnorsuvwxz";
  return letters.find(c) != std::u32string::npos;
}

Result<SyntheticTruth> readSyntheticTruth(const fs::path& truthFolder) {
  auto mesh = mesh::readPly(truthFolder / "mesh.ply");
  if (!mesh) return mesh.error();
  const auto fx = mesh->vertexScalars.find("flat_x"), fy = mesh->vertexScalars.find("flat_y");
  if (fx == mesh->vertexScalars.end() || fy == mesh->vertexScalars.end()) {
    return Error{ErrorCode::BadInput, (truthFolder / "mesh.ply").string() + ": no flat_x / flat_y vertex properties"};
  }
  SyntheticTruth truth;
  truth.flat.resize(mesh->V.rows(), 2);
  truth.flat.col(0) = fx->second;
  truth.flat.col(1) = fy->second;
  const fs::path pagePath = truthFolder / "page.json";
  std::ifstream in(pagePath);
  if (!in) return Error{ErrorCode::NotFound, pagePath.string() + ": cannot open"};
  try {
    const auto j = nlohmann::json::parse(in);
    truth.xHeightMm = j.at("x_height_mm").get<double>();
    truth.lineSpacingMm = j.at("line_spacing_mm").get<double>();
    const auto page = j.at("page_mm");
    truth.pageWidthMm = page.at(2).get<double>() - page.at(0).get<double>();
    truth.pageHeightMm = page.at(3).get<double>() - page.at(1).get<double>();
    const auto block = j.at("text_block_mm");
    for (int k = 0; k < 4; ++k) truth.textBlockMm[k] = block.at(std::size_t(k)).get<double>();
    std::vector<int> lineIndex;
    for (const auto& l : j.at("lines")) {
      if (l.at("kind").get<std::string>() != "text") continue;
      std::vector<Eigen::Vector2d> pts;
      for (const auto& p : l.at("baseline_mm")) pts.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
      truth.baselines.push_back(std::move(pts));
    }
    for (const auto& g : j.at("glyphs")) {
      TruthGlyph t;
      t.character = firstCodePoint(g.at("char").get<std::string>());
      t.line = g.at("line").get<int>();
      const auto b = g.at("box_mm");
      t.minMm = {b.at(0).get<double>(), b.at(1).get<double>()};
      t.maxMm = {b.at(2).get<double>(), b.at(3).get<double>()};
      truth.glyphs.push_back(t);
    }
  } catch (const nlohmann::json::exception& e) {
    return Error{ErrorCode::BadInput, pagePath.string() + ": " + e.what()};
  }
  return truth;
}

FlatLocator::FlatLocator(const Eigen::MatrixX2d& uv, const Eigen::MatrixX3i& F) : uv_(uv), F_(F) {
  RECTO_CHECK(uv.rows() > 0 && F.rows() > 0, "FlatLocator of an empty map");
  lo_ = uv.colwise().minCoeff().transpose();
  const Eigen::Vector2d hi = uv.colwise().maxCoeff().transpose();
  double edge = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) edge += (uv.row(F(t, 1)) - uv.row(F(t, 0))).norm();
  cell_ = std::max(1e-9, 2.0 * edge / double(F.rows()));
  nx_ = std::max(1, int(std::ceil((hi.x() - lo_.x()) / cell_)) + 1);
  ny_ = std::max(1, int(std::ceil((hi.y() - lo_.y()) / cell_)) + 1);
  bins_.assign(std::size_t(nx_) * std::size_t(ny_), {});
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    Eigen::Vector2d a = uv.row(F(t, 0)).transpose(), b = a;
    for (int c = 1; c < 3; ++c) {
      a = a.cwiseMin(uv.row(F(t, c)).transpose());
      b = b.cwiseMax(uv.row(F(t, c)).transpose());
    }
    const int x0 = int((a.x() - lo_.x()) / cell_), x1 = int((b.x() - lo_.x()) / cell_);
    const int y0 = int((a.y() - lo_.y()) / cell_), y1 = int((b.y() - lo_.y()) / cell_);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) bins_[std::size_t(y) * std::size_t(nx_) + std::size_t(x)].push_back(int(t));
    }
  }
}

std::optional<SurfacePoint> FlatLocator::locate(const Eigen::Vector2d& p) const {
  const int x = int(std::floor((p.x() - lo_.x()) / cell_)), y = int(std::floor((p.y() - lo_.y()) / cell_));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return std::nullopt;
  for (int t : bins_[std::size_t(y) * std::size_t(nx_) + std::size_t(x)]) {
    const Eigen::Vector2d a = uv_.row(F_(t, 0)).transpose(), b = uv_.row(F_(t, 1)).transpose(),
                          c = uv_.row(F_(t, 2)).transpose();
    Eigen::Matrix2d M;
    M << b - a, c - a;
    const double det = M.determinant();
    if (std::abs(det) < 1e-300) continue;
    const Eigen::Vector2d w = M.inverse() * (p - a);
    const double eps = -1e-9;
    if (w.x() >= eps && w.y() >= eps && w.x() + w.y() <= 1 - eps) {
      SurfacePoint s;
      s.face = t;
      s.barycentric = Eigen::Vector3d(1 - w.x() - w.y(), w.x(), w.y()).cwiseMax(0.0);
      s.barycentric /= s.barycentric.sum();
      return s;
    }
  }
  return std::nullopt;
}

Status TruthConstraintOptions::Check() const {
  if (!(lineStepMm > 0)) return Error{ErrorCode::BadInput, "lineStepMm must be positive"};
  if (maxLetters < 0) return Error{ErrorCode::BadInput, "maxLetters must not be negative"};
  return {};
}

TrueShear trueShear(const Eigen::Vector3d& along, const Eigen::Vector3d& up) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(along.norm() > 0)) return {nan, nan};
  const Eigen::Vector3d d = along.normalized();
  const double a = up.dot(d), beta = (up - a * d).norm();
  if (!(beta > 0)) return {nan, nan};
  return {a / beta, along.norm() / beta};
}

Result<ConstraintSet> constraintsFromTruth(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                           const SyntheticTruth& truth, const TruthConstraintOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  if (truth.flat.rows() != V.rows()) return Error{ErrorCode::BadInput, "the truth has another vertex count than the mesh"};
  const FlatLocator locator(truth.flat, F);
  ConstraintSet set;
  set.nominalXHeightMm = truth.xHeightMm;
  for (std::size_t i = 0; i < truth.baselines.size(); ++i) {
    const auto& b = truth.baselines[i];
    TextLine line;
    line.id = "truth-line-" + std::to_string(i);
    for (std::size_t k = 0; k + 1 < b.size(); ++k) {
      const double len = (b[k + 1] - b[k]).norm();
      const int steps = std::max(1, int(std::ceil(len / options.lineStepMm)));
      for (int s = 0; s < steps || (k + 2 == b.size() && s == steps); ++s) {
        const Eigen::Vector2d p = b[k] + (b[k + 1] - b[k]) * (double(s) / steps);
        if (auto sp = locator.locate(p)) line.points.push_back(*sp);
      }
    }
    if (line.points.size() >= 2) set.lines.push_back(std::move(line));
  }
  std::vector<std::size_t> letters;
  for (std::size_t g = 0; g < truth.glyphs.size(); ++g) {
    if (isXHeightLetter(truth.glyphs[g].character)) letters.push_back(g);
  }
  const std::size_t keepEvery =
      options.maxLetters > 0 ? std::max<std::size_t>(1, (letters.size() + std::size_t(options.maxLetters) - 1) / std::size_t(options.maxLetters))
                             : letters.size() + 1;
  for (std::size_t i = 0; i < letters.size(); i += keepEvery) {
    const TruthGlyph& g = truth.glyphs[letters[i]];
    const auto sp = locator.locate(0.5 * (g.minMm + g.maxMm));
    if (!sp) continue;
    // True deformation D = ∂world/∂page on the face: world edges over page edges.
    const auto f = F.row(sp->face);
    Eigen::Matrix<double, 3, 2> E;
    E << (V.row(f[1]) - V.row(f[0])).transpose(), (V.row(f[2]) - V.row(f[0])).transpose();
    Eigen::Matrix2d P;
    P << (truth.flat.row(f[1]) - truth.flat.row(f[0])).transpose(), (truth.flat.row(f[2]) - truth.flat.row(f[0])).transpose();
    if (std::abs(P.determinant()) < 1e-12) continue;
    const Eigen::Matrix<double, 3, 2> D = E * P.inverse();
    ScaleSample s;
    s.id = "truth-letter-" + std::to_string(letters[i]);
    s.kind = ScaleSample::Kind::Letter;
    s.at = *sp;
    s.across = D.col(1).norm();
    s.xHeightMm = truth.xHeightMm * s.across;
    set.scales.push_back(s);
    s.id = "truth-anisotropy-" + std::to_string(letters[i]);
    s.kind = ScaleSample::Kind::Ellipse;
    s.along = D.col(0).norm();
    s.xHeightMm = std::numeric_limits<double>::quiet_NaN();
    set.scales.push_back(s);
    // The shear, as the lean of an upright hand's stems.
    if (const double shear = trueShear(D.col(0), -D.col(1)).shear; std::isfinite(shear)) {
      s.id = "truth-slant-" + std::to_string(letters[i]);
      s.kind = ScaleSample::Kind::Slant;
      s.along = s.across = std::numeric_limits<double>::quiet_NaN();
      s.lean = shear;
      set.scales.push_back(s);
    }
  }
  set.handLean = 0;  // the truth's shear is the whole lean
  return set;
}

Result<RestoreMetrics> measureRestoration(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv, const SyntheticTruth& truth) {
  if (uv.rows() != truth.flat.rows()) return Error{ErrorCode::BadInput, "the map and the truth have different vertex counts"};
  if (!uv.allFinite()) return Error{ErrorCode::BadInput, "the map has non-finite positions"};
  if (!(truth.xHeightMm > 0) || !(truth.pageWidthMm > 0)) return Error{ErrorCode::BadInput, "the truth lacks its x-height or page width"};
  RestoreMetrics m;
  m.flipped = param::countFlipped(F, uv);
  const Eigen::MatrixX2d page = pageFrame(uv);
  const Eigen::Matrix3d S = Eigen::umeyama(page.transpose(), truth.flat.transpose(), true);
  const Eigen::Matrix2d A = S.topLeftCorner<2, 2>();
  const Eigen::Vector2d shift = S.topRightCorner<2, 1>();
  m.similarityScale = std::sqrt(std::abs(A.determinant()));
  const auto align = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d { return A * p + shift; };
  double se = 0;
  for (Eigen::Index i = 0; i < uv.rows(); ++i) se += (align(page.row(i).transpose()) - truth.flat.row(i).transpose()).squaredNorm();
  m.rmsErrorMm = std::sqrt(se / double(uv.rows()));
  m.rmsErrorPercentWidth = 100.0 * m.rmsErrorMm / truth.pageWidthMm;
  // The text block on its own alignment: what the writing measures, unaffected by how the
  // unwritten margins were extrapolated.
  std::vector<Eigen::Index> inBlock;
  for (Eigen::Index i = 0; i < uv.rows(); ++i) {
    const Eigen::Vector2d t = truth.flat.row(i).transpose();
    if (t.x() >= truth.textBlockMm[0] && t.y() >= truth.textBlockMm[1] && t.x() <= truth.textBlockMm[2] &&
        t.y() <= truth.textBlockMm[3]) {
      inBlock.push_back(i);
    }
  }
  m.textBlockRmsErrorMm = std::numeric_limits<double>::quiet_NaN();
  if (inBlock.size() >= 3) {
    Eigen::MatrixXd src(2, Eigen::Index(inBlock.size())), dst(2, Eigen::Index(inBlock.size()));
    for (std::size_t k = 0; k < inBlock.size(); ++k) {
      src.col(Eigen::Index(k)) = page.row(inBlock[k]).transpose();
      dst.col(Eigen::Index(k)) = truth.flat.row(inBlock[k]).transpose();
    }
    const Eigen::MatrixXd B = Eigen::umeyama(src, dst, true);
    const Eigen::MatrixXd moved = (B.topLeftCorner(2, 2) * src).colwise() + B.topRightCorner(2, 1).col(0);
    m.textBlockRmsErrorMm = std::sqrt((moved - dst).colwise().squaredNorm().mean());
  }
  m.textBlockRmsErrorPercentWidth = 100.0 * m.textBlockRmsErrorMm / truth.pageWidthMm;

  const FlatLocator locator(truth.flat, F);
  const auto restored = [&](const Eigen::Vector2d& truePage) -> std::optional<Eigen::Vector2d> {
    const auto sp = locator.locate(truePage);
    if (!sp) return std::nullopt;
    return align(flatPosition(*sp, F, page));
  };
  // Baselines: points every x-height along each true baseline.
  double sumSq = 0;
  std::vector<double> angles;
  for (const auto& b : truth.baselines) {
    std::vector<Eigen::Vector2d> pts;
    for (std::size_t k = 0; k + 1 < b.size(); ++k) {
      const int steps = std::max(1, int(std::ceil((b[k + 1] - b[k]).norm() / truth.xHeightMm)));
      for (int s = 0; s < steps; ++s) {
        if (auto p = restored(b[k] + (b[k + 1] - b[k]) * (double(s) / steps))) pts.push_back(*p);
      }
    }
    if (pts.size() < 3) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= double(pts.size());
    Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
    for (const auto& p : pts) C += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(C);
    const Eigen::Vector2d normal = eig.eigenvectors().col(0);
    Eigen::Vector2d dir = eig.eigenvectors().col(1);
    if (dir.x() < 0) dir = -dir;
    double lineSq = 0;
    for (const auto& p : pts) lineSq += std::pow(normal.dot(p - mean), 2);
    sumSq += lineSq;
    m.baselinePoints += int(pts.size());
    m.worstBaselineXHeight = std::max(m.worstBaselineXHeight, std::sqrt(lineSq / double(pts.size())) / truth.xHeightMm);
    angles.push_back(std::atan2(dir.y(), dir.x()));
    ++m.baselines;
  }
  if (m.baselines == 0) return Error{ErrorCode::BadInput, "no true baseline lies on the mesh"};
  m.baselineRmsXHeight = std::sqrt(sumSq / double(m.baselinePoints)) / truth.xHeightMm;
  double meanAngle = 0;
  for (double a : angles) meanAngle += a;
  meanAngle /= double(angles.size());
  double angleSq = 0;
  for (double a : angles) angleSq += std::pow(a - meanAngle, 2);
  m.parallelismDeg = std::sqrt(angleSq / double(angles.size())) * 180.0 / M_PI;
  // x-height letters: restored height of the box's vertical mid-line over its true height.
  std::vector<double> ratios;
  for (const auto& g : truth.glyphs) {
    if (!isXHeightLetter(g.character)) continue;
    const double xc = 0.5 * (g.minMm.x() + g.maxMm.x());
    const auto top = restored({xc, g.minMm.y()}), bottom = restored({xc, g.maxMm.y()});
    const double trueHeight = g.maxMm.y() - g.minMm.y();
    if (!top || !bottom || !(trueHeight > 0)) continue;
    ratios.push_back((*bottom - *top).norm() / trueHeight);
  }
  m.glyphs = int(ratios.size());
  if (!ratios.empty()) {
    double mean = 0, sq = 0;
    for (double r : ratios) mean += r;
    mean /= double(ratios.size());
    for (double r : ratios) sq += (r - mean) * (r - mean);
    m.xHeightCv = std::sqrt(sq / double(ratios.size())) / mean;
  }
  return m;
}

Result<RestoreMetrics> measureLscm(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const SyntheticTruth& truth,
                                   Eigen::MatrixX2d* uv) {
  param::LscmOptions options;
  options.topology = param::LscmTopology::ConnectedWithBoundary;
  auto flat = param::lscm(V, F, options);
  if (!flat) return flat.error();
  if (uv != nullptr) *uv = flat->uv;
  return measureRestoration(F, flat->uv, truth);
}

}  // namespace recto::restore
