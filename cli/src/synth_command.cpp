// recto-cli synth: a synthetic damaged folio with ground truth (modules/synth).
#include <nlohmann/json.hpp>

#include <charconv>
#include <iostream>

#include "command.h"
#include "recto/synth/synthesize.h"

namespace recto::cli {
namespace {

int synth(const Args& args) {
  if (!args.positionals().empty()) return fail({ErrorCode::BadInput, "synth takes no positional arguments (use --out DIR)"});
  synth::SynthOptions options;
  if (auto preset = args.value("preset")) {
    auto parsed = synth::parsePreset(*preset);
    if (!parsed) return fail({ErrorCode::BadInput, "--preset must be flat, curled, shrunk or crumpled, not \"" + *preset + "\""});
    options.preset = *parsed;
  }
  if (auto seed = args.value("seed")) {
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(seed->data(), seed->data() + seed->size(), value);
    if (seed->empty() || ec != std::errc() || end != seed->data() + seed->size()) {
      return fail({ErrorCode::BadInput, "--seed must be a non-negative whole number, not \"" + *seed + "\""});
    }
    options.seed = value;
  }
  auto out = args.required("out");
  if (!out) return fail(out.error());
  auto images = args.integer("images", 1, 1000);
  if (!images) return fail(images.error());
  if (*images) options.images = **images;
  auto width = args.integer("width", 160, 12000);
  if (!width) return fail(width.error());
  if (*width) options.width = **width;
  auto dpi = args.integer("dpi", 50, 600);
  if (!dpi) return fail(dpi.error());
  if (*dpi) options.dpi = **dpi;
  auto triangles = args.integer("triangles", 200, 2000000);
  if (!triangles) return fail(triangles.error());
  if (*triangles) options.triangles = **triangles;
  auto spp = args.integer("spp", 4, 256);
  if (!spp) return fail(spp.error());
  if (*spp) options.render.samplesPerPixel = **spp;
  auto threads = args.integer("threads", 1, 256);
  if (!threads) return fail(threads.error());
  if (*threads) options.threads = **threads;
  if (args.flag("no-bearings")) options.scene.ballBearings = false;
  if (auto s = options.Check(); !s) return fail(s.error());

  Result<synth::SynthSummary> summary = Error{ErrorCode::Internal, "not run"};
  {
    TerminalProgress progress(!args.flag("json"));  // Ctrl+C stops the render and removes partial files
    summary = synth::synthesizeFolio(options, *out, progress.context());
  }
  if (!summary) return fail(summary.error());
  const synth::SynthSummary& s = *summary;
  if (args.flag("json")) {
    printJson(nlohmann::json{{"out", s.folder.string()},
                             {"preset", synth::presetName(options.preset)},
                             {"seed", options.seed},
                             {"images", s.images},
                             {"image_size", {s.width, s.height}},
                             {"page_pixels", {s.pageWidth, s.pageHeight}},
                             {"page_dpi", options.dpi},
                             {"vertices", s.vertices},
                             {"faces", s.faces},
                             {"atlas_size", {s.atlasWidth, s.atlasHeight}},
                             {"median_dpi", s.medianDpi},
                             {"seen_fraction", s.seenFraction},
                             {"stretch_range", {s.minStretch, s.maxStretch}},
                             {"seconds", s.seconds}}.dump(2));
  } else {
    std::cout << "synthesised a " << synth::presetName(options.preset) << " folio (seed " << options.seed << ") in "
              << s.folder.string() << ": " << s.images << " images of " << s.width << "x" << s.height << ", "
              << s.faces << " triangles, median " << int(s.medianDpi + 0.5) << " DPI, " << s.seconds << " s\n";
  }
  return kExitOk;
}

}  // namespace

std::vector<Command> synthCommands() {
  return {
      {"synth", "--out DIR [--preset P] [--seed N] [options]",
       "Generate a synthetic damaged folio: photographs in DIR/images and ground truth in DIR/truth.",
       {{"out", true, "DIR: output folder (must not exist or be empty) (required)"},
        {"preset", true, "P: flat, curled, shrunk or crumpled (default crumpled)"},
        {"seed", true, "N: random seed; the same seed gives identical files (default 1)"},
        {"images", true, "N: number of photographs (default 24)"},
        {"width", true, "PX: photograph width in pixels, height 2/3 of it (default 1600)"},
        {"dpi", true, "D: page resolution, 50-600 (default 300)"},
        {"triangles", true, "T: about how many triangles the sheet mesh has (default 50000)"},
        {"spp", true, "N: samples per pixel, at least 4 (default 4)"},
        {"threads", true, "N: worker threads (default: all cores)"},
        {"no-bearings", false, "leave out the ring of ball bearings"}},
       synth},
  };
}

}  // namespace recto::cli
