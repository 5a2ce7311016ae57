// bench_reconstruct_eval: issue 5's accuracy figures for a reconstruction of a synthetic folio.
// The similarity between the reconstruction's frame and the truth's comes from the registered
// camera centres (Umeyama, matched by image name); its scale is the metric scale error. Then:
// RMS and 95th-percentile distance of the sheet's vertices to the true sheet, and the share of
// the true sheet's area within 1 mm of the result (true vertices, area-weighted); and issue 6's
// accuracy of the QA maps computed from the reconstruction against the true cameras; and the
// texture: the run's texture/folio.obj rendered at the true page positions of its (aligned)
// vertices and correlated with the true page over the text block.
// Where the missed area is: by views, outline, dense cloud, and the fold (under its flap, on it).
// Usage: bench_reconstruct_eval RUN_DIR FOLIO_DIR [MISSED.png]
#include <Eigen/Geometry>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

#include "dense_truth.h"
#include "recto/core/memory_tuning.h"
#include "recto/mesh/mesh_io.h"
#include "recto/mesh/topology.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/quality/effective_dpi.h"
#include "recto/reconstruct/camera_sampling.h"
#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/sheet_cleanup.h"
#include "recto/reconstruct/sheet_texture.h"
#include "recto/reconstruct/visibility.h"
#include "recto/restore/flat_raster.h"
#include "recto/restore/restore_metrics.h"

using namespace recto;
namespace fs = std::filesystem;

namespace {

double grey(const std::uint8_t* rgb) { return (0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2]) / 255.0; }

