#!/usr/bin/env bash
# Rebuilds assets/references/: one reference per shipped scene at quartet-bench's default size
# (128x128), each the mean of two independent halves (quartet-reference), then README.md's table
# from the JSON provenance files. Budgets are sample counts, not seconds, so the images are the
# same on any machine; the seconds in the table are what this machine took.
#   tools/make_references.sh [BUILD_DIR] [SCENE...]     (default: build, every scene)
#   tools/make_references.sh BUILD_DIR --readme-only     (the table from the JSON files only)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
tool="$build/bin/quartet-reference"
[[ -x $tool ]] || { echo "make_references: $tool not built (cmake --build $build --target quartet-reference)"; exit 1; }
out=assets/references
mkdir -p "$out"

# scene: method and per-half budget. The path tracer where it converges; uniform SPPM with many
# photons where a caustic seen through diffuse bounces (caustic-glass) leaves the path tracer
# with fireflies it cannot average away in the time; RAPT where light comes through a gap
# (door-ajar: the path tracer's 2 x 8000 spp left relMSE 0.006, README.head.md has the checks).
declare -A budget=(
  [cornell-box]="--method pt --spp 8000"
  [cornell-spheres]="--method pt --spp 4000"
  [door-ajar]="--method rapt --iterations 4000 --photons 100000"
  [caustic-glass]="--method sppm --iterations 100 --photons 1000000"
  [furnace]="--method pt --spp 512 --max-depth 64"
)
scenes=("$@")
[[ ${1:-} == --readme-only ]] && scenes=(none)
[[ ${#scenes[@]} -gt 0 ]] || scenes=(cornell-box cornell-spheres door-ajar caustic-glass furnace)
for s in "${scenes[@]}"; do
  [[ $s == none ]] && break
  [[ -n ${budget[$s]:-} ]] || { echo "make_references: no budget for scene '$s'"; exit 1; }
  # shellcheck disable=SC2086
  "$tool" "assets/scenes/$s.gltf" ${budget[$s]} --width 128 --height 128 --out "$out" --overwrite
  # NAME.direct.exr: emission and single-scattering direct light only (--max-depth 1), which the
  # bench subtracts to judge the photon term alone (the indirect light under next-event direct
  # light). Its provenance JSON stays in the temporary folder: the table lists the full images.
  direct=$(mktemp -d)
  "$tool" "assets/scenes/$s.gltf" --method pt --spp 2048 --max-depth 1 --width 128 --height 128 --out "$direct" --overwrite
  mv "$direct/$s.exr" "$out/$s.direct.exr"
  rm -rf "$direct"
done

python3 - "$out" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
rows = []
for j in sorted(out.glob("*.json")):
    d = json.loads(j.read_text())
    budget = (f"{d['sppPerHalf']} spp" if d["method"] == "pt"
              else f"{d['iterationsPerHalf']} it x {d['photonsPerIteration']:.0e} paths")
    secs = sum(d["secondsPerHalf"])
    rows.append(f"| {j.stem} | {d['method']} | {budget} | {d['width']}x{d['height']} | "
                f"{d['maxDepth']} | {secs:.0f} | {d['relMseBetweenHalves']:.3g} | "
                f"{d['estimatedRelMse']:.3g} | {d['meanValue']:.4g} |")
text = (out / "README.head.md").read_text() + "\n".join(rows) + "\n"
(out / "README.md").write_text(text)
PY
echo "make_references: wrote $out/README.md"
