#pragma once
/// Colour normalisation of a flattened raster: per channel, divides by a smooth field of the
/// parchment colour — the 95th percentile of the channel over the sheet pixels (alpha > 0) in
/// a disk around each point — and multiplies by that field's median, so ink-free parchment
/// becomes uniform (stains, scorch and uneven light flattened out) while detail finer than
/// the disk (ink, pores, fibres) stays. The field is computed on a coarse grid of disk centres
/// and interpolated bilinearly; nodes whose disk holds too few sheet pixels take their value
/// from the nearest filled nodes.
#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/restore/flat_raster.h"

namespace recto::restore {

/// Options of normaliseColour.
struct ColourNormaliseOptions {
  double radiusMm = 8.0;      ///< disk radius: larger than letters, smaller than stains
  double gridStepMm = 2.0;    ///< spacing of the coarse grid of disk centres
  double percentile = 0.95;   ///< which order statistic counts as bare parchment
  int maxSamplesPerDisk = 4000;  ///< pixels read per disk (a regular subsample beyond this)
  int minSamplesPerDisk = 30;    ///< fewer sheet pixels than this: the node is filled from neighbours
  [[nodiscard]] Status Check() const;
};

/// A normalised copy of `raster` (alpha and geometry unchanged). BadInput for bad options or
/// a raster without sheet pixels; Cancelled when stopped.
Result<FlatRaster> normaliseColour(const FlatRaster& raster, const ColourNormaliseOptions& options = {},
                                   const JobContext& context = JobContext::none());

}  // namespace recto::restore
