#!/usr/bin/env bash
# Ctrl+C in quartet-render: started with a 60 s budget, sent SIGINT after its first progress
# line, it must write the image reached so far (EXR, PNG, JSON with stats.interrupted = true)
# and exit 130 at once.
# Usage: interrupt_render.sh QUARTET_RENDER SCENE OUT_PREFIX [render options...]
set -u
render=$1 scene=$2 out=$3
shift 3
rm -f "$out.exr" "$out.png" "$out.json" "$out.log"
mkdir -p "$(dirname "$out")"
# Not --quiet: progress lines on stderr (a file, so plain lines) say when rendering has begun.
"$render" "$scene" --time 60 --out "$out" --overwrite "$@" 2>"$out.log" >/dev/null &
pid=$!
for _ in $(seq 300); do
  grep -q '^progress:' "$out.log" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
if ! grep -q '^progress:' "$out.log"; then
  kill -KILL "$pid" 2>/dev/null
  echo "FAIL: no progress line within 30 s"; cat "$out.log"; exit 1
fi
kill -INT "$pid"
# The render loop checks the flag after each pass or iteration: 30 s is far above one step.
for _ in $(seq 300); do
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
if kill -0 "$pid" 2>/dev/null; then
  kill -KILL "$pid"
  echo "FAIL: still running 30 s after SIGINT"; cat "$out.log"; exit 1
fi
wait "$pid"
code=$?
cat "$out.log"
[ "$code" -eq 130 ] || { echo "FAIL: exit code $code, expected 130"; exit 1; }
grep -q '^interrupted: writing the image reached so far$' "$out.log" ||
  { echo "FAIL: no 'interrupted' line on stderr"; exit 1; }
for ext in exr png json; do
  [ -s "$out.$ext" ] || { echo "FAIL: $out.$ext was not written"; exit 1; }
done
grep -Eq '"interrupted": *true' "$out.json" ||
  { echo "FAIL: stats.interrupted is not true in $out.json"; exit 1; }
echo "ok: exit 130, outputs written, stats.interrupted = true"
