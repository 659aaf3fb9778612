#!/usr/bin/env bash
# End-to-end test of `minirt view` under a virtual X server: open the window on
# a small scene, wait until it converges, press Ctrl+S, check the saved PNG has
# exactly the pixels `minirt render` writes; save the scene by rename (write
# e2e.rt.tmp, mv it over e2e.rt, as vim and many editors do) and check it is
# reloaded exactly once and the new picture is again `minirt render`'s, saved
# as e2e-2.png with e2e.png left as it was; drag the mouse and expect the
# `--stats` line; save the moved view (e2e-3.png), press C, paste the printed
# `C` line into the scene and check `minirt render` gives that picture; press
# Escape, expect status 0.
# First, check that without any display `minirt view` exits with status 2.
# Installs xvfb, xdotool and imagemagick with apt-get when they are missing.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
source scripts/xvfb.sh

fail() {
    echo "viewer-e2e: FAIL: $*" >&2
    if [[ -n "${work:-}" && -f "$work/viewer.out" ]]; then
        echo "--- viewer stdout:" >&2; cat "$work/viewer.out" >&2 || true
        echo "--- viewer stderr:" >&2; cat "$work/viewer.err" >&2 || true
    fi
    exit 1
}

need_packages=()
command -v Xvfb >/dev/null 2>&1 || need_packages+=(xvfb)
command -v xdotool >/dev/null 2>&1 || need_packages+=(xdotool)
command -v compare >/dev/null 2>&1 || need_packages+=(imagemagick)
if ((${#need_packages[@]})); then
    echo "viewer-e2e: installing ${need_packages[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >/dev/null
    apt-get install -y -qq "${need_packages[@]}" >/dev/null
fi

cargo build -q -p minirt-cli
target_dir=${CARGO_TARGET_DIR:-target}
[[ "$target_dir" == /* ]] || target_dir="$repo/$target_dir"
minirt="$target_dir/debug/minirt"
[[ -x "$minirt" ]] || fail "no binary at $minirt"

work=$(mktemp -d)
xvfb_pid=""
viewer_pid=""
cleanup() {
    [[ -n "$viewer_pid" ]] && kill "$viewer_pid" 2>/dev/null || true
    [[ -n "$xvfb_pid" ]] && kill "$xvfb_pid" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT

cat >"$work/e2e.rt" <<'SCENE'
R 64 48
A 0.2 255,255,255
C 0,1,6 0,-0.2,-1 70 6 2
L -3,4,4 0.8 255,240,220
M mirror 230,230,230 0.8
sp 0,0.5,0 2 200,40,40
sp 2,0.5,-1 1 40,200,40 mirror
pl 0,-0.5,0 0,1,0 120,120,200
SCENE

# 1. No display at all: status 2, a message, no window, no hang.
set +e
env -u DISPLAY -u WAYLAND_DISPLAY timeout 20 "$minirt" view "$work/e2e.rt" >"$work/nodisplay.out" 2>"$work/nodisplay.err"
status=$?
set -e
[[ $status -eq 2 ]] || fail "without a display \`minirt view\` exited with $status, expected 2: $(cat "$work/nodisplay.err")"
grep -q "display" "$work/nodisplay.err" || fail "without a display the message does not mention the display"
echo "viewer-e2e: ok: no display → status 2"

# 2. The window under Xvfb.
start_xvfb 1024x768x24 "$work/xvfb.log" || fail "Xvfb did not start: $(cat "$work/xvfb.log")"

cd "$work"
"$minirt" view e2e.rt --stats >"$work/viewer.out" 2>"$work/viewer.err" &
viewer_pid=$!

count_lines() { # pattern
    grep -c "$1" "$work/viewer.out" 2>/dev/null || true
}

wait_for_lines() { # pattern count seconds what
    local deadline=$((SECONDS + $3))
    while (($(count_lines "$1") < $2)); do
        kill -0 "$viewer_pid" 2>/dev/null || fail "the viewer exited while waiting for $4"
        ((SECONDS < deadline)) || fail "timed out after $3 s waiting for $4"
        sleep 0.2
    done
}

wait_for_line() { # pattern seconds what
    wait_for_lines "$1" 1 "$2" "$3"
}

same_pixels() { # a.png b.png what
    local differing
    differing=$(compare -metric AE "$1" "$2" null: 2>&1 || true)
    [[ "$differing" == "0" || "$differing" == "0 (0)" ]] || fail "$3 differs from minirt render in $differing pixels"
}

wait_for_line "^converged:" 120 "convergence"
window=$(timeout 20 xdotool search --sync --name "^minirt - e2e\.rt - " | head -n 1) || fail "no window titled 'minirt - e2e.rt - ...'"
[[ -n "$window" ]] || fail "no window titled 'minirt - e2e.rt - ...'"
xdotool windowfocus --sync "$window" 2>/dev/null || xdotool windowfocus "$window" || true
sleep 0.3
xdotool key --clearmodifiers ctrl+s
wait_for_line "^saved " 30 "the picture to be saved"
[[ -f "$work/e2e.png" ]] || fail "saved line printed but $work/e2e.png is missing"
first_save=$(cksum <"$work/e2e.png")

"$minirt" render e2e.rt -o "$work/reference.png" -q || fail "minirt render failed"
same_pixels "$work/e2e.png" "$work/reference.png" "saved picture"
echo "viewer-e2e: ok: converged picture is identical to minirt render"

# 3. A save by rename reloads the scene, once (reading the scene again and
# writing e2e-2.png beside it must not count as changes), and shows the new
# one; the second Ctrl+S takes the next name and leaves the first picture.
sed 's/200,40,40/40,40,200/' e2e.rt >e2e.rt.tmp
mv e2e.rt.tmp e2e.rt
wait_for_line "^reloaded " 20 "the reload after a save by rename"
wait_for_lines "^converged:" 2 120 "convergence after the reload"
xdotool key --clearmodifiers ctrl+s
wait_for_lines "^saved " 2 30 "the reloaded picture to be saved"
sleep 1
reloads=$(count_lines "^reloaded ")
[[ $reloads -eq 1 ]] || fail "one save by rename gave $reloads reloads, expected 1"
[[ "$(grep "^saved " "$work/viewer.out" | sed -n 2p)" == "saved $work/e2e-2.png" ]] ||
    fail "the second save is not announced as $work/e2e-2.png"
[[ "$(cksum <"$work/e2e.png")" == "$first_save" ]] || fail "the second save changed e2e.png"
"$minirt" render e2e.rt -o "$work/reference2.png" -q || fail "minirt render failed"
same_pixels "$work/e2e-2.png" "$work/reference2.png" "the reloaded picture"
echo "viewer-e2e: ok: a save by rename reloads once and shows the new scene; Ctrl+S took e2e-2.png, e2e.png kept"

# 4. --stats: a drag across the window turns the camera; when it settles the
# viewer reports the coarse frames it drew.
eval "$(xdotool getwindowgeometry --shell "$window")"
drag=(mousemove --sync $((X + 10)) $((Y + HEIGHT / 2)) mousedown 1)
for step in $(seq 1 40); do
    drag+=(mousemove $((X + 10 + step)) $((Y + HEIGHT / 2)) sleep 0.01)
done
xdotool "${drag[@]}" mouseup 1
wait_for_line "^moving: [0-9]* coarse frames in " 20 "the --stats line after a drag"
echo "viewer-e2e: ok: --stats reports the frames drawn while moving: $(grep "^moving:" "$work/viewer.out" | head -n 1)"

# 5. The moved view: once it converges, Ctrl+S saves it (e2e-3.png) and C
# prints its camera; that line pasted in place of the scene's renders it.
wait_for_lines "^converged:" 3 120 "convergence after the drag"
xdotool key --clearmodifiers ctrl+s
wait_for_lines "^saved " 3 30 "the moved view to be saved"
[[ -f "$work/e2e-3.png" ]] || fail "the third save is not $work/e2e-3.png"
xdotool key --clearmodifiers c
wait_for_line "^C " 20 "the camera's C line"
c_line=$(grep "^C " "$work/viewer.out" | tail -n 1)
[[ "$c_line" != "$(grep "^C " e2e.rt)" ]] || fail "the drag did not move the camera: $c_line"
awk -v line="$c_line" '/^C / { print line; next } { print }' e2e.rt >moved.rt
"$minirt" render moved.rt -o "$work/reference3.png" -q || fail "minirt render of the pasted C line failed"
same_pixels "$work/e2e-3.png" "$work/reference3.png" "the moved view"
echo "viewer-e2e: ok: the printed line renders the moved view exactly: $c_line"

xdotool key Escape
deadline=$((SECONDS + 20))
while kill -0 "$viewer_pid" 2>/dev/null; do
    ((SECONDS < deadline)) || fail "the viewer did not quit within 20 s of Escape"
    sleep 0.2
done
set +e
wait "$viewer_pid"
status=$?
set -e
viewer_pid=""
[[ $status -eq 0 ]] || fail "the viewer exited with status $status after Escape, expected 0"
echo "viewer-e2e: ok: Escape quits with status 0"
echo "viewer-e2e: all passed"
