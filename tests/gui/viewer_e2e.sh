#!/usr/bin/env bash
# End-to-end test of the viewer under its own Xvfb server.
#   viewer_e2e.sh snapshot VIEWER CHECKER SCENE: launch on SCENE at 128x128, wait for iterations,
#     Ctrl+S, check the snapshot files, Esc, expect exit 0.
#   viewer_e2e.sh no-display VIEWER: without DISPLAY the viewer says so in one line, exit 2.
set -euo pipefail
mode=$1
viewer=$2
work=$(mktemp -d /tmp/quartet-gui.XXXXXX)
xvfb_pid=""
viewer_pid=""
cleanup() {
  [[ -n "$viewer_pid" ]] && kill "$viewer_pid" 2>/dev/null || true
  [[ -n "$xvfb_pid" ]] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
die() { echo "viewer_e2e: $*"; [[ -f "$work/viewer.log" ]] && sed 's/^/  viewer: /' "$work/viewer.log"; exit 1; }
# Polls a condition (a shell command) every 0.2 s for up to $1 seconds.
wait_for() {
  local seconds=$1; shift
  for ((i = 0; i < seconds * 5; i++)); do
    if eval "$@"; then return 0; fi
    sleep 0.2
  done
  return 1
}

if [[ $mode == no-display ]]; then
  set +e
  output=$(env -u DISPLAY -u WAYLAND_DISPLAY "$viewer" 2>&1)
  code=$?
  set -e
  [[ $code -eq 2 ]] || die "exit code $code without a display, expected 2"
  [[ $(printf '%s\n' "$output" | wc -l) -eq 1 ]] || die "expected one line, got: $output"
  [[ $output == *"no display"*"quartet-render"* ]] || die "unexpected message: $output"
  echo "ok: $output"
  exit 0
fi

checker=$3
scene=$4
# -displayfd: Xvfb picks a free display number and writes it to fd 3.
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb_pid=$!
wait_for 15 '[[ -s "$work/display" ]]' || die "Xvfb did not start: $(cat "$work/xvfb.log")"
export DISPLAY=":$(head -n1 "$work/display")"

"$viewer" "$scene" --width 128 --height 128 --photons 5000 --threads 1 --snapshot-dir "$work/snaps" \
  --window-width 1024 --window-height 768 >"$work/viewer.log" 2>&1 &
viewer_pid=$!
wait_for 30 'grep -q "first iteration done" "$work/viewer.log"' || die "no iteration within 30 s"
window=$(xdotool search --name '^Quartet' | head -n1)
[[ -n "$window" ]] || die "no viewer window"
# Let a few more iterations land, then Ctrl+S with pauses between the events (deps.md pitfall 8).
sleep 2
xdotool windowfocus --sync "$window" 2>/dev/null || true
xdotool keydown --window "$window" ctrl; sleep 0.1
xdotool keydown --window "$window" s; sleep 0.15
xdotool keyup --window "$window" s; sleep 0.1
xdotool keyup --window "$window" ctrl
wait_for 20 'ls "$work/snaps"/*.json >/dev/null 2>&1' || die "no snapshot after Ctrl+S"
sleep 0.5  # the three files are renamed into place one after another
"$checker" "$work/snaps" 2 || die "snapshot check failed"
grep -q "snapshot written: $work/snaps" "$work/viewer.log" || die "the log does not say where the snapshot went"

xdotool key --window "$window" Escape
wait_for 20 '! kill -0 "$viewer_pid" 2>/dev/null' || die "the viewer did not quit on Esc"
set +e
wait "$viewer_pid"
code=$?
set -e
viewer_pid=""
[[ $code -eq 0 ]] || die "viewer exit code $code after Esc, expected 0"
echo "ok: snapshot, Esc, exit 0"
