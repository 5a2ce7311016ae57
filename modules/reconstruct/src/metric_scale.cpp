#include "recto/reconstruct/metric_scale.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/mcc.hpp>

#include "checker_corners_cv.h"
#include "recto/core/log.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;
namespace {

double reprojectionRms(const std::vector<const Camera*>& cameras, const std::vector<Eigen::Vector2d>& pixels,
                       const Eigen::Vector3d& X) {
  double sum = 0;
  for (std::size_t i = 0; i < cameras.size(); ++i) sum += (cameras[i]->project(X) - pixels[i]).squaredNorm();
  return std::sqrt(sum / double(cameras.size()));
}

// Triangulates the four corners from the views in `use` with the given corner shifts; returns
// the worst per-view RMS reprojection error (pixels), or infinity when triangulation fails.
struct CornerFit {
  std::array<Eigen::Vector3d, 4> corners;
  std::vector<double> viewRms;  // per used view
  double rms = 0;
  bool ok = false;
};

CornerFit fitCorners(const SparseModel& model, const std::vector<CheckerObservation>& obs, const std::vector<int>& use,
                     const std::vector<int>& shift) {
  CornerFit fit;
  fit.viewRms.assign(use.size(), 0.0);
  double total = 0;
  for (int c = 0; c < 4; ++c) {
    std::vector<const Camera*> cams;
    std::vector<Eigen::Vector2d> px;
    for (int v : use) {
      cams.push_back(&model.cameras[std::size_t(obs[std::size_t(v)].cameraIndex)]);
      px.push_back(obs[std::size_t(v)].corners[std::size_t((c + shift[std::size_t(v)]) % 4)]);
    }
    auto X = triangulatePoint(cams, px);
    if (!X) return fit;
    fit.corners[std::size_t(c)] = *X;
    for (std::size_t i = 0; i < cams.size(); ++i) {
      const double e = (cams[i]->project(*X) - px[i]).squaredNorm();
      fit.viewRms[i] += e / 4.0;
      total += e;
    }
  }
  for (double& r : fit.viewRms) r = std::sqrt(r);
  fit.rms = std::sqrt(total / (4.0 * double(use.size())));
  fit.ok = true;
  return fit;
}

// mm per unit from the six corner-to-corner distances (least squares), and their spread.
struct PairScale {
  double scale = 0;
  double sigma = 0;  // standard error of the mean of the six estimates
};

PairScale pairScale(const std::array<Eigen::Vector3d, 4>& X, double pitchMm) {
  const double W = kCheckerBoxWidthPitches * pitchMm, H = kCheckerBoxHeightPitches * pitchMm;
  const double D = std::hypot(W, H);
  const std::array<std::array<int, 2>, 6> pairs = {{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 3}}};
  const std::array<double, 6> known = {W, H, W, H, D, D};
  double num = 0, den = 0;
  std::array<double, 6> each{};
  for (std::size_t k = 0; k < 6; ++k) {
    const double m = (X[std::size_t(pairs[k][0])] - X[std::size_t(pairs[k][1])]).norm();
    num += known[k] * m;
    den += m * m;
    each[k] = m > 0 ? known[k] / m : 0.0;
  }
  PairScale out;
  if (den <= 0) return out;
  out.scale = num / den;
  double var = 0;
  for (double e : each) var += (e - out.scale) * (e - out.scale);
  out.sigma = std::sqrt(var / 5.0) / std::sqrt(6.0);
  return out;
}

}  // namespace

Status CheckerScaleOptions::Check() const {
  if (auto s = grid.Check(); !s) return s;
  if (maxImages < 0) return Error{ErrorCode::BadInput, "CheckerScaleOptions.maxImages must not be negative"};
  if (detectionMaxSide < 200) return Error{ErrorCode::BadInput, "CheckerScaleOptions.detectionMaxSide must be at least 200"};
  if (!(maxReprojectionErrorPx > 0)) {
    return Error{ErrorCode::BadInput, "CheckerScaleOptions.maxReprojectionErrorPx must be positive"};
  }
  if (minViews < 2) return Error{ErrorCode::BadInput, "CheckerScaleOptions.minViews must be at least 2"};
  return {};
}

