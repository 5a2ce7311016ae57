#!/usr/bin/env bash
# Every user-visible string in ui/ and app/ has a German and a French translation: extract the
# strings afresh with lupdate into copies of the .ts files and count what is left unfinished.
set -euo pipefail
lupdate="$1"; source="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$source"/translations/recto_de.ts "$source"/translations/recto_fr.ts "$work"/
"$lupdate" -silent -no-obsolete -locations none "$source"/ui "$source"/app -ts "$work"/recto_de.ts "$work"/recto_fr.ts
status=0
for ts in "$work"/recto_de.ts "$work"/recto_fr.ts; do
  missing=$(grep -c 'type="unfinished"' "$ts" || true)
  if [ "$missing" -ne 0 ]; then
    echo "$(basename "$ts"): $missing strings without a translation:"
    grep -B2 'type="unfinished"' "$ts" | grep '<source>' | sed 's/^ */  /'
    status=1
  fi
done
exit $status
