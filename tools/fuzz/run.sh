#!/usr/bin/env bash
# Runs the glTF loader's fuzz target for a bounded time (README.md). The working corpus starts
# from the seeds (shipped scenes, hard scenes, the good and bad test inputs) and keeps what the
# fuzzer adds, so a second run continues where the first stopped; crashes go to artifacts/.
# Usage: tools/fuzz/run.sh BUILD_DIR [SECONDS] [more libFuzzer flags...]
set -euo pipefail
build=${1:?usage: run.sh BUILD_DIR [SECONDS] [libFuzzer flags...]}
seconds=${2:-600}
shift $(($# < 2 ? $# : 2))
root=$(cd "$(dirname "$0")/../.." && pwd)
fuzzer=$build/bin/quartet-fuzz-gltf
[[ -x $fuzzer ]] || { echo "run.sh: $fuzzer not built (see tools/fuzz/README.md)"; exit 2; }
work=$build/fuzz
mkdir -p "$work/corpus" "$work/seeds" "$work/artifacts"
for f in "$root"/assets/scenes/*.gltf "$root"/assets/hard/*.gltf "$root"/tests/data/good/*.gltf \
         "$root"/tests/data/bad/*.gltf "$root"/tests/data/bad/*.glb; do
  [[ -f $f ]] && cp "$f" "$work/seeds/"  # directory.gltf is a folder: not an input
done
# -timeout: one input taking over 10 s is a hang worth reporting; -rss_limit_mb: the loader
# must refuse huge counts before allocating, so 2 GB is plenty; -max_len: the largest seed is
# ~10 kB, room for mutations to grow it sixfold.
exec "$fuzzer" "$work/corpus" "$work/seeds" -dict="$root/tools/fuzz/gltf.dict" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -artifact_prefix="$work/artifacts/" -print_final_stats=1 "$@"