Result<Eigen::Vector3d> triangulatePoint(const std::vector<const Camera*>& cameras,
                                         const std::vector<Eigen::Vector2d>& pixels, double* rmsPx) {
  RECTO_CHECK(cameras.size() == pixels.size(), "triangulatePoint: one pixel per camera");
  if (cameras.size() < 2) return Error{ErrorCode::BadInput, "triangulation needs at least two views"};
  Eigen::MatrixXd A(2 * cameras.size(), 4);
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    Eigen::Matrix<double, 3, 4> P;
    P.leftCols<3>() = cameras[i]->R();
    P.col(3) = cameras[i]->translation;
    const Eigen::Vector2d x = cameras[i]->intrinsics.normalisedRay(pixels[i]);
    A.row(Eigen::Index(2 * i)) = x.x() * P.row(2) - P.row(0);
    A.row(Eigen::Index(2 * i + 1)) = x.y() * P.row(2) - P.row(1);
  }
  // Rows normalised so that every view weighs the same in the algebraic error.
  for (Eigen::Index r = 0; r < A.rows(); ++r) A.row(r).normalize();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d h = svd.matrixV().col(3);
  const Eigen::VectorXd sv = svd.singularValues();
  if (std::abs(h(3)) < 1e-12 || sv(2) < 1e-9 * sv(0)) {
    return Error{ErrorCode::BadInput, "the views have no baseline for triangulation"};
  }
  Eigen::Vector3d X = h.head<3>() / h(3);
  // Gauss–Newton on the reprojection error through the full camera model.
  for (int it = 0; it < 10; ++it) {
    Eigen::VectorXd r(2 * cameras.size());
    Eigen::MatrixXd J(2 * cameras.size(), 3);
    const double step = 1e-6 * std::max(1.0, X.norm());
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      const Eigen::Vector2d p = cameras[i]->project(X);
      r.segment<2>(Eigen::Index(2 * i)) = p - pixels[i];
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d Xk = X;
        Xk(k) += step;
        J.block<2, 1>(Eigen::Index(2 * i), k) = (cameras[i]->project(Xk) - p) / step;
      }
    }
    const Eigen::Vector3d dx = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
    if (!dx.allFinite()) break;
    X += dx;
    if (dx.norm() < 1e-12 * std::max(1.0, X.norm())) break;
  }
  for (const Camera* c : cameras) {
    bool inFront = false;
    (void)c->project(X, &inFront);
    if (!inFront) return Error{ErrorCode::BadInput, "the triangulated point lies behind camera " + c->imageName};
  }
  if (rmsPx != nullptr) *rmsPx = reprojectionRms(cameras, pixels, X);
  return X;
}

Result<std::vector<CheckerObservation>> detectColourChecker(const SparseModel& model, const fs::path& imageFolder,
                                                            const CheckerScaleOptions& options,
                                                            const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  std::error_code ec;
  if (!fs::is_directory(imageFolder, ec)) return Error{ErrorCode::NotFound, "no image folder " + imageFolder.string()};
  if (model.cameras.empty()) return Error{ErrorCode::BadInput, "the model has no cameras"};
  // Overview photographs show the whole card; they stand farthest from the scene.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  if (!model.points.empty()) {
    for (const auto& p : model.points) centre += p.position;
    centre /= double(model.points.size());
  } else {
    for (const auto& c : model.cameras) centre += c.centre();
    centre /= double(model.cameras.size());
  }
  std::vector<int> order(model.cameras.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return (model.cameras[std::size_t(a)].centre() - centre).norm() > (model.cameras[std::size_t(b)].centre() - centre).norm();
  });
  if (options.maxImages > 0 && int(order.size()) > options.maxImages) order.resize(std::size_t(options.maxImages));

  std::vector<CheckerObservation> found;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "colour checker detection cancelled"};
    context.progress(double(k) / double(order.size()), "colour checker detection");
    const Camera& cam = model.cameras[std::size_t(order[k])];
    const fs::path file = imageFolder / cam.imageName;
    if (!fs::exists(file, ec)) return Error{ErrorCode::NotFound, "photograph " + file.string() + " is missing"};
    cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (image.empty()) return Error{ErrorCode::Io, "cannot read photograph " + file.string()};
    const double factor =
        std::min(1.0, double(options.detectionMaxSide) / double(std::max(image.cols, image.rows)));
    cv::Mat small = image;
    if (factor < 1.0) cv::resize(image, small, cv::Size(), factor, factor, cv::INTER_AREA);
    auto detector = cv::mcc::CCheckerDetector::create();
    if (!detector->process(small, cv::mcc::MCC24, 1)) continue;
    auto best = detector->getBestColorChecker();
    if (!best) continue;
    const std::vector<cv::Point2f> box = best->getBox();
    if (box.size() != 4) continue;
    CheckerObservation o;
    o.cameraIndex = order[k];
    o.cost = best->getCost();
    // OpenCV puts pixel centres at integers, COLMAP at +0.5.
    const double sx = double(image.cols) / double(small.cols), sy = double(image.rows) / double(small.rows);
    for (int i = 0; i < 4; ++i) {
      o.corners[std::size_t(i)] = Eigen::Vector2d((box[std::size_t(i)].x + 0.5) * sx, (box[std::size_t(i)].y + 0.5) * sy);
    }
    if (options.refineCorners) {
      cv::Mat grey;
      cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
      if (auto refined = detail::refineCheckerCorners(grey, o.corners, options.grid, &cam.intrinsics)) {
        o.corners = refined->corners;
        o.refined = true;
      } else {
        log::warning("reconstruct", cam.imageName + ": " + refined.error().message + "; mcc's corners kept");
      }
    }
    found.push_back(o);
  }
  context.progress(1.0, "colour checker detection");
  if (found.empty()) {
    return Error{ErrorCode::NotFound, "no colour checker found in " + std::to_string(order.size()) +
                                          " photographs of " + imageFolder.string() +
                                          "; photograph a 24-patch card beside the sheet or give two points a known "
                                          "distance apart"};
  }
  log::info("reconstruct", "colour checker found in " + std::to_string(found.size()) + " of " +
                               std::to_string(order.size()) + " photographs");
  return found;
}

