#!/usr/bin/env bash
# The main job: installs what Recto needs, builds it, creates a demo book, imports a real
# photograph set (Sceaux castle from ../shared/data, or photographs made here with oiiotool
# when that folder is absent), verifies it and prints the catalogue summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
cli=build/release/app/recto-cli
work=build/demo
rm -rf "$work"
mkdir -p "$work/photos"

photos="../shared/data/multiview/sceaux-castle/images"
if [ ! -d "$photos" ]; then
  echo "main-job: $photos not found; making 12 photographs with oiiotool" >&2
  photos="$work/photos"
  for i in $(seq -w 1 12); do
    oiiotool --pattern fill:topleft=0.8,0.7,0.5:topright=0.6,0.5,0.3:bottomleft=0.7,0.6,0.4:bottomright=0.3,0.2,0.1 \
      4000x3000 3 --text:x=400:y=1500:size=300:color=0.2,0.1,0.05 "Folio A1r, view $i" \
      --attrib Make "Canon" --attrib Model "Canon EOS 5D Mark III" --attrib Exif:FocalLength 50.0 \
      --attrib Exif:PhotographicSensitivity 200 --attrib ExposureTime 0.008 -d uint8 -o "$photos/IMG_00$i.JPG"
  done
fi

book="$work/demo.recto"
$cli book create "$book" --title "Demo book" --institution "Recto" --shelfmark "DEMO/1"
$cli folio add --book "$book" A1 A2 A3 --group "Demo group"
$cli folio set --book "$book" A1 --planar-distortion 3 --shrinking 2 --gelatinisation G2 --damage-notes "fire damage at the lower edge"
$cli import --book "$book" --side A1r --operator "main-job" --lighting "three diffuse lights" "$photos"
$cli fsck "$book"
echo
$cli book info "$book"
echo
$cli side list --book "$book"
echo
$cli events "$book" --limit 5