// Issue 5's texture figure: each vertex of the run's textured mesh, aligned into the truth's
// frame, takes the true page position of its closest point on the true sheet (vertices over
// 1 mm away take none, and their faces are left out); the texture rendered through those
// positions is the page as the reconstruction shows it. Its NCC with the true page over the
// text block, in 10 mm tiles: as placed, and with each tile's best shift within ±6 mm (the
// sheet's place along itself is off by 1.5–3 mm on crumpled seed 1, a smooth field; what is
// left is blur or ghosting, not placement).
int textureAgainstPage(const fs::path& run, const fs::path& folio, const Eigen::Matrix4d& aligned,
                       const mesh::TriangleMesh& trueSheet, const reconstruct::test::MeshDistance& toTruth) {
  auto textured = mesh::readObj(run / "texture" / "folio.obj");
  auto truth = restore::readSyntheticTruth(folio / "truth");
  if (!textured || !truth) {
    std::fprintf(stderr, "bench_reconstruct_eval: cannot read texture/folio.obj or the page truth\n");
    return 2;
  }
  auto texture = restore::loadTexture(*textured, run / "texture");
  mesh::TriangleMesh pageMesh;  // only to read page.png the way textures are read
  pageMesh.F = Eigen::MatrixX3i::Zero(1, 3);
  pageMesh.FTC = pageMesh.F;
  pageMesh.TC = Eigen::MatrixX2d::Zero(1, 2);
  pageMesh.texture = "page.png";
  auto page = restore::loadTexture(pageMesh, folio / "truth");
  if (!texture || !page) {
    std::fprintf(stderr, "bench_reconstruct_eval: cannot read the run's texture or truth/page.png\n");
    return 2;
  }
  const Eigen::MatrixX3d& V = textured->V;
  Eigen::MatrixX2d uv = Eigen::MatrixX2d::Zero(V.rows(), 2);
  std::vector<char> valid(std::size_t(V.rows()), 0);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Eigen::Vector3d p = aligned.block<3, 3>(0, 0) * V.row(v).transpose() + aligned.block<3, 1>(0, 3);
    int face = -1;
    if (!(toTruth.distance(p, &face) <= 1.0) || face < 0) continue;
    const Eigen::Vector3d a = trueSheet.V.row(trueSheet.F(face, 0)), b = trueSheet.V.row(trueSheet.F(face, 1)),
                          c = trueSheet.V.row(trueSheet.F(face, 2));
    const Eigen::Vector3d q = reconstruct::test::closestOnTriangle(p, a, b, c);
    const double twiceArea = (b - a).cross(c - a).norm();
    if (!(twiceArea > 0)) continue;
    const Eigen::Vector3d w((b - q).cross(c - q).norm() / twiceArea, (c - q).cross(a - q).norm() / twiceArea,
                            (a - q).cross(b - q).norm() / twiceArea);
    for (int k = 0; k < 3; ++k) uv.row(v) += w(k) * truth->flat.row(trueSheet.F(face, k));
    valid[std::size_t(v)] = 1;
  }
  mesh::TriangleMesh kept = *textured;
  std::vector<Eigen::Index> faces;
  for (Eigen::Index f = 0; f < textured->F.rows(); ++f) {
    if (valid[std::size_t(textured->F(f, 0))] && valid[std::size_t(textured->F(f, 1))] && valid[std::size_t(textured->F(f, 2))]) {
      faces.push_back(f);
    }
  }
  kept.F.resize(Eigen::Index(faces.size()), 3);
  kept.FTC.resize(Eigen::Index(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    kept.F.row(Eigen::Index(i)) = textured->F.row(faces[i]);
    kept.FTC.row(Eigen::Index(i)) = textured->FTC.row(faces[i]);
  }
  restore::FlatRasterOptions options;
  options.pixelsPerMm = 8.0;
  auto raster = restore::renderFlatRaster(kept, *texture, uv, options);
  if (!raster) {
    std::fprintf(stderr, "bench_reconstruct_eval: %s\n", raster.error().message.c_str());
    return 2;
  }
  const double pagePpm = double(page->width) / truth->pageWidthMm;
  const auto pageGrey = [&](const Eigen::Vector2d& mm) {
    const double x = mm.x() * pagePpm - 0.5, y = mm.y() * pagePpm - 0.5;
    const int i = int(std::floor(x)), j = int(std::floor(y));
    if (i < 0 || j < 0 || i + 1 >= page->width || j + 1 >= page->height) return std::nan("");
    const double tx = x - i, ty = y - j;
    const auto at = [&](int u, int v) { return grey(&page->rgb[(std::size_t(v) * page->width + u) * 3]); };
    return (1 - ty) * ((1 - tx) * at(i, j) + tx * at(i + 1, j)) + ty * ((1 - tx) * at(i, j + 1) + tx * at(i + 1, j + 1));
  };
  struct Tile {
    std::vector<Eigen::Vector2d> at;
    std::vector<double> ours;
  };
  std::map<std::pair<int, int>, Tile> tiles;
  const auto& block = truth->textBlockMm;
  for (int y = 0; y < raster->height; ++y) {
    for (int x = 0; x < raster->width; ++x) {
      const std::uint8_t* px = &raster->rgba[(std::size_t(y) * raster->width + x) * 4];
      if (px[3] != 255) continue;
      const Eigen::Vector2d mm = raster->toFlat(Eigen::Vector2d(x + 0.5, y + 0.5));
      if (mm.x() < block[0] || mm.y() < block[1] || mm.x() > block[2] || mm.y() > block[3]) continue;
      Tile& t = tiles[{int(std::floor(mm.x() / 10)), int(std::floor(mm.y() / 10))}];
      t.at.push_back(mm);
      t.ours.push_back(grey(px));
    }
  }
  const auto ncc = [&](const Tile& t, const Eigen::Vector2d& shift) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    int n = 0;
    for (std::size_t i = 0; i < t.at.size(); ++i) {
      const double b = pageGrey(t.at[i] + shift);
      if (!std::isfinite(b)) continue;
      const double a = t.ours[i];
      sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b, ++n;
    }
    if (n < 100) return std::nan("");
    const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
    return va > 0 && vb > 0 ? (sab - sa * sb / n) / std::sqrt(va * vb) : std::nan("");
  };
  std::vector<double> placed, shifted, shiftMm;
  std::vector<const Tile*> measured;
  std::vector<Eigen::Vector2d> centres, moved;
  for (const auto& [key, t] : tiles) {
    if (t.at.size() < 2000) continue;  // tiles mostly off the result
    const double here = ncc(t, Eigen::Vector2d::Zero());
    if (!std::isfinite(here)) continue;
    // Coarse to fine: ±6 mm in 0.5 mm steps, then ±0.25 mm in 0.125 mm steps about the best.
    double best = here;
    Eigen::Vector2d bestShift = Eigen::Vector2d::Zero();
    for (const double step : {0.5, 0.125}) {
      const Eigen::Vector2d centre = bestShift;
      const int reach = step > 0.2 ? 12 : 2;
      for (int j = -reach; j <= reach; ++j) {
        for (int i = -reach; i <= reach; ++i) {
          const Eigen::Vector2d shift = centre + step * Eigen::Vector2d(i, j);
          if (const double v = ncc(t, shift); v > best) best = v, bestShift = shift;
        }
      }
    }
    shiftMm.push_back(bestShift.norm());
    placed.push_back(here);
    shifted.push_back(best);
    measured.push_back(&t);
    centres.push_back(Eigen::Vector2d((key.first + 0.5) * 10, (key.second + 0.5) * 10));
    moved.push_back(centres.back() + bestShift);
  }
  // One similarity of the page fitted to the tiles' shifts (the frame a reconstruction cannot
  // know, beyond what the camera and ICP alignment fixed); the NCC at what it leaves is the
  // placement error of the texture itself.
  std::vector<double> global;
  double pageScale = 0;
  if (centres.size() >= 3) {
    Eigen::MatrixXd A(2, Eigen::Index(centres.size())), B(2, Eigen::Index(centres.size()));
    for (std::size_t i = 0; i < centres.size(); ++i) {
      A.col(Eigen::Index(i)) = centres[i];
      B.col(Eigen::Index(i)) = moved[i];
    }
    const Eigen::MatrixXd S = Eigen::umeyama(A, B, true);
    pageScale = std::sqrt(std::abs(S.block<2, 2>(0, 0).determinant()));
    for (std::size_t i = 0; i < centres.size(); ++i) {
      const Eigen::Vector2d& c = centres[i];
      const Eigen::Vector2d shift(S(0, 0) * c.x() + S(0, 1) * c.y() + S(0, 2) - c.x(),
                                  S(1, 0) * c.x() + S(1, 1) * c.y() + S(1, 2) - c.y());
      global.push_back(ncc(*measured[i], shift));
    }
  }
  if (placed.empty()) {
    std::printf("texture: no text-block tile of the result lies on the true sheet\n");
    return 0;
  }
  std::printf("texture vs the true page over the text block (%zu tiles of 10 mm, %.0f %% of the block's area "
              "rendered): NCC as placed median %.3f (10th percentile %.3f); after one similarity of the "
              "page median %.3f (10th %.3f); with each tile's best shift within ±6 mm (median shift %.2f mm) "
              "median %.3f (10th %.3f)\n",
              placed.size(),
              100.0 * double(std::accumulate(tiles.begin(), tiles.end(), std::size_t(0),
                                             [](std::size_t s, const auto& kv) { return s + kv.second.at.size(); })) /
                  (options.pixelsPerMm * options.pixelsPerMm * (block[2] - block[0]) * (block[3] - block[1])),
              reconstruct::test::quantile(placed, 0.5), reconstruct::test::quantile(placed, 0.1),
              reconstruct::test::quantile(global, 0.5), reconstruct::test::quantile(global, 0.1),
              reconstruct::test::quantile(shiftMm, 0.5), reconstruct::test::quantile(shifted, 0.5),
              reconstruct::test::quantile(shifted, 0.1));
  // The texture at true page point c shows the page at σc: the aligned sheet is 1/σ of its
  // true size along itself. With the camera fit's scale that is the sheet's own metric scale,
  // which the surface distances cannot see (a sheet too small along itself lies on the true
  // surface) and which the camera fit mixes with where COLMAP put the cameras along their axes.
  if (pageScale > 0) {
    const double cameraScale = std::cbrt(aligned.block<3, 3>(0, 0).determinant());
    std::printf("the sheet's own scale error along the page %.2f %% (page similarity of the texture %.5f)\n",
                (1.0 / (cameraScale * pageScale) - 1.0) * 100.0, pageScale);
  }
  return 0;
}

