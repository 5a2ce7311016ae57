#include "recto/restore/auto_constraints.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/LU>

#include "image_ops.h"
#include "recto/param/triangle_frames.h"
#include "recto/restore/restoration.h"

namespace recto::restore {

Status AutoConstraintOptions::Check() const {
  if (auto s = textImage.Check(); !s) return s;
  if (auto s = tracer.Check(); !s) return s;
  if (auto s = letters.Check(); !s) return s;
  if (auto s = slant.Check(); !s) return s;
  if (auto s = margins.Check(); !s) return s;
  if (auto s = edges.Check(); !s) return s;
  if (!(pointSpacingMm > 0) || !(pitchSpacingMm > 0)) return Error{ErrorCode::BadInput, "sample spacings must be positive"};
  return {};
}

namespace {

// Finds the lines' ink ends, restores once with what `out` holds so far and adds the ends that
// line up there as verticals, and (with findEdges) the straight runs of the outline there. A
// first restoration that fails adds none (the caller's solve reports why); only a stop is an
// error.
Status addMarginsAndEdges(const mesh::TriangleMesh& mesh, const AutoConstraintOptions& autoOptions,
                          AutoConstraintDetails& out, const JobContext& context) {
  const MarginOptions& options = autoOptions.margins;
  LineEndPoints starts, ends;
  for (const TracedBaseline& line : out.baselines) {
    const LineInkEnds e = lineInkEnds(out.image.grey, line, out.scale, options);
    out.lineEnds.push_back(e);
    starts.push_back(e.start ? out.image.surfacePoint(mesh.F, *e.start) : std::nullopt);
    ends.push_back(e.end ? out.image.surfacePoint(mesh.F, *e.end) : std::nullopt);
  }
  if (out.constraints.lines.empty()) return {};
  auto created = Restorer::create(mesh.V, mesh.F);
  if (!created || !created->setConstraints(out.constraints)) return {};
  auto restorer = std::make_shared<Restorer>(std::move(created).value());
  auto first = restorer->solve(context);
  if (!first) return first.error().code == ErrorCode::Cancelled ? Status(first.error()) : Status{};
  out.restorer = restorer;
  const double xh = first->report.restoredXHeightMm;
  if (!(xh > 0)) return {};
  for (const auto& [side, name] : {std::pair{&starts, "auto-margin-start"}, std::pair{&ends, "auto-margin-end"}}) {
    auto margins = chainAlignedEnds(*side, mesh.F, first->uv, xh, name, options);
    if (!margins) return margins.error();
    for (auto& v : *margins) out.constraints.verticals.push_back(std::move(v));
  }
  if (autoOptions.findEdges) {
    auto edges = findIntactEdges(mesh.F, first->uv, "auto-edge", autoOptions.edges);
    if (!edges) return edges.error();
    out.edges = std::move(*edges);
    for (const auto& line : out.edges.horizontals) out.constraints.lines.push_back(line);
    for (const auto& v : out.edges.verticals) out.constraints.verticals.push_back(v);
  }
  return {};
}

}  // namespace

Result<AutoConstraintDetails> detectConstraintsDetailed(const mesh::TriangleMesh& mesh, const TextureImage& texture,
                                                        const AutoConstraintOptions& options, const JobContext& context) {
  if (auto s = options.Check(); !s) return s.error();
  const auto stopped = [&] { return Error{ErrorCode::Cancelled, "detecting the constraints was stopped"}; };
  AutoConstraintDetails out;
  context.progress(0.0, "text image");
  auto image = makeTextImage(mesh, texture, options.textImage);
  if (!image) return image.error();
  out.image = std::move(*image);
  if (context.stopRequested()) return stopped();
  auto scale = estimateWritingScale(out.image.grey);
  if (!scale) return scale.error();
  out.scale = *scale;
  context.progress(0.3, "tracing baselines");

  BaselineTracer tracer(out.image.grey, out.scale, options.tracer);
  auto lines = tracer.traceAll();
  if (!lines) return lines.error();
  if (context.stopRequested()) return stopped();
  const double ppm = out.image.raster.pixelsPerMm;
  ConstraintSet& set = out.constraints;
  for (const TracedBaseline& line : *lines) {
    TextLine text;
    text.id = "auto-line-" + std::to_string(set.lines.size() + 1);
    const double x0 = line.points.front().x(), x1 = line.points.back().x();
    const int n = std::max(1, int(std::ceil((x1 - x0) / (options.pointSpacingMm * ppm))));
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + (x1 - x0) * i / n;
      if (auto p = out.image.surfacePoint(mesh.F, Eigen::Vector2d(x, baselineRowAt(line, x)))) text.points.push_back(*p);
    }
    if (text.points.size() < 2) continue;
    set.lines.push_back(std::move(text));
    out.baselines.push_back(line);
  }
  context.progress(0.55, "letter template");

