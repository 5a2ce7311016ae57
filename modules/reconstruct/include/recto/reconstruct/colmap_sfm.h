#pragma once
/// Structure from motion with COLMAP's command-line tool, on CPU: feature extraction with the
/// camera model and the focal length prior from EXIF, matching, incremental mapping — all in
/// a run folder, with COLMAP's output parsed into progress and kept as a log.
#include <filesystem>
#include <string>

#include "recto/core/job_context.h"
#include "recto/reconstruct/affine_features.h"
#include "recto/core/result.h"
#include "recto/reconstruct/camera.h"
#include "recto/reconstruct/colmap_model.h"

namespace recto::reconstruct {

/// How images are paired for matching.
enum class MatcherKind {
  Automatic,   ///< exhaustive up to exhaustiveLimit images, sequential above
  Exhaustive,  ///< every pair; best for small sets in any order
  Sequential,  ///< neighbours in file-name order; for capture order with many images
};

/// Options of runColmapSfm; bound to `recto-cli reconstruct` flags.
struct SfmOptions {
  /// The colmap executable (default "colmap", looked up in PATH).
  std::string colmapExecutable = "colmap";
  /// Camera model to fit (default SIMPLE_RADIAL: one focal length and one radial term). RADIAL
  /// adds the second radial term that the synthetic lenses have, but on the crumpled set (seed 1)
  /// it registered 19 of 24 photographs, without a better sheet (RMS 0.44 mm, 87.7 % within
  /// 1 mm), so the simpler model stays the default.
  CameraModel cameraModel = CameraModel::SimpleRadial;
  /// One shared camera for all images (default false: a zoom lens changes the intrinsics).
  bool singleCamera = false;
  /// Pairing strategy (default automatic).
  MatcherKind matcher = MatcherKind::Automatic;
  /// Largest set matched exhaustively in automatic mode (default 60).
  int exhaustiveLimit = 60;
  /// Images whose longer side exceeds this are downscaled for feature extraction (default 3200).
  int maxImageSize = 3200;
  /// Threads COLMAP may use (default 0: all cores).
  int threads = 0;
  /// When every photograph has its focal length in EXIF, keep it rather than let bundle
  /// adjustment refine it (default false). Close-ups of a nearly flat sheet can hardly tell
  /// focal length from distance, and kept focal lengths put the synthetic crumpled set's
  /// cameras closer to their true places (centre RMS 18 → 10 mm); but EXIF focal lengths are
  /// rounded, and the sheet came out worse (75.6 % against 84.6 % within 1 mm, scale error
  /// 1.7 % against 1.0 %), so refining stays the default. Measured again with the chain of
  /// 2026-12-24 (bench/reconstruct/README.md): centre RMS 4.0 against 8.2 mm, but the sheet no
  /// better (89.4 % against 89.2 % within 1 mm, RMS 0.33 against 0.32 mm); and a real lens's
  /// EXIF focal length is its nominal one, which at close focus is not its pinhole focal length
  /// (sceaux-castle's EXIF prior is 5 % from its calibrated K).
  bool keepExifFocalLength = false;
  /// With refined focal lengths: hold them at their EXIF priors while the mapper registers
  /// image after image, and refine them in one bundle adjustment of the whole model afterwards
  /// (default false), so that a focal length is not fitted to the first few views alone. On
  /// the synthetic crumpled set (seed 1, bench_sfm, three runs each, 2026-12-24) the camera
  /// centres came out 6.6, 9.3 and 12.4 mm RMS from the truth against 15.5, 10.6 and 8.8 mm,
  /// but one run registered 23 of 24: not better beyond the mapper's own variation.
  bool refineFocalAfterMapping = false;
  /// Fewer registered images than this is a failure (default 3).
  int minRegisteredImages = 3;
  /// Photographs the mapper leaves out get affine-simulated SIFT features, are matched again
  /// and registered into the model, which is then bundle-adjusted (default true). Giving them
  /// to weakly matched close-ups before mapping was tried: IMG_0011 of the synthetic crumpled
  /// set then stayed out and the sheet came out worse (81.6 % against 84.6 % within 1 mm).
  bool rescueUnregistered = true;
  /// The features of that rescue.
  AffineFeatureOptions rescueFeatures;
  /// The focal-drift guard: a camera whose refined focal length ends farther than this
  /// (relative) from its EXIF prior is set back to the prior, with no distortion, and the model
  /// is bundle-adjusted again with every focal length and distortion held (default 0.1; 0:
  /// never). A real lens's EXIF focal length is rounded to the millimetre and breathes with
  /// focus by a few per cent, so smaller drifts are refinement, not error; the synthetic set's
  /// close-ups drifted by 11–63 %.
  double maxFocalDrift = 0.1;
  [[nodiscard]] Status Check() const;
};

/// What runColmapSfm produced.
struct SfmResult {
  SparseModel model;                   ///< the largest registered model
  std::filesystem::path modelFolder;   ///< the model it came from: runFolder/sparse/N (binary), sparse-rescued or sparse-guarded (text)
  int inputImages = 0;
  int registeredImages = 0;
  int rescuedImages = 0;                ///< registered only by the affine-feature rescue
  bool focalLengthsKept = false;        ///< the EXIF focal lengths were kept, not refined
  int affineImages = 0;                 ///< photographs given affine-simulated features
  bool rescueRan = false;               ///< some images were left out and the rescue ran
  std::string rescueProblem;            ///< why the rescue failed (the mapper's model stands); or empty
  int focalResets = 0;                  ///< cameras the focal-drift guard set back to their prior
  double seconds = 0.0;
};

/// Runs COLMAP on the photographs in `imageFolder`, writing database, sparse/ and log/ under
/// `runFolder`; images the mapper leaves out are rescued as SfmOptions::rescueUnregistered
/// says. Errors say which step failed and where the log is: colmap missing (NotFound),
/// crashed or failed (Internal), registered too few images (BadInput).
Result<SfmResult> runColmapSfm(const std::filesystem::path& imageFolder, const std::filesystem::path& runFolder,
                               const SfmOptions& options, const JobContext& context);

/// COLMAP's version line ("COLMAP 3.8 (Commit Unknown … without CUDA)"), from `colmap -h`,
/// with its output appended to `logFile`. NotFound when colmap cannot be started.
Result<std::string> colmapVersion(const std::string& executable, const std::filesystem::path& logFile);

}  // namespace recto::reconstruct
