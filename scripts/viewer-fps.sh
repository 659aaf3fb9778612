#!/usr/bin/env bash
# The viewer's frame rate while the camera moves, measured in a real window:
# opens `minirt view --stats` on scenes/showcase.rt at 640x360 (or the scene
# and size given) under a virtual X server, drags the mouse across it for a
# few seconds with xdotool (the camera turns at every cursor event), and
# prints the viewer's own `moving: …` line: the coarse frames it drew, per
# second, and the render thread's time for each.
#
#   scripts/viewer-fps.sh [SCENE.rt [WIDTH HEIGHT [SECONDS]]]
#
# Uses target/release/minirt (built here if missing; set MINIRT to use
# another binary). Needs Xvfb and xdotool (apt packages xvfb, xdotool).
# Run it on a quiet machine: it is a measurement, not a test.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
source scripts/xvfb.sh
scene=${1:-scenes/showcase.rt}
width=${2:-640}
height=${3:-360}
seconds=${4:-4}

for tool in Xvfb xdotool; do
    command -v "$tool" >/dev/null 2>&1 || { echo "viewer-fps: $tool is missing (apt-get install xvfb xdotool)" >&2; exit 1; }
done
target_dir=${CARGO_TARGET_DIR:-target}
[[ "$target_dir" == /* ]] || target_dir="$repo/$target_dir"
minirt=${MINIRT:-$target_dir/release/minirt}
[[ -x "$minirt" ]] || cargo build -q --release -p minirt-cli

work=$(mktemp -d)
xvfb_pid=""
viewer_pid=""
cleanup() {
    [[ -n "$viewer_pid" ]] && kill "$viewer_pid" 2>/dev/null || true
    [[ -n "$xvfb_pid" ]] && kill "$xvfb_pid" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT

# The scene at the asked size; it is read from the scene's own folder so its
# textures and models are found there.
scene_dir=$(cd "$(dirname "$scene")" && pwd)
sized="$work/$(basename "$scene")"
sed -E "s/^R[[:space:]].*/R $width $height/" "$scene" >"$sized"

start_xvfb 1280x1024x24 "$work/xvfb.log" || { echo "viewer-fps: Xvfb did not start: $(cat "$work/xvfb.log")" >&2; exit 1; }

(cd "$scene_dir" && exec "$minirt" view "$sized" --stats --samples 1) >"$work/viewer.out" 2>"$work/viewer.err" &
viewer_pid=$!
deadline=$((SECONDS + 60))
until grep -q "^converged:" "$work/viewer.out"; do
    kill -0 "$viewer_pid" 2>/dev/null || { cat "$work/viewer.err" >&2; exit 1; }
    ((SECONDS < deadline)) || { echo "viewer-fps: no first picture within 60 s" >&2; exit 1; }
    sleep 0.2
done
window=$(timeout 20 xdotool search --sync --name "^minirt - " | head -n 1)
xdotool windowfocus --sync "$window" 2>/dev/null || true
eval "$(xdotool getwindowgeometry --shell "$window")"
left=$((X + WIDTH / 4))
right=$((X + 3 * WIDTH / 4))
middle=$((Y + HEIGHT / 2))

# One xdotool process: press, then a cursor event every 2 ms, sweeping left
# and right, for SECONDS seconds; then release. Events come faster than
# frames, so the frame rate shown is the viewer's, not the input's.
moves=$((seconds * 500))
chain=(mousemove --sync "$left" "$middle" mousedown 1)
for ((i = 0; i < moves; i++)); do
    span=$((right - left))
    phase=$(((i * 4) % (2 * span)))
    ((phase < span)) && x=$((left + phase)) || x=$((right - (phase - span)))
    chain+=(mousemove "$x" "$middle" sleep 0.002)
done
chain+=(mouseup 1)
xdotool "${chain[@]}"

deadline=$((SECONDS + 10))
until grep -q "^moving:" "$work/viewer.out"; do
    ((SECONDS < deadline)) || { echo "viewer-fps: the viewer printed no moving line" >&2; cat "$work/viewer.out" >&2; exit 1; }
    sleep 0.2
done
echo "$(basename "$scene") at ${width}x${height}, $(nproc) CPUs: $(grep "^moving:" "$work/viewer.out" | tail -n 1)"
xdotool key Escape