// Per true vertex, the luma (0–255) of the photograph at it in each true view that sees it,
// brightest first: a view that sees a vertex only in deep shadow shows noise there, and
// multi-view stereo cannot match noise. Empty lists when the photographs cannot be read.
std::vector<std::vector<double>> lumaInViews(const Eigen::MatrixX3d& V, const std::vector<reconstruct::Camera>& cameras,
                                             const reconstruct::Visibility& visibility, const fs::path& images) {
  std::vector<std::vector<double>> luma(std::size_t(V.rows()));
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    auto in = OIIO::ImageInput::open((images / cameras[c].imageName).string());
    if (!in) continue;
    const OIIO::ImageSpec spec = in->spec();
    std::vector<std::uint8_t> rgb(std::size_t(spec.width) * spec.height * 3);
    if (spec.nchannels < 3 || !in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data())) continue;
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      if (!visibility.sees(c, v)) continue;
      bool front = false;
      const Eigen::Vector2d px = cameras[c].project(V.row(v).transpose(), &front);
      const int x = int(std::lround(px.x())), y = int(std::lround(px.y()));
      if (!front || x < 0 || y < 0 || x >= spec.width || y >= spec.height) continue;
      luma[std::size_t(v)].push_back(255.0 * grey(&rgb[(std::size_t(y) * spec.width + x) * 3]));
    }
  }
  for (auto& l : luma) std::sort(l.begin(), l.end(), std::greater<>());
  return luma;
}

// Where the true sheet lies over itself (the crumpled preset's fold): per vertex 1 when another
// part of the sheet is more than 2 mm above it in its 2 mm column (hidden from straight above,
// under the flap), 2 when another part is more than 2 mm below it (the flap), else 0. Any
// vertex in the column counts, so the steep bend of the fold itself is split between the two.
std::vector<char> overlapClasses(const Eigen::MatrixX3d& V) {
  const double cell = 2.0, gap = 2.0;
  std::unordered_map<std::int64_t, std::pair<double, double>> range;  // column → min z, max z
  const auto key = [&](const Eigen::Vector3d& p) {
    return (std::int64_t(std::floor(p.x() / cell)) + (1 << 20)) << 22 | (std::int64_t(std::floor(p.y() / cell)) + (1 << 20));
  };
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    auto [it, fresh] = range.try_emplace(key(V.row(v).transpose()), V(v, 2), V(v, 2));
    if (!fresh) it->second = {std::min(it->second.first, V(v, 2)), std::max(it->second.second, V(v, 2))};
  }
  std::vector<char> kind(std::size_t(V.rows()), 0);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const auto& [low, high] = range.at(key(V.row(v).transpose()));
    kind[std::size_t(v)] = high > V(v, 2) + gap ? 1 : low < V(v, 2) - gap ? 2 : 0;
  }
  return kind;
}

