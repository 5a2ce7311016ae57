#pragma once
/// Where a side falls short: connected regions of the sheet sampled below a DPI threshold (or
/// seen by no camera), largest first, each with its area, its place on the sheet and what kind
/// of place it is (edge, fold or crease, interior), so a photographer knows what to retake.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace recto::quality {

struct WorstRegion {
  double areaMm2 = 0.0;
  double meanDpi = 0.0;            ///< over the region's seen vertices (0 when none is seen)
  double unseenFraction = 0.0;     ///< share of the region's area that no camera sees
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< area-weighted, the mesh's frame (mm)
  std::string kind;                ///< "edge", "fold or crease", "interior"
  std::string place;               ///< on the top-down view: "top left", "centre", "bottom right" …
};

/// Regions of `dpi` (#V, NaN = unseen) below `thresholdDpi` on (V in mm, F), at most
/// `maxRegions`, ignoring regions smaller than `minAreaMm2`. N: vertex normals (#V×3) for the
/// fold test; "top" is +y of the mesh's frame (the table frame: the synthetic page's top edge).
std::vector<WorstRegion> worstRegions(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& N,
                                      const Eigen::VectorXd& dpi, double thresholdDpi, int maxRegions = 5,
                                      double minAreaMm2 = 25.0);

}  // namespace recto::quality
