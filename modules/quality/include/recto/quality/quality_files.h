#pragma once
/// The QA files of one mesh and its cameras, as `recto-cli quality` and the book's QA job
/// write them into a folder: quality.ply (the input vertices in order, with dpi, anisotropy,
/// best_dpi, best_image), quality.json (figures, histograms, worst regions for the
/// most-weighted and the best-resolution camera), dpi.png and anisotropy.png (heat maps on a
/// fixed scale), dpi-histogram.png and anisotropy-histogram.png, and report.html (one page a
/// cataloguer can file with the side).
#include <filesystem>
#include <string>
#include <vector>

#include "recto/core/result.h"
#include "recto/mesh/triangle_mesh.h"
#include "recto/quality/quality_report.h"
#include "recto/quality/worst_regions.h"
#include "recto/reconstruct/colmap_model.h"
#include "recto/reconstruct/sheet_texture.h"

namespace recto::quality {

/// What the report is about, for its title and header.
struct ReportHeader {
  std::string title = "Reconstruction quality";
  std::string subject;      ///< e.g. "Great Parchment Book, side A1r"
  std::string source;       ///< the mesh or reconstruction folder
  std::string createdUtc;
  std::string agent;
};

struct QualityFiles {
  QualitySummary weighted;               ///< most-weighted camera (the texture's)
  QualitySummary sharpest;               ///< best-resolution camera
  std::vector<WorstRegion> worst;        ///< below the minimum, most-weighted camera
  std::string json;                      ///< quality.json's text
};

/// Computes the maps for `mesh` (model units; `mmPerUnit` converts) seen as `seen` by
/// `model`'s cameras, and writes the files into `folder` (created if missing).
Result<QualityFiles> writeQualityFiles(const mesh::TriangleMesh& mesh, const reconstruct::SparseModel& model,
                                       const reconstruct::SeenSheet& seen, double mmPerUnit,
                                       const QualityThresholds& thresholds, const ReportHeader& header,
                                       const std::filesystem::path& folder);

}  // namespace recto::quality
