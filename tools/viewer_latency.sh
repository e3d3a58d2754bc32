#!/usr/bin/env bash
# What a viewer user waits for (the aims: a first image within 1 s, a refresh at least twice a
# second, Ctrl+S and Esc within a second), per scene at the viewer's default 512x512: the first
# image after loading begins, the longest wait between two image updates, Ctrl+S to the
# snapshot's JSON on disk and Esc to exit, each pressed during the first iteration (M = 2*10^7
# light paths, so it lasts minutes). Runs its own Xvfb; prints one line per scene.
#   tools/viewer_latency.sh BUILD_DIR SCENE...
set -euo pipefail
build=$1; shift
work=$(mktemp -d /tmp/quartet-latency.XXXXXX)
Xvfb -displayfd 3 -screen 0 1280x900x24 -nolisten tcp 3>"$work/display" 2>/dev/null &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
for ((i = 0; i < 50; i++)); do [[ -s "$work/display" ]] && break; sleep 0.1; done
export DISPLAY=":$(head -n1 "$work/display")"
now() { date +%s.%N; }
for scene in "$@"; do
  rm -rf "$work/snaps"; mkdir -p "$work/snaps"
  "$build/bin/quartet" "$scene" --photons 20000000 --snapshot-dir "$work/snaps" >"$work/log" 2>&1 &
  pid=$!
  for ((i = 0; i < 200; i++)); do grep -q "first image" "$work/log" && break; sleep 0.05; done
  sleep 4
  win=$(xdotool search --name '^Quartet' | head -n1)
  xdotool windowfocus --sync "$win" 2>/dev/null || true
  t0=$(now)
  xdotool keydown --window "$win" ctrl keydown --window "$win" s
  xdotool keyup --window "$win" s keyup --window "$win" ctrl
  for ((i = 0; i < 1000; i++)); do ls "$work/snaps"/*.json >/dev/null 2>&1 && break; sleep 0.01; done
  t1=$(now)
  sleep 1
  t2=$(now)
  xdotool key --window "$win" Escape
  for ((i = 0; i < 2000; i++)); do kill -0 $pid 2>/dev/null || break; sleep 0.01; done
  t3=$(now)
  kill $pid 2>/dev/null || true
  first=$(grep -o "first image [0-9.]*s" "$work/log" | grep -o "[0-9.]*")
  gap=$(grep -o "longest wait between two [0-9.]* s" "$work/log" | grep -o "[0-9.]*")
  awk -v s="$(basename "$scene")" -v f="$first" -v g="$gap" -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" \
    'BEGIN { printf "%-24s first image %5.2f s  longest wait %5.2f s  Ctrl+S %5.2f s  Esc %5.2f s\n", s, f, g, b - a, d - c }'
done
