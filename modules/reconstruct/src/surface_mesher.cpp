#include "recto/reconstruct/surface_mesher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <unordered_map>
#include <vector>

#include "colmap_child.h"
#include "recto/core/child_process.h"
#include "recto/core/log.h"
#include "recto/mesh/mesh_io.h"
#include "recto/mesh/topology.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;
namespace {

// Points bucketed in a uniform grid: nearest-neighbour and radius queries for trimming.
class PointGrid {
 public:
  PointGrid(const Eigen::MatrixX3d& points, double cell) : points_(points), cell_(cell) {
    origin_ = points.rows() > 0 ? Eigen::Vector3d(points.colwise().minCoeff().transpose()) : Eigen::Vector3d::Zero();
    std::vector<std::pair<std::int64_t, int>> keyed(static_cast<std::size_t>(points.rows()));
    for (Eigen::Index i = 0; i < points.rows(); ++i) keyed[std::size_t(i)] = {key(cellOf(points.row(i).transpose())), int(i)};
    std::sort(keyed.begin(), keyed.end());
    order_.resize(keyed.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) {
      order_[i] = keyed[i].second;
      if (i == 0 || keyed[i].first != keyed[i - 1].first) ranges_[keyed[i].first] = {int(i), int(i)};
      ranges_[keyed[i].first].second = int(i + 1);
    }
  }

  // Index of the nearest point within maxRadius other than `exclude`, or -1; distance in *dist.
  int nearest(const Eigen::Vector3d& p, double maxRadius, double* dist, int exclude = -1) const {
    const Eigen::Vector3i c = cellOf(p);
    const int rings = int(std::ceil(maxRadius / cell_));
    int best = -1;
    double bestD2 = maxRadius * maxRadius;
    for (int r = 0; r <= rings; ++r) {
      // Every point in ring r is at least (r − 1)·cell away.
      if (best >= 0 && double(r - 1) * cell_ > std::sqrt(bestD2)) break;
      forRing(c, r, [&](int i) {
        if (i == exclude) return;
        const double d2 = (points_.row(i).transpose() - p).squaredNorm();
        if (d2 <= bestD2) bestD2 = d2, best = i;
      });
    }
    if (dist != nullptr) *dist = best >= 0 ? std::sqrt(bestD2) : std::numeric_limits<double>::infinity();
    return best;
  }

  // Number of points within radius (capped at `cap`).
  int countWithin(const Eigen::Vector3d& p, double radius, int cap) const {
    const Eigen::Vector3i c = cellOf(p);
    const int rings = int(std::ceil(radius / cell_));
    int n = 0;
    for (int r = 0; r <= rings && n < cap; ++r) {
      forRing(c, r, [&](int i) { n += (points_.row(i).transpose() - p).squaredNorm() <= radius * radius; });
    }
    return n;
  }

 private:
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return ((p - origin_) / cell_).array().floor().cast<int>();
  }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (std::int64_t(c.x() + (1 << 20)) << 42) | (std::int64_t(c.y() + (1 << 20)) << 21) |
           std::int64_t(c.z() + (1 << 20));
  }
  template <typename Fn>
  void forRing(const Eigen::Vector3i& c, int r, Fn&& fn) const {
    for (int dx = -r; dx <= r; ++dx) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dz = -r; dz <= r; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          auto it = ranges_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == ranges_.end()) continue;
          for (int k = it->second.first; k < it->second.second; ++k) fn(order_[std::size_t(k)]);
        }
      }
    }
  }

  const Eigen::MatrixX3d& points_;
  double cell_;
  Eigen::Vector3d origin_;
  std::vector<int> order_;
  std::unordered_map<std::int64_t, std::pair<int, int>> ranges_;
};

// COLMAP's poisson_mesher accepts exactly this layout: binary little-endian float x y z nx ny
// nz and uchar red green blue, and no other element.
Status writeOrientedPly(const fs::path& path, const mesh::TriangleMesh& cloud) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{ErrorCode::Io, "cannot write " + path.string()};
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << cloud.V.rows()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\n"
         "property float nz\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  std::vector<char> record(6 * sizeof(float) + 3);
  const bool colours = cloud.C.rows() == cloud.V.rows();
  for (Eigen::Index i = 0; i < cloud.V.rows(); ++i) {
    const float v[6] = {float(cloud.V(i, 0)), float(cloud.V(i, 1)), float(cloud.V(i, 2)),
                        float(cloud.N(i, 0)), float(cloud.N(i, 1)), float(cloud.N(i, 2))};
    std::memcpy(record.data(), v, sizeof(v));
    for (int k = 0; k < 3; ++k) record[sizeof(v) + std::size_t(k)] = char(colours ? cloud.C(i, k) : 128);
    out.write(record.data(), std::streamsize(record.size()));
  }
  out.flush();
  if (!out) return Error{ErrorCode::Io, "writing " + path.string() + " failed (disk full?)"};
  return {};
}

