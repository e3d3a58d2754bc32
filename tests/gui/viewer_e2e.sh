#!/usr/bin/env bash
# End-to-end test of the viewer under its own Xvfb server.
#   viewer_e2e.sh snapshot VIEWER CHECKER SCENE: launch on SCENE at 128x128, wait for iterations,
#     Ctrl+S, check the snapshot files; then drive every key and a mouse orbit, each followed by a
#     snapshot whose JSON shows the key's effect (F, +, -, Space, R, drag); Esc, expect exit 0.
#   viewer_e2e.sh no-display VIEWER: without DISPLAY the viewer says so in one line, exit 2.
#   viewer_e2e.sh environment VIEWER CHECKER SCENE: a missing --environment map is one line and
#     exit 2; the Blender world map lights SCENE (blender-environment.glb, no lights of its own),
#     the log lists the effect and a Ctrl+S snapshot records strength and rotation.
#   viewer_e2e.sh load VIEWER CHECKER SCALE_SCENES_PY: a scene of ~4 M stored triangles (made by
#     tools/scale_scenes.py) loads for seconds: the log must show its phases as they start, Esc
#     during the load must cancel it and leave the viewer running, a second Esc quit it (exit 0).
#     The progress bar itself is ui/load_panel.cpp, drawn from the same status.
#   viewer_e2e.sh long VIEWER CHECKER SCENE: 512x512 with iterations of minutes:
#     an image (direct light, then running estimates) must appear, Ctrl+S must write the running
#     estimate and Esc must quit while the first iteration is still far from done. The latencies
#     are printed (measured, not asserted: timing claims live in the benchmarks); the bounds
#     waited for are only there to fail a viewer that waits for the iteration.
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
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }
# Esc, then the viewer must be gone within 20 s and have exited 0.
quit_with_esc() {
  xdotool key --window "$window" Escape
  wait_for 20 '! kill -0 "$viewer_pid" 2>/dev/null' || die "the viewer did not quit within 20 s of Esc"
  set +e
  wait "$viewer_pid"
  local code=$?
  set -e
  viewer_pid=""
  [[ $code -eq 0 ]] || die "viewer exit code $code after Esc, expected 0"
}
# -displayfd: Xvfb picks a free display number and writes it to fd 3.
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb_pid=$!
wait_for 15 '[[ -s "$work/display" ]]' || die "Xvfb did not start: $(cat "$work/xvfb.log")"
export DISPLAY=":$(head -n1 "$work/display")"

if [[ $mode == environment ]]; then
  # A scene lit only by its world: a map that is not there is one line and exit 2
  # before any window; the real map renders, the log names the effect, a snapshot records it.
  set +e
  output=$("$viewer" "$scene" --environment "$work/missing.exr" 2>&1)
  code=$?
  set -e
  [[ $code -eq 2 ]] || die "exit code $code for a missing environment map, expected 2"
  [[ $output == *"missing.exr: environment map not found"* ]] || die "unexpected message: $output"
  map="$(dirname "$scene")/blender-environment.world.exr"
  "$viewer" "$scene" --environment "$map" --environment-strength 1.5 --environment-rotation 30 \
    --width 160 --height 90 --photons 5000 --threads 1 --snapshot-dir "$work/snaps" \
    --window-width 1024 --window-height 768 >"$work/viewer.log" 2>&1 &
  viewer_pid=$!
  wait_for 30 'grep -q "first iteration done" "$work/viewer.log"' || die "no iteration within 30 s"
  grep -q "effects: diffuse, environment-light" "$work/viewer.log" || die "no environment in the log"
  window=$(xdotool search --name '^Quartet' | head -n1)
  [[ -n "$window" ]] || die "no viewer window"
  xdotool windowfocus --sync "$window" 2>/dev/null || true
  sleep 1
  xdotool keydown --window "$window" ctrl; sleep 0.1; xdotool keydown --window "$window" s
  sleep 0.15; xdotool keyup --window "$window" s; sleep 0.1; xdotool keyup --window "$window" ctrl
  wait_for 20 'ls "$work/snaps"/*.json >/dev/null 2>&1' || die "no snapshot after Ctrl+S"
  sleep 0.5
  [[ $("$checker" --get "$work/snaps" /settings/environment/strength) =~ ^1\.50*$ ]] \
    || die "the snapshot does not record the environment's strength"
  [[ $("$checker" --get "$work/snaps" /settings/environment/rotationDegrees) =~ ^30(\.0*)?$ ]] \
    || die "the snapshot does not record the environment's rotation"
  quit_with_esc
  echo "ok: environment map from the command line, in the log and the snapshot"
  exit 0
