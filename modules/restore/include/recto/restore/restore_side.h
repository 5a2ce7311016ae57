#pragma once
/// One restoration of a textured folio mesh, start to finish, as `recto-cli restore` and the
/// book's restore job run it: constraints (given, detected automatically, or both), the
/// injective solve, and the output folder — flat.obj (same vertices and faces in the same
/// order, x right, y up, z = 0, mm), flattened.tif (600 DPI by default, text upright, alpha =
/// sheet), flattened-normalised.tif when asked, constraints.json (everything used) and
/// report.json. The folder is built under a temporary name beside `outFolder` and renamed
/// into place when complete.
#include <filesystem>
#include <optional>
#include <string>

#include "recto/core/job_context.h"
#include "recto/core/result.h"
#include "recto/restore/auto_constraints.h"
#include "recto/restore/constraints.h"
#include "recto/restore/restoration.h"

namespace recto::restore {

struct RestoreSideOptions {
  std::optional<ConstraintSet> constraints;  ///< given constraints (a user's file)
  bool automatic = false;                    ///< add automatically detected constraints
  AutoConstraintOptions detection;
  std::optional<double> nominalXHeightMm;    ///< the book's; overrides the set's
  double dpi = 600.0;
  bool normaliseColour = false;
  [[nodiscard]] Status Check() const;
};

struct RestoreSideResult {
  RestoreReport report;
  ConstraintSet constraints;  ///< what the solve used
  std::string reportJson;     ///< report.json's text
  int rasterWidth = 0, rasterHeight = 0;
  double pageWidthMm = 0, pageHeightMm = 0;
  bool normalised = false;
};

/// Restores the textured mesh `meshPath` (OBJ with its texture) into `outFolder` (must not
/// exist or be empty). BadInput without any constraint source, or when detection finds no
/// writing; the solver's and writers' errors otherwise.
Result<RestoreSideResult> restoreTexturedMesh(const std::filesystem::path& meshPath,
                                              const std::filesystem::path& outFolder,
                                              const RestoreSideOptions& options,
                                              const JobContext& context = JobContext::none());

}  // namespace recto::restore