Result<MetricScale> scaleFromCheckerObservations(const SparseModel& model,
                                                 const std::vector<CheckerObservation>& observations,
                                                 const CheckerScaleOptions& options) {
  if (auto s = options.Check(); !s) return s.error();
  for (const auto& o : observations) {
    RECTO_CHECK(o.cameraIndex >= 0 && std::size_t(o.cameraIndex) < model.cameras.size(),
                "CheckerObservation.cameraIndex out of range");
  }
  const int n = int(observations.size());
  if (n < options.minViews) {
    return Error{ErrorCode::BadInput, "the colour checker was found in " + std::to_string(n) +
                                          " photographs; triangulating it needs " + std::to_string(options.minViews)};
  }
  // Order views by detection cost; grow the set greedily, each new view taking the corner
  // order (mcc may report the card turned) that reprojects best with those already in.
  std::vector<int> byCost(static_cast<std::size_t>(n));
  std::iota(byCost.begin(), byCost.end(), 0);
  std::stable_sort(byCost.begin(), byCost.end(),
                   [&](int a, int b) { return observations[std::size_t(a)].cost < observations[std::size_t(b)].cost; });
  std::vector<int> shift(std::size_t(n), 0);
  std::vector<int> use;
  // Seed pair: the best view with the first partner that triangulates consistently.
  for (std::size_t j = 1; j < byCost.size() && use.empty(); ++j) {
    double bestRms = std::numeric_limits<double>::infinity();
    int bestShift = 0;
    for (int s = 0; s < 4; ++s) {
      shift[std::size_t(byCost[j])] = s;
      auto fit = fitCorners(model, observations, {byCost[0], byCost[j]}, shift);
      if (fit.ok && fit.rms < bestRms) bestRms = fit.rms, bestShift = s;
    }
    shift[std::size_t(byCost[j])] = bestShift;
    if (bestRms <= options.maxReprojectionErrorPx) use = {byCost[0], byCost[j]};
  }
  if (use.empty()) {
    return Error{ErrorCode::BadInput, "the colour checker's corners do not triangulate consistently in any two of " +
                                          std::to_string(n) + " photographs (are the cameras from this model?)"};
  }
  for (int v : byCost) {
    if (std::find(use.begin(), use.end(), v) != use.end()) continue;
    double bestRms = std::numeric_limits<double>::infinity();
    int bestShift = 0;
    for (int s = 0; s < 4; ++s) {
      shift[std::size_t(v)] = s;
      std::vector<int> trial = use;
      trial.push_back(v);
      auto fit = fitCorners(model, observations, trial, shift);
      if (fit.ok && fit.viewRms.back() < bestRms) bestRms = fit.viewRms.back(), bestShift = s;
    }
    shift[std::size_t(v)] = bestShift;
    if (bestRms <= options.maxReprojectionErrorPx) use.push_back(v);
  }
  if (int(use.size()) < options.minViews) {
    return Error{ErrorCode::BadInput, "only " + std::to_string(use.size()) +
                                          " photographs agree on the colour checker's position; need " +
                                          std::to_string(options.minViews)};
  }
  const CornerFit fit = fitCorners(model, observations, use, shift);
  if (!fit.ok) return Error{ErrorCode::BadInput, "the colour checker's corners cannot be triangulated"};
  const PairScale all = pairScale(fit.corners, options.grid.pitchMm);
  if (!(all.scale > 0) || !std::isfinite(all.scale)) {
    return Error{ErrorCode::BadInput, "the triangulated colour checker is degenerate"};
  }
  // Jackknife over the views: how much the answer depends on any one photograph.
  double jackVar = 0;
  if (use.size() >= 3) {
    std::vector<double> s;
    for (std::size_t drop = 0; drop < use.size(); ++drop) {
      std::vector<int> sub;
      for (std::size_t i = 0; i < use.size(); ++i) {
        if (i != drop) sub.push_back(use[i]);
      }
      auto f = fitCorners(model, observations, sub, shift);
      if (f.ok) s.push_back(pairScale(f.corners, options.grid.pitchMm).scale);
    }
    if (s.size() >= 2) {
      const double mean = std::accumulate(s.begin(), s.end(), 0.0) / double(s.size());
      for (double v : s) jackVar += (v - mean) * (v - mean);
      jackVar *= double(s.size() - 1) / double(s.size());
    }
  }
  MetricScale out;
  out.method = "colour checker";
  out.mmPerUnit = all.scale;
  out.relativeUncertainty = std::sqrt(all.sigma * all.sigma + jackVar) / all.scale;
  out.views = int(use.size());
  for (int v : use) out.refinedViews += observations[std::size_t(v)].refined ? 1 : 0;
  out.rmsReprojectionPx = fit.rms;
  out.checkerCorners = fit.corners;
  log::info("reconstruct", "metric scale " + std::to_string(out.mmPerUnit) + " mm/unit ± " +
                               std::to_string(100 * out.relativeUncertainty) + " % from the colour checker in " +
                               std::to_string(out.views) + " photographs");
  return out;
}

