#!/usr/bin/env bash
# Two or more builds of quartet-render on the same renders, interleaved: each round runs every
# BIN on SCENE x method back to back, so load from other work on the shared cores falls on all
# alike; prints each run's whole-render seconds (stats.elapsedSeconds) and the median over the
# rounds per BIN. The before/after figures of docs/performance.md ("A chain path's cost").
#   tools/compare_binaries.sh ROUNDS SCENE BIN...   (env: METHODS, SIZE, ITERS, RADIUS_SCALE)
set -euo pipefail
rounds=$1 scene=$2; shift 2
methods=${METHODS:-sppm rapt fourchain} size=${SIZE:-128} iters=${ITERS:-20}
radius=${RADIUS_SCALE:-1.33}
work=$(mktemp -d /tmp/quartet-compare.XXXXXX)
trap 'rm -rf "$work"' EXIT
for m in $methods; do
  : >"$work/runs"
  for ((r = 1; r <= rounds; r++)); do
    line="$m round $r:"
    i=0
    for bin in "$@"; do
      i=$((i + 1))
      "$bin" "$scene" --method "$m" --width "$size" --height "$size" --iterations "$iters" \
        --threads 2 --radius-scale "$radius" --out "$work/x" --overwrite >/dev/null 2>&1
      s=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['stats']['elapsedSeconds'])" "$work/x.json")
      echo "$i $s" >>"$work/runs"
      line="$line $s"
    done
    echo "$line"
  done
  python3 - "$work/runs" "$m" "$@" <<'PY'
import statistics, sys
runs, method, bins = sys.argv[1], sys.argv[2], sys.argv[3:]
seconds = [[] for _ in bins]
for line in open(runs):
    i, s = line.split()
    seconds[int(i) - 1].append(float(s))
first = statistics.median(seconds[0])
for b, s in zip(bins, seconds):
    med = statistics.median(s)
    print(f"{method} median {b}: {med:.3f} s ({med / first:.2f}x the first)")
PY
done