fi

if [[ $mode == load ]]; then
  python3 "$scene" "$work" --floor 1400 --instances 2000 --name big >/dev/null \
    || die "tools/scale_scenes.py failed"
  "$viewer" "$work/big.gltf" --width 128 --height 72 --threads 1 \
    --window-width 1024 --window-height 768 >"$work/viewer.log" 2>&1 &
  viewer_pid=$!
  wait_for 30 'grep -q "loading: parse" "$work/viewer.log"' || die "no load phase in the log"
  window=$(xdotool search --name '^Quartet' | head -n1)
  [[ -n "$window" ]] || die "no viewer window"
  wait_for 30 'grep -q "loading: geometry" "$work/viewer.log"' || die "the load never reached its geometry"
  grep -q "loaded $work/big.gltf" "$work/viewer.log" && die "the load finished before Esc: too small to test"
  xdotool key --window "$window" Escape
  wait_for 20 'grep -q "loading $work/big.gltf cancelled" "$work/viewer.log"' || die "Esc did not cancel the load"
  sleep 1
  kill -0 "$viewer_pid" 2>/dev/null || die "the viewer quit instead of cancelling the load"
  grep -q "loaded $work/big.gltf" "$work/viewer.log" && die "the cancelled load was kept"
  grep "loading" "$work/viewer.log"
  quit_with_esc
  echo "ok: load phases in the log, Esc cancels the load, the viewer stays, Esc quits"
  exit 0
fi

