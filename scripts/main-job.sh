#!/usr/bin/env bash
# The main job: installs what Recto needs, builds it, creates a demo book, synthesises a damaged
# folio with ground truth (recto-cli synth: 24 photographs of a crumpled, fire-shrunk sheet on a
# velvet table), imports them as side A1r's masters, imports a real photograph set (Sceaux
# castle from ../shared/data, when present) into A2r, reconstructs A1r (COLMAP, colour-checker
# scale, CPU dense stereo, Poisson, clean-up, texture), writes its QA report and prints the
# pass/fail line, restores it from its own reconstruction with automatic constraints, verifies
# the book and prints the catalogue summary.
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
$cli synth --preset crumpled --seed 1 --out "$work/synth"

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
echo "== reconstruction of A1r from its 24 photographs =="
$cli reconstruct --book "$book" --side A1r

echo
echo "== QA of A1r's reconstruction =="
$cli quality --book "$book" --side A1r

echo
echo "== restoration of A1r (automatic constraints from its own reconstruction) =="
# The automatic detectors are the weakest part (issue 7): a failure here is reported, and the
# reconstruction and QA report stand.
$cli restore --book "$book" --side A1r --auto --normalise-colour ||
  echo "main-job: the automatic restoration of A1r failed (message above)" >&2

echo
$cli book info "$book"
echo
$cli side list --book "$book"
echo
$cli quality --book "$book" --all
echo
$cli events "$book" --limit 12
