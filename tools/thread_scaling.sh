#!/usr/bin/env bash
# Whole-render thread scaling of the photon methods (the target: >= 1.9x from one thread to two at
# 512²). Each round runs every BIN x method at one thread and then at two, back to back, so a
# round's ratio pairs two runs taken moments apart; the shared cores' load drifts between
# rounds, so the median over rounds of the paired ratios is the figure (the spread is printed),
# with the ratio of the fastest runs at each thread count beside it.
#   tools/thread_scaling.sh ROUNDS SCENE BIN...     (env: METHODS, SIZE, ITERS)
set -euo pipefail
rounds=$1 scene=$2; shift 2
methods=${METHODS:-sppm rapt fourchain} size=${SIZE:-512} iters=${ITERS:-6}
work=$(mktemp -d /tmp/quartet-scaling.XXXXXX)
trap 'rm -rf "$work"' EXIT
for ((r = 1; r <= rounds; r++)); do
  for m in $methods; do
    for bin in "$@"; do
      for t in 1 2; do
        "$bin" "$scene" --method "$m" --width "$size" --height "$size" --iterations "$iters" \
          --threads "$t" --out "$work/x$t.png" --overwrite >/dev/null 2>&1
        python3 - "$work/x$t.png.json" "$bin" "$m" "$t" >>"$work/runs" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))["stats"]
p = s["secondsPerPhaseTotal"]
print(sys.argv[2], sys.argv[3], sys.argv[4], s["elapsedSeconds"], p["lightPass"], p["cameraPass"],
      p["gridBuild"])
PY
      done
    done
  done
done
python3 - "$work/runs" <<'PY'
import collections, statistics, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    b, m, t, *v = line.split()
    runs[(b, m, int(t))].append([float(x) for x in v])
print("binary | method | 2-thread whole, median | whole | light pass | camera pass + probe | grid"
      " | whole, fastest 1-thread / fastest 2-thread run")
for (b, m, t) in runs:
    if t != 1:
        continue
    one, two = runs[(b, m, 1)], runs[(b, m, 2)]
    cells = []
    for i in range(4):
        r = sorted(a[i] / c[i] for a, c in zip(one, two))
        cells.append("%.2fx (%.2f-%.2f)" % (statistics.median(r), r[0], r[-1]))
    # The other tenants only ever slow a run down, so each thread count's fastest run is the
    # closest to an idle host's; their ratio is the second estimate.
    cells.append("%.2fx" % (min(a[0] for a in one) / min(c[0] for c in two)))
    print(" | ".join([b, m, "%.3f s" % statistics.median(c[0] for c in two)] + cells))
PY
