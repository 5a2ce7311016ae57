#include "recto/reconstruct/sheet_gaps.h"

#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include "recto/capture/image_thumbnail.h"
#include "recto/core/log.h"
#include "recto/core/statistics.h"
#include "recto/mesh/topology.h"
#include "recto/reconstruct/visibility.h"
#include "sheet_remesh.h"

namespace recto::reconstruct {
namespace fs = std::filesystem;
namespace {

double lumaAt(const capture::RgbImage& image, const Eigen::Vector2d& pixel) {
  const int i = std::clamp(int(pixel.x()), 0, image.width - 1), j = std::clamp(int(pixel.y()), 0, image.height - 1);
  const std::uint8_t* p = &image.pixels[(std::size_t(j) * std::size_t(image.width) + std::size_t(i)) * 3];
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// Barycentric points at which a patch face is looked at: its centroid and one near each corner.
const Eigen::Vector3d kSpread[] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};

}  // namespace

Status DataGapOptions::Check() const {
  if (!(darkLuma >= 0 && darkLuma <= 255)) return Error{ErrorCode::BadInput, "DataGapOptions.darkLuma must be in [0, 255]"};
  if (minViews < 1 || minSamples < 1) return Error{ErrorCode::BadInput, "DataGapOptions.minViews and minSamples must be positive"};
  if (!(sheetShare > 0 && sheetShare <= 1)) return Error{ErrorCode::BadInput, "DataGapOptions.sheetShare must be in (0, 1]"};
  if (!(minPatchFacing >= -1 && minPatchFacing < 1)) {
    return Error{ErrorCode::BadInput, "DataGapOptions.minPatchFacing must be in [-1, 1)"};
  }
  if (imageSize < 16) return Error{ErrorCode::BadInput, "DataGapOptions.imageSize must be at least 16"};
  return {};
}

Result<DataGapReport> closeDataGaps(mesh::TriangleMesh& sheet, const std::vector<Camera>& cameras,
                                    const fs::path& imageFolder, const DataGapOptions& options,
                                    const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  DataGapReport report;
  const Eigen::Index nv = sheet.V.rows(), nf = sheet.F.rows();
  auto loops = mesh::boundaryLoops(sheet.F, int(nv));
  if (loops.size() < 2 || cameras.empty()) return report;
  // The outline is the longest loop; every other one is a hole.
  std::vector<double> length(loops.size());
  for (std::size_t i = 0; i < loops.size(); ++i) length[i] = mesh::loopLength(sheet.V, loops[i]);
  const std::size_t outline = std::size_t(std::max_element(length.begin(), length.end()) - length.begin());
  loops.erase(loops.begin() + std::ptrdiff_t(outline));
  report.holes = int(loops.size());

  // Every hole closed tentatively; patch i is faces [first[i], first[i] + added[i]).
  Eigen::MatrixX3d V = sheet.V;
  Eigen::MatrixX3i F = sheet.F;
  std::vector<Eigen::Index> added;
  if (auto s = detail::fillHolesFaired(V, F, loops, added); !s) return s.error();
  std::vector<Eigen::Index> first(loops.size(), nf);
  for (std::size_t i = 1; i < loops.size(); ++i) first[i] = first[i - 1] + added[i - 1];
  // A faired patch can fold back over a twisted outline; a folded patch is no sheet, and the
  // restoration cannot flatten it. It must face the way the sheet around the hole faces.
  std::vector<char> folded(loops.size(), 0);
  {
    const Eigen::MatrixX3d faceNormal = mesh::faceNormals(V, F);
    std::vector<int> holeOf(std::size_t(nv), -1);  // the hole whose outline a vertex is on
    for (std::size_t i = 0; i < loops.size(); ++i) {
      for (int v : loops[i]) holeOf[std::size_t(v)] = int(i);
    }
    // The sheet's faces touching each outline, in one pass.
    std::vector<Eigen::RowVector3d> around(loops.size(), Eigen::RowVector3d::Zero());
    for (Eigen::Index f = 0; f < nf; ++f) {
      const int h0 = holeOf[std::size_t(F(f, 0))], h1 = holeOf[std::size_t(F(f, 1))], h2 = holeOf[std::size_t(F(f, 2))];
      if (h0 >= 0) around[std::size_t(h0)] += faceNormal.row(f);  // once per hole it touches
      if (h1 >= 0 && h1 != h0) around[std::size_t(h1)] += faceNormal.row(f);
      if (h2 >= 0 && h2 != h0 && h2 != h1) around[std::size_t(h2)] += faceNormal.row(f);
    }
    for (std::size_t i = 0; i < loops.size(); ++i) {
      const Eigen::RowVector3d facing = around[i].normalized();
      for (Eigen::Index f = first[i]; f < first[i] + added[i]; ++f) {
        if (!(faceNormal.row(f).dot(facing) > options.minPatchFacing)) folded[i] = 1;
      }
    }
  }
  context.progress(0.0, "looking into the holes");
  const Eigen::MatrixX3d N = normalsFacingCameras(V, mesh::vertexNormals(V, F), cameras);
  VisibilityOptions seeing;
  seeing.erode = false;
  auto visibility = computeVisibility(V, F, N, cameras, seeing, context.slice(0.0, 0.5));
  if (!visibility) return visibility.error();

  // Per hole, the cameras' votes: parchment (true) or velvet (false).
  std::vector<std::vector<bool>> votes(loops.size());
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    if (context.stopRequested()) return Error{ErrorCode::Cancelled, "stopped"};
    context.progress(0.5 + 0.5 * double(c) / double(cameras.size()), "looking into the holes from " + cameras[c].imageName);
    std::optional<capture::RgbImage> photo;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      // Points spread over the patch's faces that the camera sees whole.
      std::vector<Eigen::Vector2d> pixels;
      for (Eigen::Index f = first[i]; f < first[i] + added[i]; ++f) {
        if (!(visibility->sees(c, F(f, 0)) && visibility->sees(c, F(f, 1)) && visibility->sees(c, F(f, 2)))) continue;
        for (const Eigen::Vector3d& w : kSpread) {
          const Eigen::Vector3d p = w(0) * V.row(F(f, 0)) + w(1) * V.row(F(f, 1)) + w(2) * V.row(F(f, 2));
          pixels.push_back(cameras[c].project(p));
        }
      }
      if (int(pixels.size()) < options.minSamples) continue;
      if (!photo) {
        auto read = capture::readThumbnail(imageFolder / cameras[c].imageName, options.imageSize);
        if (!read) return Error{ErrorCode::BadInput, "cannot read photograph " + cameras[c].imageName + ": " + read.error().message};
        photo = std::move(read).value();
      }
      const double scale = double(photo->width) / double(cameras[c].intrinsics.width);
      std::vector<double> luma;
      for (const Eigen::Vector2d& p : pixels) luma.push_back(lumaAt(*photo, scale * p));
      votes[i].push_back(median(std::move(luma)) >= options.darkLuma);
    }
  }

  // Keep the patches of the gaps; their new vertices are renumbered after the sheet's.
  std::vector<int> renumber(std::size_t(V.rows()), -1);
  std::vector<Eigen::RowVector3d> newVertices;
  std::vector<Eigen::RowVector3i> newFaces;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const int views = int(votes[i].size());
    const int parchment = int(std::count(votes[i].begin(), votes[i].end(), true));
    if (folded[i] != 0) {
      ++report.folded;
      continue;
    }
    if (views < options.minViews) {
      ++report.unseen;
      continue;
    }
    if (parchment < options.sheetShare * views) {
      ++report.seeThrough;
      continue;
    }
    ++report.closed;
    for (Eigen::Index f = first[i]; f < first[i] + added[i]; ++f) {
      Eigen::RowVector3i face;
      for (int k = 0; k < 3; ++k) {
        int v = F(f, k);
        if (v >= nv) {
          if (renumber[std::size_t(v)] < 0) {
            renumber[std::size_t(v)] = int(nv + Eigen::Index(newVertices.size()));
            newVertices.push_back(V.row(v));
          }
          v = renumber[std::size_t(v)];
        }
        face(k) = v;
      }
      newFaces.push_back(face);
    }
  }
  report.addedFaces = Eigen::Index(newFaces.size());
  if (!newFaces.empty()) {
    sheet.V.conservativeResize(nv + Eigen::Index(newVertices.size()), 3);
    for (std::size_t k = 0; k < newVertices.size(); ++k) sheet.V.row(nv + Eigen::Index(k)) = newVertices[k];
    sheet.F.conservativeResize(nf + Eigen::Index(newFaces.size()), 3);
    for (std::size_t k = 0; k < newFaces.size(); ++k) sheet.F.row(nf + Eigen::Index(k)) = newFaces[k];
    sheet.C.resize(0, 3);
    sheet.TC.resize(0, 2);
    sheet.FTC.resize(0, 3);
    sheet.texture.clear();
    sheet.vertexScalars.clear();
    sheet.faceScalars.clear();
  }
  sheet.N = mesh::vertexNormals(sheet.V, sheet.F);
  log::info("reconstruct", "holes: " + std::to_string(report.holes) + ", of which " + std::to_string(report.closed) +
                               " closed (the photographs show parchment across them), " +
                               std::to_string(report.seeThrough) + " kept (the table shows through), " +
                               std::to_string(report.unseen) + " kept (too few views), " +
                               std::to_string(report.folded) + " kept (the patch would fold)");
  context.progress(1.0, "holes judged");
  return report;
}

}  // namespace recto::reconstruct
