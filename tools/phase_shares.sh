#!/usr/bin/env bash
# Where an iteration's wall time goes once the render is under way: quartet-render's phase totals
# (stats.secondsPerPhaseTotal) of a long and a short run, differenced, so the first iteration's
# radius probe and chain seeding (one-off costs) drop out. Prints per scene and method the
# milliseconds per iteration of each phase and the share outside the light pass.
#   tools/phase_shares.sh BIN SCENE...   (env: METHODS, SIZE, SHORT, LONG)
set -euo pipefail
bin=$1; shift
methods=${METHODS:-sppm fourchain} size=${SIZE:-128} short=${SHORT:-5} long=${LONG:-25}
work=$(mktemp -d /tmp/quartet-phases.XXXXXX)
trap 'rm -rf "$work"' EXIT
echo "| scene | method | size | camera pass ms | grid ms | chain setup ms | film ms | light pass ms | outside the light pass |"
echo "|---|---|---|---|---|---|---|---|---|"
for scene in "$@"; do
  for m in $methods; do
    for n in "$short" "$long"; do
      "$bin" "$scene" --method "$m" --width "$size" --height "$size" --iterations "$n" \
        --threads 2 --out "$work/$n" --overwrite --quiet >/dev/null 2>&1
    done
    python3 - "$work/$short.json" "$work/$long.json" "$scene" "$m" "$size" "$((long - short))" <<'PY'
import json, os, sys
a, b = (json.load(open(p))['stats']['secondsPerPhaseTotal'] for p in sys.argv[1:3])
scene, method, size, n = os.path.basename(sys.argv[3]).split('.')[0], sys.argv[4], sys.argv[5], int(sys.argv[6])
ms = {k: 1000 * (b[k] - a[k]) / n for k in b}
outside = sum(v for k, v in ms.items() if k != 'lightPass')
total = outside + ms['lightPass']
print(f"| {scene} | {method} | {size}² | {ms['cameraPass']:.1f} | {ms['gridBuild']:.1f} | "
      f"{ms['chainSetup']:.1f} | {ms['filmUpdate']:.1f} | {ms['lightPass']:.1f} | {100 * outside / total:.1f}% |")
PY
  done
done
