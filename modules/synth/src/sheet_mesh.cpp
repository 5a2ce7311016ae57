#include "recto/synth/sheet_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <Eigen/Dense>

#include "parallel.h"
#include "random.h"
#include "recto/mesh/topology.h"

namespace recto::synth {

using Eigen::Vector2d;

Status SheetMeshOptions::Check() const {
  if (targetTriangles < 100 || targetTriangles > 5000000) {
    return Error{ErrorCode::BadInput, "the sheet needs between 100 and 5,000,000 triangles"};
  }
  if (!(jitter >= 0 && jitter <= 0.35)) return Error{ErrorCode::BadInput, "lattice jitter must be in [0, 0.35]"};
  if (threads < 0) return Error{ErrorCode::BadInput, "threads must be >= 0"};
  return {};
}

Eigen::Matrix<double, 3, 2> faceDeformationJacobian(const mesh::TriangleMesh& sheet, Eigen::Index f) {
  const Eigen::VectorXd& fx = sheet.vertexScalars.at(kFlatX);
  const Eigen::VectorXd& fy = sheet.vertexScalars.at(kFlatY);
  const int a = sheet.F(f, 0), b = sheet.F(f, 1), c = sheet.F(f, 2);
  Eigen::Matrix2d flat;
  flat << fx(b) - fx(a), fx(c) - fx(a), fy(b) - fy(a), fy(c) - fy(a);
  Eigen::Matrix<double, 3, 2> world;
  world.col(0) = (sheet.V.row(b) - sheet.V.row(a)).transpose();
  world.col(1) = (sheet.V.row(c) - sheet.V.row(a)).transpose();
  return world * flat.inverse();
}

void computeFaceJacobians(mesh::TriangleMesh& sheet) {
  const Eigen::Index nf = sheet.F.rows();
  std::vector<Eigen::VectorXd> j(6, Eigen::VectorXd(nf));
  Eigen::VectorXd smax(nf), smin(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Matrix<double, 3, 2> D = faceDeformationJacobian(sheet, f);
    for (int k = 0; k < 6; ++k) j[std::size_t(k)](f) = D(k / 2, k % 2);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(D.transpose() * D);
    smin(f) = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
    smax(f) = std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
  }
  for (int k = 0; k < 6; ++k) sheet.faceScalars[kJacobianNames[k]] = j[std::size_t(k)];
  sheet.faceScalars[kStretchMax] = smax;
  sheet.faceScalars[kStretchMin] = smin;
}

Result<mesh::TriangleMesh> makeSheetMesh(const DamageModel& damage, const SheetMeshOptions& options,
                                         std::uint64_t seed, const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  const double W = damage.options().pageWidthMm, H = damage.options().pageHeightMm;
  detail::Rng rng(detail::hashWords(seed, 0x5EE7));
  // An equilateral lattice has 4·A / (√3·h²) triangles.
  const double h = std::sqrt(4 * W * H / (std::sqrt(3.0) * options.targetTriangles));
  const int rows = std::max(1, int(std::lround(H / (h * std::sqrt(3.0) / 2))));
  const double dy = H / rows;

  std::vector<Vector2d> flat;
  std::vector<std::vector<int>> rowIds(std::size_t(rows) + 1);
  for (int r = 0; r <= rows; ++r) {
    const double y = r * dy;
    const double offset = (r % 2) ? 0.5 * h : 0.0;
    std::vector<double> xs{0.0};
    for (double x = offset > 0 ? offset : h; x < W - 0.3 * h; x += h) xs.push_back(x);
    xs.push_back(W);
    for (std::size_t k = 0; k < xs.size(); ++k) {
      Vector2d p(xs[k], y);
      const bool boundaryX = k == 0 || k + 1 == xs.size(), boundaryY = r == 0 || r == rows;
      const double jx = rng.uniform(-1, 1) * options.jitter * h, jy = rng.uniform(-1, 1) * options.jitter * dy;
      if (!boundaryX) p.x() += jx;
      if (!boundaryY) p.y() += jy;
      rowIds[std::size_t(r)].push_back(int(flat.size()));
      flat.push_back(p);
    }
  }
  // Zip consecutive rows into triangles.
  std::vector<Eigen::Vector3i> faces;
  auto addFace = [&](int a, int b, int c) {
    const Vector2d e1 = flat[std::size_t(b)] - flat[std::size_t(a)], e2 = flat[std::size_t(c)] - flat[std::size_t(a)];
    // World y runs against flat y, so counter-clockwise in the world is clockwise in flat.
    if (e1.x() * e2.y() - e1.y() * e2.x() > 0) std::swap(b, c);
    const Vector2d centroid = (flat[std::size_t(a)] + flat[std::size_t(b)] + flat[std::size_t(c)]) / 3.0;
    if (damage.hasMaterial(centroid)) faces.emplace_back(a, b, c);
  };
  for (int r = 0; r < rows; ++r) {
    const auto& top = rowIds[std::size_t(r)];
    const auto& bottom = rowIds[std::size_t(r) + 1];
    std::size_t i = 0, j = 0;
    while (i + 1 < top.size() || j + 1 < bottom.size()) {
      const bool advanceTop = j + 1 >= bottom.size() ||
                              (i + 1 < top.size() && flat[std::size_t(top[i + 1])].x() < flat[std::size_t(bottom[j + 1])].x());
      if (advanceTop) {
        addFace(top[i], bottom[j], top[i + 1]);
        ++i;
      } else {
        addFace(top[i], bottom[j], bottom[j + 1]);
        ++j;
      }
    }
  }
  if (context.stopRequested()) return Error{ErrorCode::Cancelled, "meshing was cancelled"};

  // Remove bow-tie vertices that cutting out holes can leave, then keep the largest piece.
  const int nv = int(flat.size());
  auto toMatrix = [](const std::vector<Eigen::Vector3i>& fs) {
    Eigen::MatrixX3i F(Eigen::Index(fs.size()), 3);
    for (std::size_t f = 0; f < fs.size(); ++f) F.row(Eigen::Index(f)) = fs[f].transpose();
    return F;
  };
  for (int iter = 0; iter < 20; ++iter) {
    const std::vector<int> bad = mesh::nonManifoldVertices(toMatrix(faces), nv);
    if (bad.empty()) break;
    std::vector<char> isBad(std::size_t(nv), 0);
    for (int v : bad) isBad[std::size_t(v)] = 1;
    std::erase_if(faces, [&](const Eigen::Vector3i& f) { return isBad[std::size_t(f[0])] || isBad[std::size_t(f[1])] || isBad[std::size_t(f[2])]; });
  }
  {
    int count = 0;
    const std::vector<int> comp = mesh::faceComponents(toMatrix(faces), nv, &count);
    std::vector<int> size(std::size_t(count), 0);
    for (int c : comp) ++size[std::size_t(c)];
    const int keep = int(std::max_element(size.begin(), size.end()) - size.begin());
    std::vector<Eigen::Vector3i> kept;
    for (std::size_t f = 0; f < faces.size(); ++f) if (comp[f] == keep) kept.push_back(faces[f]);
    faces.swap(kept);
  }
  if (faces.empty()) return Error{ErrorCode::BadInput, "the damage left no parchment to mesh"};

  // Shuffle vertex and face order (and each face's first corner) with the seed.
  std::vector<int> used(std::size_t(nv), 0);
  for (const auto& f : faces) for (int k = 0; k < 3; ++k) used[std::size_t(f[k])] = 1;
  std::vector<int> oldIds;
  for (int v = 0; v < nv; ++v) if (used[std::size_t(v)]) oldIds.push_back(v);
  for (std::size_t k = oldIds.size(); k > 1; --k) std::swap(oldIds[k - 1], oldIds[std::size_t(rng.next() % k)]);
  std::vector<int> newId(std::size_t(nv), -1);
  for (std::size_t k = 0; k < oldIds.size(); ++k) newId[std::size_t(oldIds[k])] = int(k);
  for (std::size_t k = faces.size(); k > 1; --k) std::swap(faces[k - 1], faces[std::size_t(rng.next() % k)]);

  mesh::TriangleMesh sheet;
  const Eigen::Index n = Eigen::Index(oldIds.size());
  sheet.V.resize(n, 3);
  Eigen::VectorXd fx(n), fy(n);
  for (Eigen::Index v = 0; v < n; ++v) {
    fx(v) = flat[std::size_t(oldIds[std::size_t(v)])].x();
    fy(v) = flat[std::size_t(oldIds[std::size_t(v)])].y();
  }
  sheet.F.resize(Eigen::Index(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int rot = int(rng.next() % 3);
    for (int k = 0; k < 3; ++k) sheet.F(Eigen::Index(f), k) = newId[std::size_t(faces[f][(k + rot) % 3])];
  }
  context.progress(0.3, "mesh: deforming");
  const int chunk = 512;
  detail::parallelFor(int((n + chunk - 1) / chunk), options.threads, [&](int item) {
    for (Eigen::Index v = Eigen::Index(item) * chunk; v < std::min<Eigen::Index>(n, Eigen::Index(item + 1) * chunk); ++v) {
      sheet.V.row(v) = damage.deform(Vector2d(fx(v), fy(v))).transpose();
    }
  });
  sheet.vertexScalars[kFlatX] = fx;
  sheet.vertexScalars[kFlatY] = fy;
  computeFaceJacobians(sheet);
  context.progress(1.0, "mesh");
  return sheet;
}

}  // namespace recto::synth