// The true sheet on its page (flat_x, flat_y; 2 px/mm): parchment grey, red where a face's
// vertices are all farther than 1 mm from the result, dark red where the dense cloud has a
// point within 1 mm of them all (meshing or clean-up lost it); tinted blue under the fold's
// flap and green on it (overlapClasses).
Status writeMissedMap(const fs::path& path, const mesh::TriangleMesh& sheet, const std::vector<bool>& missed,
                      const std::vector<bool>& inCloud, const std::vector<char>& overlap) {
  const Eigen::VectorXd &fx = sheet.vertexScalars.at("flat_x"), &fy = sheet.vertexScalars.at("flat_y");
  const double ppm = 2.0;
  const int w = int(std::ceil(fx.maxCoeff() * ppm)) + 2, h = int(std::ceil(fy.maxCoeff() * ppm)) + 2;
  std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3, 255);
  for (Eigen::Index f = 0; f < sheet.F.rows(); ++f) {
    Eigen::Vector2d p[3];
    bool all = true;
    for (int k = 0; k < 3; ++k) {
      p[k] = Eigen::Vector2d(fx(sheet.F(f, k)), fy(sheet.F(f, k))) * ppm;
      all = all && missed[std::size_t(sheet.F(f, k))];
    }
    const int kind = overlap[std::size_t(sheet.F(f, 0))];
    bool cloud = all;
    for (int k = 0; k < 3; ++k) cloud = cloud && inCloud[std::size_t(sheet.F(f, k))];
    std::uint8_t colour[3] = {std::uint8_t(cloud ? 120 : all ? 220 : 170), std::uint8_t(all ? 30 : 170), std::uint8_t(all ? 30 : 170)};
    if (kind == 1) colour[2] = std::uint8_t(colour[2] + 80);
    if (kind == 2) colour[1] = std::uint8_t(colour[1] + 80);
    const double det = (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[2] - p[0]).x() * (p[1] - p[0]).y();
    if (std::abs(det) < 1e-12) continue;
    const int x0 = std::max(0, int(std::min({p[0].x(), p[1].x(), p[2].x()}))), x1 = std::min(w - 1, int(std::max({p[0].x(), p[1].x(), p[2].x()})) + 1);
    const int y0 = std::max(0, int(std::min({p[0].y(), p[1].y(), p[2].y()}))), y1 = std::min(h - 1, int(std::max({p[0].y(), p[1].y(), p[2].y()})) + 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d q(x + 0.5, y + 0.5);
        const double a = ((p[1] - q).x() * (p[2] - q).y() - (p[2] - q).x() * (p[1] - q).y()) / det;
        const double b = ((p[2] - q).x() * (p[0] - q).y() - (p[0] - q).x() * (p[2] - q).y()) / det;
        if (a < 0 || b < 0 || a + b > 1) continue;
        for (int c = 0; c < 3; ++c) rgb[(std::size_t(y) * w + x) * 3 + c] = colour[c];
      }
    }
  }
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out || !out->open(path.string(), OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8)) ||
      !out->write_image(OIIO::TypeDesc::UINT8, rgb.data()) || !out->close()) {
    return Error{ErrorCode::Io, path.string() + ": cannot write the map"};
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  recto::keepFreedMemoryForReuse();  // as the product's mains do: timings match the tools
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_reconstruct_eval RUN_DIR FOLIO_DIR [MISSED.png]\n");
    return 2;
  }
  const fs::path run = argv[1], folio = argv[2];
  auto ours = reconstruct::readColmapModel(run / "sparse");
  auto truth = reconstruct::readColmapModel(folio / "truth");
  auto sheet = mesh::readMesh(run / "mesh" / "sheet.ply");
  auto trueSheet = mesh::readPly(folio / "truth" / "mesh.ply");
  for (const Error* e : {ours ? nullptr : &ours.error(), truth ? nullptr : &truth.error(),
                         sheet ? nullptr : &sheet.error(), trueSheet ? nullptr : &trueSheet.error()}) {
    if (e == nullptr) continue;
    std::fprintf(stderr, "bench_reconstruct_eval: %s\n", e->message.c_str());
    return 2;
  }
  std::map<std::string, Eigen::Vector3d> trueCentres;
  for (const auto& c : truth->cameras) trueCentres[c.imageName] = c.centre();
  std::vector<Eigen::Vector3d> from, to;
  std::vector<std::string> names;
  for (const auto& c : ours->cameras) {
    if (auto it = trueCentres.find(c.imageName); it != trueCentres.end()) {
      from.push_back(c.centre());
      to.push_back(it->second);
      names.push_back(c.imageName);
    }
  }
  // Umeyama on the camera centres, then again without the cameras whose residual exceeds five
  // times the median (a photograph COLMAP registered wrongly would otherwise skew the scale
  // and the frame of every figure below; they are listed).
  const auto fit = [&](const std::vector<char>& use) {
    const auto n = Eigen::Index(std::count(use.begin(), use.end(), char(1)));
    Eigen::Matrix3Xd A(3, n), B(3, n);
    for (std::size_t i = 0, k = 0; i < from.size(); ++i) {
      if (!use[i]) continue;
      A.col(Eigen::Index(k)) = from[i];
      B.col(Eigen::Index(k++)) = to[i];
    }
    return Eigen::Matrix4d(Eigen::umeyama(A, B, true));
  };
  std::vector<char> use(from.size(), 1);
  Eigen::Matrix4d T = fit(use);
  {
    std::vector<double> residual;
    for (std::size_t i = 0; i < from.size(); ++i) {
      residual.push_back(((T.block<3, 3>(0, 0) * from[i] + T.block<3, 1>(0, 3)) - to[i]).norm());
    }
    const double limit = 5.0 * reconstruct::test::quantile(residual, 0.5);
    int dropped = 0;
    for (std::size_t i = 0; i < from.size(); ++i) {
      if (residual[i] > limit && from.size() - std::size_t(dropped) > 4) {
        use[i] = 0;
        ++dropped;
        std::printf("camera %s is %.1f mm from its true place after the alignment: left out of it\n",
                    names[i].c_str(), residual[i]);
      }
    }
    if (dropped > 0) T = fit(use);
  }
  const double scale = T.block<3, 3>(0, 0).determinant() > 0 ? std::cbrt(T.block<3, 3>(0, 0).determinant()) : 0.0;
  double cameraRms = 0;
  int used = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!use[i]) continue;
    cameraRms += ((T.block<3, 3>(0, 0) * from[i] + T.block<3, 1>(0, 3)) - to[i]).squaredNorm();
    ++used;
  }
  cameraRms = std::sqrt(cameraRms / double(std::max(used, 1)));

  Eigen::MatrixX3d V = sheet->V;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    V.row(v) = (T.block<3, 3>(0, 0) * V.row(v).transpose() + T.block<3, 1>(0, 3)).transpose();
  }
  Eigen::Matrix4d aligned = T;  // the run's frame → the truth's, ICP included
  const reconstruct::test::MeshDistance toTruth(trueSheet->V, trueSheet->F, 10.0);
  // Refine the camera alignment by rigid ICP of the sheet onto the true sheet (the cameras are
  // far from the sheet, so a small rotation error of their fit shifts the sheet by millimetres).
  // Pairs up to 9.5 mm apart at first (the camera fit can leave the sheet that far off: a
  // tenth of a degree about cameras a metre away), then only those within 5 mm.
  for (int iteration = 0; iteration < 30; ++iteration) {
    const double accept = iteration < 10 ? 9.5 : 5.0;
    std::vector<Eigen::Vector3d> p, q;
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      int face = -1;
      const double dist = toTruth.distance(V.row(v).transpose(), &face);
      if (face < 0 || !(dist < accept)) continue;
      p.push_back(V.row(v).transpose());
      q.push_back(reconstruct::test::closestOnTriangle(V.row(v).transpose(), trueSheet->V.row(trueSheet->F(face, 0)),
                                                       trueSheet->V.row(trueSheet->F(face, 1)),
                                                       trueSheet->V.row(trueSheet->F(face, 2))));
    }
    if (p.size() < 3) break;
    Eigen::Matrix3Xd P(3, Eigen::Index(p.size())), Q(3, Eigen::Index(q.size()));
    for (std::size_t i = 0; i < p.size(); ++i) {
      P.col(Eigen::Index(i)) = p[i];
      Q.col(Eigen::Index(i)) = q[i];
    }
    const Eigen::Matrix4d R = Eigen::umeyama(P, Q, false);
    aligned = R * aligned;
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      V.row(v) = (R.block<3, 3>(0, 0) * V.row(v).transpose() + R.block<3, 1>(0, 3)).transpose();
    }
  }
  // Distances beyond the search grid (10 mm) count as 10 mm: stray pieces, not the sheet.
  std::vector<double> d;
  double sq = 0;
  int far = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const double dist = toTruth.distance(V.row(v).transpose());
    far += !(dist < 10.0);
    d.push_back(std::min(dist, 10.0));
    sq += d.back() * d.back();
  }
  const reconstruct::test::MeshDistance toOurs(V, sheet->F, 10.0);
  double area = 0, within = 0;
  const Eigen::VectorXd areas = [&] {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(trueSheet->V.rows());
    for (Eigen::Index f = 0; f < trueSheet->F.rows(); ++f) {
      const Eigen::Vector3d p = trueSheet->V.row(trueSheet->F(f, 0)), q = trueSheet->V.row(trueSheet->F(f, 1)),
                            r = trueSheet->V.row(trueSheet->F(f, 2));
      const double third = (q - p).cross(r - p).norm() / 6.0;
      for (int k = 0; k < 3; ++k) a(trueSheet->F(f, k)) += third;
    }
    return a;
  }();
  for (Eigen::Index v = 0; v < trueSheet->V.rows(); ++v) {
    area += areas(v);
    if (toOurs.distance(trueSheet->V.row(v).transpose()) <= 1.0) within += areas(v);
  }
  std::printf("cameras matched %zu, aligned on %d, camera centre RMS after alignment %.3f mm\n", from.size(), used,
              cameraRms);
  std::printf("metric scale error %.2f %% (alignment scale %.5f)\n", (1.0 / scale - 1.0) * 100.0, scale);
  std::printf("sheet: %lld vertices, RMS distance to the true sheet %.3f mm, median %.3f mm, 95th %.3f mm\n",
              static_cast<long long>(V.rows()), std::sqrt(sq / double(d.size())), reconstruct::test::quantile(d, 0.5),
              reconstruct::test::quantile(d, 0.95));
  std::printf("vertices farther than 10 mm from the true sheet: %d\n", far);
  std::printf("true sheet area within 1 mm of the result: %.1f %%\n", 100.0 * within / area);

  // Where the missing area lies: how many true cameras see it (multi-view stereo needs two),
  // and how near the true outline it is (burnt edges go with the table's trim).
  auto trueSeen = reconstruct::seeSheet(trueSheet->V, trueSheet->F, truth->cameras, {}, JobContext::none());
  if (trueSeen) {
    std::vector<bool> missedVertex(std::size_t(trueSheet->V.rows())), cloudNear(missedVertex.size());
    std::vector<double> missedGap;  // their distance to the result, mm (10: none within 10 mm)
    std::vector<int> outline;
    for (const auto& loop : mesh::boundaryLoops(trueSheet->F, int(trueSheet->V.rows()))) {
      outline.insert(outline.end(), loop.begin(), loop.end());
    }
    double seenTwice = 0, seenTwiceWithin = 0, missed = 0, missedByViews[3] = {0, 0, 0}, missedNearEdge = 0;
    // Seen at a usable angle: within 75° of the front's normal, where a view foreshortens the
    // surface at most 3.9-fold. Area no two views see so is the part of the truth that no
    // photograph-based method measures; the rest bounds what "within 1 mm" can reach.
    const double usableCos = std::cos(75.0 * std::numbers::pi / 180.0);
    double seenUsably = 0, seenUsablyWithin = 0;
    std::vector<bool> usablySeen(std::size_t(trueSheet->V.rows()));
    for (Eigen::Index v = 0; v < trueSheet->V.rows(); ++v) {
      int views = 0, usable = 0;
      const Eigen::Vector3d p = trueSheet->V.row(v).transpose(), n = trueSeen->normals.row(v).transpose();
      for (std::size_t c = 0; c < truth->cameras.size(); ++c) {
        if (!trueSeen->visibility.sees(c, v)) continue;
        ++views;
        if (n.dot((truth->cameras[c].centre() - p).normalized()) >= usableCos) ++usable;
      }
      const double gap = toOurs.distance(trueSheet->V.row(v).transpose());
      const bool near = gap <= 1.0;
      if (views >= 2) {
        seenTwice += areas(v);
        if (near) seenTwiceWithin += areas(v);
      }
      if (usable >= 2) {
        usablySeen[std::size_t(v)] = true;
        seenUsably += areas(v);
        if (near) seenUsablyWithin += areas(v);
      }
      if (near) continue;
      missedVertex[std::size_t(v)] = true;
      missedGap.push_back(std::min(gap, 10.0));
      missed += areas(v);
      missedByViews[std::min(views, 2)] += areas(v);
      double edge = std::numeric_limits<double>::infinity();
      for (int b : outline) edge = std::min(edge, (trueSheet->V.row(b) - trueSheet->V.row(v)).norm());
      if (edge <= 5.0) missedNearEdge += areas(v);
    }
    // Is the missed area in the run's dense cloud (then meshing or clean-up lost it)?
    if (auto cloud = mesh::readPly(run / "dense" / "fused.ply"); cloud && cloud->V.rows() > 0) {
      std::unordered_map<std::int64_t, std::vector<std::pair<Eigen::Vector3d, double>>> cells;  // point, luma
      const bool coloured = cloud->C.rows() == cloud->V.rows();
      const auto key = [](const Eigen::Vector3d& p) {
        const auto c = [](double x) { return std::int64_t(std::floor(x)) + (1 << 20); };
        return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
      };
      for (Eigen::Index i = 0; i < cloud->V.rows(); ++i) {
        const Eigen::Vector3d q = aligned.block<3, 3>(0, 0) * cloud->V.row(i).transpose() + aligned.block<3, 1>(0, 3);
        const double luma = coloured ? 0.2126 * cloud->C(i, 0) + 0.7152 * cloud->C(i, 1) + 0.0722 * cloud->C(i, 2) : -1;
        cells[key(q)].emplace_back(q, luma);
      }
      double inCloud = 0;
      // Why clean-up drops what the cloud has: how dark those points are (the table test is
      // dark and within a few edges of the table plane) and how high the true sheet is there.
      std::vector<double> foundLuma, foundHeight;
      for (Eigen::Index v = 0; v < trueSheet->V.rows(); ++v) {
        if (!missedVertex[std::size_t(v)]) continue;
        const Eigen::Vector3d p = trueSheet->V.row(v).transpose();
        bool found = false;
        double luma = -1;
        for (int dx = -1; dx <= 1 && !found; ++dx)
          for (int dy = -1; dy <= 1 && !found; ++dy)
            for (int dz = -1; dz <= 1 && !found; ++dz) {
              const auto it = cells.find(key(p + Eigen::Vector3d(dx, dy, dz)));
              if (it == cells.end()) continue;
              for (const auto& [q, l] : it->second) {
                if (!found && (q - p).norm() <= 1.0) found = true, luma = l;
              }
            }
        if (!found) continue;
        inCloud += areas(v);
        cloudNear[std::size_t(v)] = true;
        foundLuma.push_back(luma);
        foundHeight.push_back(p.z());
      }
      std::printf("of the area farther than 1 mm, %.1f %% has a dense point (dense/fused.ply) within 1 mm\n",
                  100.0 * inCloud / std::max(missed, 1e-12));
      if (!foundLuma.empty()) {
        const auto median = [](std::vector<double> x) {
          std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(x.size() / 2), x.end());
          return x[x.size() / 2];
        };
        const double dark = reconstruct::TablePlaneOptions{}.darkLuma;
        const auto darker =
            std::count_if(foundLuma.begin(), foundLuma.end(), [&](double l) { return l >= 0 && l < dark; });
        std::printf("  those dense points: median luma %.0f (%.0f %% below %.0f, the clean-up's table darkness); the "
                    "true sheet there median %.2f mm above the table\n",
                    median(foundLuma), 100.0 * double(darker) / double(foundLuma.size()), dark, median(foundHeight));
      }
    }
    // The missed area by where the sheet lies over itself: how much of it the dense cloud has,
    // and how bright the second-brightest view that sees it is (stereo needs two views; 0 when
    // fewer than two see it or their photographs cannot be read).
    const std::vector<char> kind = overlapClasses(trueSheet->V);
    {
      const auto luma = lumaInViews(trueSheet->V, truth->cameras, trueSeen->visibility, folio / "images");
      double part[3] = {0, 0, 0}, missedPart[3] = {0, 0, 0}, cloudPart[3] = {0, 0, 0}, usablePart[3] = {0, 0, 0};
      std::vector<double> second[3];
      for (Eigen::Index v = 0; v < trueSheet->V.rows(); ++v) {
        const int k = kind[std::size_t(v)];
        part[k] += areas(v);
        if (usablySeen[std::size_t(v)]) usablePart[k] += areas(v);
        if (!missedVertex[std::size_t(v)]) continue;
        missedPart[k] += areas(v);
        if (cloudNear[std::size_t(v)]) cloudPart[k] += areas(v);
        const auto& l = luma[std::size_t(v)];
        second[k].push_back(l.size() >= 2 ? l[1] : 0.0);
      }
      for (int k : {1, 2, 0}) {
        std::printf("%s: %.1f %% of the sheet, %.1f %% of it seen by >= 2 views within 75 deg, %.1f %% of it farther "
                    "than 1 mm (%.1f %% of that has a dense point within "
                    "1 mm; the second-brightest view that sees its front: luma median %.0f, 10th percentile %.0f)\n",
                    k == 1 ? "under the fold's flap (hidden from above)" : k == 2 ? "the flap" : "the rest", 100.0 * part[k] / area,
                    100.0 * usablePart[k] / std::max(part[k], 1e-12),
                    100.0 * missedPart[k] / std::max(part[k], 1e-12), 100.0 * cloudPart[k] / std::max(missedPart[k], 1e-12),
                    reconstruct::test::quantile(second[k], 0.5), reconstruct::test::quantile(second[k], 0.1));
      }
    }
    std::printf("true sheet area seen by >= 2 true cameras: %.1f %%, of it within 1 mm of the result: %.1f %%\n",
                100.0 * seenTwice / area, 100.0 * seenTwiceWithin / std::max(seenTwice, 1e-12));
    std::printf("true sheet area whose front >= 2 true cameras see within 75 deg of its normal: %.1f %%, of it within "
                "1 mm of the result: %.1f %%\n",
                100.0 * seenUsably / area, 100.0 * seenUsablyWithin / std::max(seenUsably, 1e-12));
    std::printf("area farther than 1 mm (%.1f %% of the sheet): %.1f %% seen by >= 2 true cameras, %.1f %% by one, "
                "%.1f %% by none; %.1f %% within 5 mm of the sheet's outline; its distance to the result median "
                "%.2f mm, 90th %.2f mm\n",
                100.0 * missed / area, 100.0 * missedByViews[2] / std::max(missed, 1e-12),
                100.0 * missedByViews[1] / std::max(missed, 1e-12), 100.0 * missedByViews[0] / std::max(missed, 1e-12),
                100.0 * missedNearEdge / std::max(missed, 1e-12), reconstruct::test::quantile(missedGap, 0.5),
                reconstruct::test::quantile(missedGap, 0.9));
    if (argc > 3 && trueSheet->vertexScalars.count("flat_x") != 0) {
      if (auto s = writeMissedMap(argv[3], *trueSheet, missedVertex, cloudNear, kind); !s) std::fprintf(stderr, "%s\n", s.error().message.c_str());
      else std::printf("missed area on the page: %s (red: farther than 1 mm from the result, dark red: the dense cloud has it; "
                          "blue tint: under the fold's flap, green: the flap)\n", argv[3]);
    }
  }

  // Issue 6: the reconstruction's DPI and anisotropy (its own cameras, each vertex's
  // most-weighted camera, as `recto-cli quality` computes them) against the analytic values of
  // the true camera of the same photograph at the matching point of the true sheet (closest
  // point of the aligned vertex, the truth's vertex normals interpolated there, as synth's
  // dpi.ply uses vertex normals). Vertices over 1 mm from the true sheet are not compared.
  auto seen = reconstruct::seeSheet(sheet->V, sheet->F, ours->cameras, {}, JobContext::none());
  if (!seen) {
    std::fprintf(stderr, "bench_reconstruct_eval: %s\n", seen.error().message.c_str());
    return 2;
  }
  const quality::DpiMaps maps =
      quality::computeDpiMaps(sheet->V, seen->normals, ours->cameras, seen->visibility, seen->views, 1.0);
  std::map<std::string, const reconstruct::Camera*> trueCameras;
  for (const auto& c : truth->cameras) trueCameras[c.imageName] = &c;
  const Eigen::MatrixX3d trueNormals = mesh::vertexNormals(trueSheet->V, trueSheet->F);
  std::vector<double> dpiError, anisotropyError;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    if (!std::isfinite(maps.dpi(v)) || maps.camera(v) < 0) continue;
    const auto it = trueCameras.find(ours->cameras[std::size_t(maps.camera(v))].imageName);
    if (it == trueCameras.end()) continue;
    int face = -1;
    if (!(toTruth.distance(V.row(v).transpose(), &face) <= 1.0) || face < 0) continue;
    const Eigen::Vector3d a = trueSheet->V.row(trueSheet->F(face, 0)), b = trueSheet->V.row(trueSheet->F(face, 1)),
                          c = trueSheet->V.row(trueSheet->F(face, 2));
    const Eigen::Vector3d q = reconstruct::test::closestOnTriangle(V.row(v).transpose(), a, b, c);
    // The truth's normal field, as synth's dpi.ply uses it: vertex normals, here interpolated.
    const double twiceArea = (b - a).cross(c - a).norm();
    const Eigen::Vector3d w((b - q).cross(c - q).norm() / twiceArea, (c - q).cross(a - q).norm() / twiceArea,
                            (a - q).cross(b - q).norm() / twiceArea);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) n += w(k) * trueNormals.row(trueSheet->F(face, k)).transpose();
    n.normalize();
    if (n.dot(it->second->centre() - q) < 0) n = -n;
    const reconstruct::Sampling s = reconstruct::samplingAt(*it->second, q, n, 1.0);
    if (!(s.dpi > 0)) continue;
    dpiError.push_back(std::abs(maps.dpi(v) - s.dpi) / s.dpi);
    anisotropyError.push_back(std::abs(maps.anisotropy(v) - s.anisotropy) / s.anisotropy);
  }
  std::printf("QA maps vs the true cameras at the true sheet (%zu vertices): DPI relative error median %.2f %%, "
              "95th %.2f %%; anisotropy median %.2f %%, 95th %.2f %%\n",
              dpiError.size(), 100 * reconstruct::test::quantile(dpiError, 0.5),
              100 * reconstruct::test::quantile(dpiError, 0.95), 100 * reconstruct::test::quantile(anisotropyError, 0.5),
              100 * reconstruct::test::quantile(anisotropyError, 0.95));
  return textureAgainstPage(run, folio, aligned, *trueSheet, toTruth);
}