// The faces the trim would remove, in edge-connected pieces: Poisson's closed surface beyond the
// data is one large piece, so a piece of at most `maxArea` that does not reach the surface's own
// boundary is a gap enclosed by kept parchment, and its faces are kept.
void keepSmallGaps(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, double maxArea, std::vector<char>& keepFace) {
  std::vector<int> removed;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    if (!keepFace[std::size_t(f)]) removed.push_back(int(f));
  }
  Eigen::MatrixX3i R(Eigen::Index(removed.size()), 3);
  for (std::size_t i = 0; i < removed.size(); ++i) R.row(Eigen::Index(i)) = F.row(removed[i]);
  int count = 0;
  const auto comp = mesh::faceComponents(R, int(V.rows()), &count);
  std::vector<double> area(std::size_t(count), 0.0);
  const Eigen::VectorXd a = mesh::faceAreas(V, R);
  const mesh::EdgeTopology topology = mesh::edgeTopology(F, int(V.rows()));
  std::vector<char> open(std::size_t(count), 0);
  for (std::size_t i = 0; i < removed.size(); ++i) {
    area[std::size_t(comp[i])] += a(Eigen::Index(i));
    for (int k = 0; k < 3; ++k) open[std::size_t(comp[i])] |= topology.isBoundary(topology.faceEdges(removed[i], k));
  }
  for (std::size_t i = 0; i < removed.size(); ++i) {
    if (!open[std::size_t(comp[i])] && area[std::size_t(comp[i])] <= maxArea) keepFace[std::size_t(removed[i])] = 1;
  }
}

}  // namespace

Status PointTrimOptions::Check() const {
  if (!(maxDistanceSpacings > 0)) return Error{ErrorCode::BadInput, "PointTrimOptions.maxDistanceSpacings must be positive"};
  if (minNeighbours < 0) return Error{ErrorCode::BadInput, "PointTrimOptions.minNeighbours must not be negative"};
  if (!(densityRadiusSpacings > 0)) {
    return Error{ErrorCode::BadInput, "PointTrimOptions.densityRadiusSpacings must be positive"};
  }
  if (!(maxGapAreaSpacings >= 0)) return Error{ErrorCode::BadInput, "PointTrimOptions.maxGapAreaSpacings must not be negative"};
  return {};
}

Status SurfaceMeshOptions::Check() const {
  if (colmapExecutable.empty()) return Error{ErrorCode::BadInput, "SurfaceMeshOptions.colmapExecutable is empty"};
  if (depth != 0 && (depth < 4 || depth > 14)) {
    return Error{ErrorCode::BadInput, "SurfaceMeshOptions.depth must be 0 (automatic) or in [4, 14]"};
  }
  if (!(voxelSpacings > 0)) return Error{ErrorCode::BadInput, "SurfaceMeshOptions.voxelSpacings must be positive"};
  if (maxAutomaticDepth < 6 || maxAutomaticDepth > 14) {
    return Error{ErrorCode::BadInput, "SurfaceMeshOptions.maxAutomaticDepth must be in [6, 14]"};
  }
  if (!(pointWeight >= 0)) return Error{ErrorCode::BadInput, "SurfaceMeshOptions.pointWeight must not be negative"};
  if (threads < 0) return Error{ErrorCode::BadInput, "SurfaceMeshOptions.threads must not be negative"};
  if (!(outlierQuantile >= 0 && outlierQuantile < 0.5) || !(outlierMargin >= 0 && std::isfinite(outlierMargin))) {
    return Error{ErrorCode::BadInput,
                 "SurfaceMeshOptions.outlierQuantile must be in [0, 0.5), outlierMargin finite and not negative"};
  }
  return trim.Check();
}

std::vector<char> insideRobustBox(const Eigen::MatrixX3d& points, double quantile, double margin) {
  RECTO_CHECK(quantile >= 0 && quantile < 0.5 && margin >= 0 && std::isfinite(margin),
              "insideRobustBox: quantile must be in [0, 0.5), margin finite and not negative");
  const auto n = std::size_t(points.rows());
  std::vector<char> inside(n, 1);
  if (n == 0) return inside;
  Eigen::Vector3d low, high;
  std::vector<double> values(n);
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < n; ++i) values[i] = points(Eigen::Index(i), k);
    const auto at = [&](double q) {
      const auto r = std::size_t(std::llround(q * double(n - 1)));
      std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(r), values.end());
      return values[r];
    };
    low(k) = at(quantile);
    high(k) = at(1 - quantile);
  }
  const double pad = margin * (high - low).maxCoeff();
  low.array() -= pad;
  high.array() += pad;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = points.row(Eigen::Index(i)).transpose();
    inside[i] = char((p.array() >= low.array()).all() && (p.array() <= high.array()).all());
  }
  return inside;
}