if [[ $mode == long ]]; then
  # M = 2·10^7 light paths per iteration: a minute or more per iteration on two cores.
  "$viewer" "$scene" --photons 20000000 --snapshot-dir "$work/snaps" \
    --window-width 1024 --window-height 768 >"$work/viewer.log" 2>&1 &
  viewer_pid=$!
  wait_for 20 'grep -q "first image" "$work/viewer.log"' || die "no image within 20 s"
  grep -h "first image" "$work/viewer.log"
  window=$(xdotool search --name '^Quartet' | head -n1)
  [[ -n "$window" ]] || die "no viewer window"
  sleep 3
  xdotool windowfocus --sync "$window" 2>/dev/null || true
  t0=$(now)
  xdotool keydown --window "$window" ctrl; sleep 0.05; xdotool keydown --window "$window" s
  sleep 0.1; xdotool keyup --window "$window" s; xdotool keyup --window "$window" ctrl
  wait_for 20 'ls "$work/snaps"/*.json >/dev/null 2>&1' || die "no snapshot within 20 s of Ctrl+S"
  echo "Ctrl+S to snapshot JSON: $(since "$t0") s"
  sleep 0.5
  json=$(ls "$work/snaps"/*.json)
  [[ $("$checker" --get "$work/snaps" /stats/session/iterations) -eq 0 ]] \
    || die "an iteration landed: the test's iterations are not long enough to test anything"
  [[ $("$checker" --get "$work/snaps" /stats/session/runningEstimate) == true ]] \
    || die "the snapshot is not of a running estimate: $json"
  grep -q "first iteration done" "$work/viewer.log" && die "the first iteration finished: too short"
  t0=$(now)
  quit_with_esc
  echo "Esc to exit: $(since "$t0") s"
  grep -h "frames from the renderer" "$work/viewer.log" || die "no frame summary at quit"
  echo "ok: image, Ctrl+S and Esc during a long first iteration"
  exit 0
fi

"$viewer" "$scene" --width 128 --height 128 --photons 5000 --threads 1 --snapshot-dir "$work/snaps" \
  --window-width 1024 --window-height 768 >"$work/viewer.log" 2>&1 &
viewer_pid=$!
wait_for 30 'grep -q "first iteration done" "$work/viewer.log"' || die "no iteration within 30 s"
window=$(xdotool search --name '^Quartet' | head -n1)
[[ -n "$window" ]] || die "no viewer window"
# Keys with pauses between the events (deps.md pitfall 8: ImGui 1.86 has no input queue).
press() {  # press KEY [MODIFIER]
  if [[ -n ${2:-} ]]; then xdotool keydown --window "$window" "$2"; sleep 0.1; fi
  xdotool keydown --window "$window" "$1"; sleep 0.15
  xdotool keyup --window "$window" "$1"; sleep 0.1
  if [[ -n ${2:-} ]]; then xdotool keyup --window "$window" "$2"; sleep 0.1; fi
}
# Ctrl+S, wait for the three files, move them into $work/NAME for the checker.
snapshot() {
  press s ctrl
  wait_for 20 'ls "$work/snaps"/*.json >/dev/null 2>&1' || die "no snapshot after Ctrl+S ($1)"
  sleep 0.5  # the three files are renamed into place one after another
  mkdir -p "$work/$1"
  mv "$work/snaps"/* "$work/$1/"
}
get() { "$checker" --get "$work/$1" "$2"; }
# Waits until the log has one more line matching $2 than it had ($1 = count before).
wait_log() { wait_for 20 "[[ \$(grep -c -- '$2' '$work/viewer.log') -gt $1 ]]" || die "log never said '$2'"; }

# Let a few more iterations land, then the first snapshot: files, stats, the log line.
sleep 2
xdotool windowfocus --sync "$window" 2>/dev/null || true
snapshot first
"$checker" "$work/first" 2 || die "snapshot check failed"
grep -q "snapshot written: $work/snaps" "$work/viewer.log" || die "the log does not say where the snapshot went"

# Thread priorities: the GUI (main) thread at nice 0, the render thread and its workers at +10.
nice_of() { sed 's/^.*) //' "$1" | awk '{print $17}'; }
[[ $(nice_of "/proc/$viewer_pid/task/$viewer_pid/stat") -eq 0 ]] || die "the GUI thread is not at nice 0"
niced=0
for task in /proc/"$viewer_pid"/task/*/stat; do
  if [[ $(nice_of "$task") -eq 10 ]]; then niced=$((niced + 1)); fi
done
[[ $niced -ge 1 ]] || die "no thread at nice 10"

# F toggles false colour; + twice and - once: +0.5 EV net.
exposure0=$(get first /viewer/display/exposure)
press f; press equal; press equal; press minus
sleep 0.3
snapshot keys
[[ $(get keys /viewer/display/mode) == '"false-color"' ]] || die "F did not switch to false colour"
awk -v a="$exposure0" -v b="$(get keys /viewer/display/exposure)" 'BEGIN { exit !(b - a > 0.49 && b - a < 0.51) }' \
  || die "+ + - moved exposure from $exposure0 to $(get keys /viewer/display/exposure), expected +0.5"
press f

# Space pauses: two snapshots a second apart hold the same iteration; Space again resumes.
paused_before=$(grep -c -- 'paused' "$work/viewer.log" || true)
press space
wait_log "$paused_before" ': paused'
sleep 0.5
snapshot paused1
sleep 1.2
snapshot paused2
[[ $(get paused1 /stats/iterations) == $(get paused2 /stats/iterations) ]] \
  || die "iterations went on while paused: $(get paused1 /stats/iterations) then $(get paused2 /stats/iterations)"
[[ $(get paused2 /viewer/paused) == true ]] || die "the snapshot does not say paused"
press space
wait_log 0 ': resumed'

# R resets: a new integrator generation.
generation0=$(get paused2 /stats/session/integratorGeneration)
resets_before=$(grep -c -- 'estimator edit: reset' "$work/viewer.log" || true)
press r
wait_log "$resets_before" 'estimator edit: reset'
sleep 1
snapshot reset
[[ $(get reset /stats/session/integratorGeneration) -gt $generation0 ]] || die "R did not restart the estimate"

# A left drag over the image orbits: the view moves and the estimate restarts.
generation1=$(get reset /stats/session/integratorGeneration)
# x 395 is inside the image between the left and right panel columns at 1024x768.
xdotool mousemove --window "$window" 395 420; sleep 0.2
xdotool mousedown 1; sleep 0.2
for step in 1 2 3 4 5 6; do xdotool mousemove_relative -- -10 4; sleep 0.1; done
xdotool mouseup 1; sleep 1.5
snapshot orbit
[[ "$(get orbit /view/position)" != "$(get first /view/position)" ]] || die "dragging did not move the camera"
[[ $(get orbit /stats/session/integratorGeneration) -gt $generation1 ]] || die "the camera move did not restart the estimate (generation $generation1 -> $(get orbit /stats/session/integratorGeneration), view $(get first /view/position) -> $(get orbit /view/position))"
"$checker" "$work/orbit" 1 || die "snapshot after the orbit failed its check"

quit_with_esc
grep -q "viewer: quit after" "$work/viewer.log" || die "no frame-time summary at quit"
# The render threads run at a lower priority than the GUI thread (viewer --render-nice).
grep -q "render threads at nice +10" "$work/viewer.log" || die "render threads not deprioritised"
echo "threads at nice +10: $niced"
grep -h "viewer: quit after" "$work/viewer.log"
echo "ok: snapshot, F, +, -, Space, R, orbit drag, Esc, exit 0"
