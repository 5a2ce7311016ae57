#!/usr/bin/env bash
# The main job: installs what Recto needs, builds it, creates a demo book, synthesises a damaged
# folio with ground truth (recto-cli synth: photographs of a crumpled, fire-shrunk sheet on a
# velvet table), imports its photographs as side A1r's masters, imports a real photograph set
# (Sceaux castle from ../shared/data, when present) into A2r, verifies the book, checks the
# sampling resolution of the synthetic side against the archival thresholds and prints the
# catalogue summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
cli=build/release/app/recto-cli
work=build/demo
rm -rf "$work"
mkdir -p "$work"

echo "== synthetic folio (crumpled, seed 1) =="
$cli synth --preset crumpled --seed 1 --images 16 --width 1200 --triangles 30000 --out "$work/synth"

book="$work/demo.recto"
$cli book create "$book" --title "Demo book" --institution "Recto" --shelfmark "DEMO/1"
$cli folio add --book "$book" A1 A2 --group "Demo group"
$cli folio set --book "$book" A1 --planar-distortion 3 --shrinking 2 --gelatinisation G2 \
  --damage-notes "synthetic: fire-shrunk, creased, one overhanging fold"
$cli import --book "$book" --side A1r --operator "main-job" --lighting "three diffuse lights" "$work/synth/images"
photos="../shared/data/multiview/sceaux-castle/images"
if [ -d "$photos" ]; then
  $cli import --book "$book" --side A2r --role overview --operator "main-job" "$photos"
else
  echo "main-job: $photos not found; side A2r stays empty" >&2
fi
$cli fsck "$book"

echo
echo "== sampling quality of A1r (true geometry and cameras of the synthetic side) =="
echo "   (16 photographs of 1200 px cannot reach 300 DPI over a 300 mm sheet: expect 'fail';"
echo "    the heat map build/demo/quality-A1r/dpi.png shows where close-ups would be needed)"
$cli quality --mesh "$work/synth/truth/mesh.ply" --cameras "$work/synth/truth" --images "$work/synth/images" \
  --out "$work/quality-A1r"

echo
$cli book info "$book"
echo
$cli side list --book "$book"
echo
$cli events "$book" --limit 6