double medianPointSpacing(const Eigen::MatrixX3d& points) {
  const Eigen::Index n = points.rows();
  if (n < 2) return 0.0;
  const double diag = (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
  if (!(diag > 0)) return 0.0;
  // A surface sample of n points over an extent of diag has a spacing near diag / √n.
  const double cell = 2.0 * diag / std::sqrt(double(n));
  const PointGrid grid(points, cell);
  const Eigen::Index step = std::max<Eigen::Index>(1, n / 20000);
  std::vector<double> d;
  for (Eigen::Index i = 0; i < n; i += step) {
    double dist = 0;
    if (grid.nearest(points.row(i).transpose(), 4 * cell, &dist, int(i)) >= 0 && dist > 0) d.push_back(dist);
  }
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  return d[d.size() / 2];
}

mesh::TriangleMesh trimToPoints(const mesh::TriangleMesh& surface, const mesh::TriangleMesh& cloud, double spacing,
                                const PointTrimOptions& options) {
  RECTO_CHECK(options.Check().isOk(), "trimToPoints: invalid options");
  RECTO_CHECK(spacing > 0, "trimToPoints: spacing must be positive");
  const double maxDist = options.maxDistanceSpacings * spacing;
  const double radius = options.densityRadiusSpacings * spacing;
  const PointGrid grid(cloud.V, std::max(maxDist, radius) / 2.0);
  const Eigen::Index nv = surface.V.rows();
  std::vector<char> keep(std::size_t(nv), 0);
  std::vector<int> nearestPoint(std::size_t(nv), -1);
#pragma omp parallel for schedule(dynamic, 256)
  for (Eigen::Index v = 0; v < nv; ++v) {
    const Eigen::Vector3d p = surface.V.row(v).transpose();
    double dist = 0;
    const int j = grid.nearest(p, maxDist, &dist);
    nearestPoint[std::size_t(v)] = j;
    keep[std::size_t(v)] = j >= 0 && (options.minNeighbours == 0 ||
                                      grid.countWithin(p, radius, options.minNeighbours) >= options.minNeighbours);
  }
  std::vector<char> keepFace(std::size_t(surface.F.rows()));
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f) {
    const auto corners = surface.F.row(f);
    keepFace[std::size_t(f)] = keep[std::size_t(corners[0])] && keep[std::size_t(corners[1])] && keep[std::size_t(corners[2])];
  }
  if (options.maxGapAreaSpacings > 0) {
    keepSmallGaps(surface.V, surface.F, options.maxGapAreaSpacings * spacing * spacing, keepFace);
  }
  std::vector<int> faces;
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f) {
    if (keepFace[std::size_t(f)]) faces.push_back(int(f));
  }
  std::vector<int> newIndex(std::size_t(nv), -1);
  int count = 0;
  for (int f : faces) {
    for (int k = 0; k < 3; ++k) {
      int& idx = newIndex[std::size_t(surface.F(f, k))];
      if (idx < 0) idx = count++;
    }
  }
  mesh::TriangleMesh out;
  out.V.resize(count, 3);
  out.F.resize(Eigen::Index(faces.size()), 3);
  const bool colours = cloud.C.rows() == cloud.V.rows() && cloud.V.rows() > 0;
  if (colours) out.C.resize(count, 3);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const int idx = newIndex[std::size_t(v)];
    if (idx < 0) continue;
    out.V.row(idx) = surface.V.row(v);
    if (!colours) continue;
    // A vertex of a kept gap may have no point within reach: the colour of the nearest one.
    int j = nearestPoint[std::size_t(v)];
    for (double reach = 2 * maxDist; j < 0; reach *= 2) j = grid.nearest(surface.V.row(v).transpose(), reach, nullptr);
    out.C.row(idx) = cloud.C.row(j);
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    for (int k = 0; k < 3; ++k) out.F(Eigen::Index(i), k) = newIndex[std::size_t(surface.F(faces[i], k))];
  }
  if (out.F.rows() > 0) out.N = mesh::vertexNormals(out.V, out.F);
  return out;
}