  if (!options.templates.empty()) {
    out.letter = options.templates.front();
  } else {
    auto letter = buildLetterTemplate(out.image, out.scale, options.letters, options.source);
    if (!letter) return letter.error();
    out.letter = std::move(*letter);
  }
  if (context.stopRequested()) return stopped();
  context.progress(0.65, "letter detections");
  for (const LetterDetection& d : detectLetters(out.image, out.scale, out.letter, options.letters)) {
    auto at = out.image.surfacePoint(mesh.F, d.centrePx);
    if (!at) continue;
    ScaleSample s;
    s.id = "auto-letter-" + std::to_string(out.letters.size() + 1);
    s.kind = ScaleSample::Kind::Letter;
    s.at = *at;
    s.along = d.along;
    s.across = d.across;
    s.xHeightMm = d.xHeightMm;
    s.weight = std::clamp(d.ncc, 1e-3, 1.0);
    set.scales.push_back(s);
    out.letters.push_back(d);
  }
  if (context.stopRequested()) return stopped();
  context.progress(0.9, "line pitch");

  // Line pitch: the surface distance from each line to the next one below, measured along the
  // image's vertical (across the text) through the per-face scale.
  struct Pitch {
    Eigen::Vector2d mid;
    SurfacePoint at;
    double surfaceMm;
  };
  std::vector<Pitch> pitches;
  const double pitchPx = out.scale.linePitchPx;
  for (std::size_t a = 0; a < out.baselines.size(); ++a) {
    const auto& line = out.baselines[a];
    const double x0 = line.points.front().x(), x1 = line.points.back().x();
    for (double x = x0 + 0.5 * options.pitchSpacingMm * ppm; x < x1; x += options.pitchSpacingMm * ppm) {
      const double y = baselineRowAt(line, x);
      double below = std::nan("");
      for (std::size_t b = 0; b < out.baselines.size(); ++b) {
        if (b == a) continue;
        const double yb = baselineRowAt(out.baselines[b], x);
        if (std::isfinite(yb) && yb > y && (!std::isfinite(below) || yb < below)) below = yb;
      }
      if (!std::isfinite(below) || below - y < 0.5 * pitchPx || below - y > 1.6 * pitchPx) continue;
      constexpr int kSteps = 8;
      double length = 0;
      bool ok = true;
      for (int k = 0; k < kSteps && ok; ++k) {
        const auto spp = out.image.surfacePerPixel(Eigen::Vector2d(x, y + (below - y) * (k + 0.5) / kSteps));
        if (!spp) ok = false;
        else length += spp->y() * (below - y) / kSteps;
      }
      const Eigen::Vector2d mid(x, 0.5 * (y + below));
      const auto at = out.image.surfacePoint(mesh.F, mid);
      if (ok && at) pitches.push_back({mid, *at, length});
    }
  }
  // Pitch / x-height from the letters nearby gives the pitch in template units.
  std::vector<double> ratios;
  for (const Pitch& p : pitches) {
    std::vector<double> near;
    for (const LetterDetection& d : out.letters) {
      if ((d.centrePx - p.mid).norm() < 2.0 * pitchPx) near.push_back(d.xHeightMm);
    }
    if (near.size() >= 2) ratios.push_back(p.surfaceMm / detail::median(near));
  }
  if (!pitches.empty()) {
    std::vector<double> lengths;
    for (const Pitch& p : pitches) lengths.push_back(p.surfaceMm);
    const double unit = ratios.size() >= 5 ? detail::median(ratios) * out.letter.xHeightMm : detail::median(lengths);
    for (const Pitch& p : pitches) {
      ScaleSample s;
      s.id = "auto-pitch-" + std::to_string(set.scales.size() + 1);
      s.kind = ScaleSample::Kind::LinePitch;
      s.at = p.at;
      s.across = p.surfaceMm / unit;
      s.weight = 1.0;
      set.scales.push_back(s);
    }
  }
  if (options.findSlant) {
    context.progress(0.92, "slant");
    // Image vectors onto the surface: the inverse of the text image's map in each face's frame.
    const auto jacobians = param::mapJacobians(param::triangleFrames(mesh.V, mesh.F), mesh.F, out.image.uv);
    for (const SlantDetection& d : detectSlants(out.image.grey, out.baselines, out.scale, options.slant)) {
      auto at = out.image.surfacePoint(mesh.F, d.centrePx);
      if (!at) continue;
      const Eigen::Matrix2d& J = jacobians[std::size_t(at->face)];
      if (!(std::abs(J.determinant()) > 0)) continue;
      ScaleSample s;
      s.id = "auto-slant-" + std::to_string(out.slants.size() + 1);
      s.kind = ScaleSample::Kind::Slant;
      s.at = *at;
      s.lean = surfaceLean(d, J.inverse());
      s.weight = std::clamp(d.sharpness, 1e-3, 1.0);
      set.scales.push_back(s);
      out.slants.push_back(d);
    }
  }
  if (options.findMargins) {
    context.progress(0.95, "margins");
    if (auto s = addMarginsAndEdges(mesh, options, out, context); !s) return s.error();
  }
  context.progress(1.0, "constraints");
  return out;
}

Result<ConstraintSet> detectConstraints(const mesh::TriangleMesh& mesh, const TextureImage& texture,
                                        const AutoConstraintOptions& options, const JobContext& context) {
  auto details = detectConstraintsDetailed(mesh, texture, options, context);
  if (!details) return details.error();
  return std::move(details->constraints);
}

}  // namespace recto::restore