Result<MetricScale> scaleFromColourChecker(const SparseModel& model, const fs::path& imageFolder,
                                           const CheckerScaleOptions& options, const JobContext& context) {
  auto observations = detectColourChecker(model, imageFolder, options, context);
  if (!observations) return observations.error();
  return scaleFromCheckerObservations(model, *observations, options);
}

Result<MetricScale> scaleFromKnownDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double distanceMm,
                                           double distanceUncertaintyMm) {
  if (!(distanceMm > 0) || !std::isfinite(distanceMm)) {
    return Error{ErrorCode::BadInput, "the known distance must be a positive number of millimetres"};
  }
  if (!(distanceUncertaintyMm >= 0)) return Error{ErrorCode::BadInput, "the distance's uncertainty must not be negative"};
  if (!a.allFinite() || !b.allFinite()) return Error{ErrorCode::BadInput, "the two points must be finite"};
  const double d = (a - b).norm();
  if (!(d > 1e-12 * std::max({1.0, a.norm(), b.norm()}))) {
    return Error{ErrorCode::BadInput, "the two points coincide; pick two points a known distance apart"};
  }
  MetricScale out;
  out.method = "two points";
  out.mmPerUnit = distanceMm / d;
  out.relativeUncertainty = distanceUncertaintyMm / distanceMm;
  out.checkerCorners.fill(Eigen::Vector3d::Zero());
  return out;
}

Similarity metricFrame(double mmPerUnit, const Eigen::Vector3d& tableNormal, double tableOffset) {
  RECTO_CHECK(mmPerUnit > 0, "metricFrame: mmPerUnit must be positive");
  Similarity s;
  s.scale = mmPerUnit;
  const double len = tableNormal.norm();
  if (len > 0) {
    const Eigen::Vector3d n = tableNormal / len;
    s.rotation = Eigen::Quaterniond::FromTwoVectors(n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // A point on the plane, x0 = −d·n/|n|², must land at z = 0.
    const Eigen::Vector3d x0 = -(tableOffset / len) * n;
    s.translation = Eigen::Vector3d(0, 0, -(s.scale * (s.rotation * x0)).z());
  }
  return s;
}

void applySimilarity(const Similarity& s, mesh::TriangleMesh& mesh) {
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) mesh.V.row(i) = s.apply(mesh.V.row(i).transpose()).transpose();
  for (Eigen::Index i = 0; i < mesh.N.rows(); ++i) mesh.N.row(i) = (s.rotation * mesh.N.row(i).transpose()).transpose();
}

void applySimilarity(const Similarity& s, SparseModel& model) {
  for (auto& p : model.points) p.position = s.apply(p.position);
  // x_c = R_c X + t_c with X = Rᵀ(X' − t)/s; scaling camera coordinates by s leaves pixels as
  // they are: R_c' = R_c Rᵀ, t_c' = s·t_c − R_c' t.
  for (auto& c : model.cameras) {
    const Eigen::Matrix3d Rc = c.R() * s.rotation.transpose();
    c.translation = s.scale * c.translation - Rc * s.translation;
    c.rotation = Eigen::Quaterniond(Rc).normalized();
  }
}

}  // namespace recto::reconstruct