Result<SurfaceMeshResult> meshPointCloud(const mesh::TriangleMesh& cloud, const fs::path& workFolder,
                                         const SurfaceMeshOptions& options, const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  const auto t0 = std::chrono::steady_clock::now();
  if (cloud.V.rows() == 0) return Error{ErrorCode::BadInput, "the point cloud is empty; nothing to mesh"};
  if (cloud.N.rows() != cloud.V.rows()) {
    return Error{ErrorCode::BadInput, "the point cloud has no normals; Poisson meshing needs oriented points"};
  }
  if (!cloud.V.allFinite() || !cloud.N.allFinite()) {
    return Error{ErrorCode::BadInput, "the point cloud has non-finite positions or normals"};
  }
  if (cloud.V.rows() < 100) {
    return Error{ErrorCode::BadInput, "the point cloud has only " + std::to_string(cloud.V.rows()) +
                                          " points; a surface needs thousands"};
  }
  const std::vector<char> inside = insideRobustBox(cloud.V, options.outlierQuantile, options.outlierMargin);
  std::vector<Eigen::Index> kept;
  for (std::size_t i = 0; i < inside.size(); ++i) {
    if (inside[i]) kept.push_back(Eigen::Index(i));
  }
  mesh::TriangleMesh points;
  points.V = cloud.V(kept, Eigen::all);
  points.N = cloud.N(kept, Eigen::all);
  if (cloud.C.rows() == cloud.V.rows()) points.C = cloud.C(kept, Eigen::all);
  const double spacing = medianPointSpacing(points.V);
  const double extent = (points.V.colwise().maxCoeff() - points.V.colwise().minCoeff()).maxCoeff();
  if (!(spacing > 0) || !(extent > 0)) {
    return Error{ErrorCode::BadInput, "the point cloud has no extent (all points coincide)"};
  }
  int depth = options.depth;
  if (depth == 0) {
    // PoissonRecon's cube is the bounding cube enlarged by 1.1.
    depth = int(std::ceil(std::log2(1.1 * extent / (options.voxelSpacings * spacing))));
    depth = std::clamp(depth, 6, options.maxAutomaticDepth);
  }
  std::error_code ec;
  fs::create_directories(workFolder / "log", ec);
  if (ec) return Error{ErrorCode::Io, "cannot create " + (workFolder / "log").string() + ": " + ec.message()};
  const fs::path input = workFolder / "points.ply", output = workFolder / "poisson.ply";
  const fs::path logFile = workFolder / "log" / "poisson.log";
  fs::remove(output, ec);
  context.progress(0.0, "writing points");
  if (auto s = writeOrientedPly(input, points); !s) return s.error();
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "meshing cancelled"};

  ChildProcessOptions child = detail::colmapChild(
      options.colmapExecutable,
      {"poisson_mesher", "--input_path", input.string(), "--output_path", output.string(), "--PoissonMeshing.depth",
       std::to_string(depth), "--PoissonMeshing.point_weight", std::to_string(options.pointWeight),
       "--PoissonMeshing.trim", "0", "--PoissonMeshing.num_threads",
       options.threads == 0 ? "-1" : std::to_string(options.threads)},
      logFile);
  // PoissonRecon's OpenMP threads spin while they wait; on a shared machine that starves them.
  child.environment["OMP_WAIT_POLICY"] = "PASSIVE";
  context.progress(0.05, "Poisson reconstruction");
  auto run = runChildProcess(child, [](std::string_view) {}, context);
  if (!run) {
    if (run.error().code == ErrorCode::NotFound) {
      return Error{ErrorCode::NotFound, "COLMAP is not available (" + run.error().message +
                                            "); install the Debian package colmap"};
    }
    return run.error();
  }
  if (run->exitCode != 0 || run->signal != 0 || !fs::exists(output, ec)) {
    std::string last = run->lastLines;
    while (!last.empty() && last.back() == '\n') last.pop_back();
    if (auto nl = last.rfind('\n'); nl != std::string::npos) last = last.substr(nl + 1);
    return Error{ErrorCode::Internal, "COLMAP poisson_mesher failed (" +
                                          (run->signal != 0 ? "killed by signal " + std::to_string(run->signal)
                                                            : "exit " + std::to_string(run->exitCode)) +
                                          "): " + last + " — see " + logFile.string()};
  }
  auto poisson = mesh::readPly(output);
  if (!poisson) return Error{ErrorCode::Internal, "cannot read COLMAP's Poisson mesh: " + poisson.error().message};
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "meshing cancelled"};
  context.progress(0.8, "trimming to the points");
  SurfaceMeshResult result;
  result.pointSpacing = spacing;
  result.depth = depth;
  result.poissonFaces = poisson->F.rows();
  result.strayPoints = cloud.V.rows() - points.V.rows();
  result.logFile = logFile;
  result.mesh = trimToPoints(*poisson, points, spacing, options.trim);
  if (result.mesh.F.rows() == 0) {
    return Error{ErrorCode::BadInput, "the Poisson surface lies nowhere near the points (" +
                                          std::to_string(result.poissonFaces) +
                                          " faces, all trimmed); are the normals consistently oriented?"};
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log::info("reconstruct", "Poisson depth " + std::to_string(depth) + ": " + std::to_string(result.poissonFaces) +
                               " faces, " + std::to_string(result.mesh.F.rows()) + " after trimming; " +
                               std::to_string(result.strayPoints) + " stray points left out");
  context.progress(1.0, "meshing done");
  return result;
}

}  // namespace recto::reconstruct
