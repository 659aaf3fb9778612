# Sourced by the scripts that open `minirt view` under a virtual X server
# (viewer-e2e.sh, viewer-fps.sh): `start_xvfb SIZE LOG` starts Xvfb on the
# first free display with a screen of SIZE (e.g. 1024x768x24), logging to
# LOG, sets `xvfb_pid` and `DISPLAY` (and unsets `WAYLAND_DISPLAY`), and
# waits for its socket; it returns 1 when Xvfb exits or the socket never
# appears (the caller says so and stops; its cleanup kills `xvfb_pid`).
start_xvfb() {
    local size=$1 log=$2 display_number=99
    while [[ -e "/tmp/.X${display_number}-lock" || -e "/tmp/.X11-unix/X${display_number}" ]]; do
        display_number=$((display_number + 1))
    done
    Xvfb ":$display_number" -screen 0 "$size" -nolisten tcp >"$log" 2>&1 &
    xvfb_pid=$!
    export DISPLAY=":$display_number"
    unset WAYLAND_DISPLAY
    for _ in $(seq 1 100); do
        [[ -e "/tmp/.X11-unix/X${display_number}" ]] && return 0
        kill -0 "$xvfb_pid" 2>/dev/null || return 1
        sleep 0.1
    done
    return 1
}
