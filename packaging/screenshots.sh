#!/usr/bin/env bash
# Regenerates the README's screenshots from the real program: the built spoonbot runs under
# xvfb (a real X server, as a user sees it) on the simulated robot with a fresh profile
# store and settings, saves every screen (--screenshot) and quits.
#   packaging/screenshots.sh [BUILD_DIR]      (default: build; writes resources/screenshots/)
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
build_dir=$(cd "${1:-$source_dir/build}" && pwd)
out=$source_dir/resources/screenshots
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A first start: no saved port, robot file or profiles from this machine.
export XDG_CONFIG_HOME=$work/config XDG_DATA_HOME=$work/data XDG_CACHE_HOME=$work/cache
unset QT_QPA_PLATFORM
# XVFB_SERVER_NUM=N runs the X server as :N (default: the first free one).
xvfb_display=(-a)
[ -z "${XVFB_SERVER_NUM:-}" ] || xvfb_display=(-n "$XVFB_SERVER_NUM")

# The usual laptop screen in resources/screenshots/, the smallest supported one (800 x 480,
# the Feed screen's compact layout) in resources/screenshots/800x480/.
shoot() { # SIZE DIR
    rm -rf "$work/shots"
    xvfb-run "${xvfb_display[@]}" -s "-screen 0 ${1}x24" \
        "$build_dir/app/spoonbot" --port sim --screenshot "$work/shots"
    shopt -s nullglob
    local shots=("$work"/shots/*.png)
    [ ${#shots[@]} -gt 0 ] || { echo "spoonbot saved no screenshots at $1" >&2; exit 1; }
    mkdir -p "$2"
    rm -f "$2"/*.png
    for shot in "${shots[@]}"; do
        # Metadata (timestamps) stripped, so unchanged screens give unchanged files.
        convert "$shot" -strip "$2/$(basename "$shot")"
        echo "$2/$(basename "$shot")"
    done
}
shoot 1280x800 "$out"
shoot 800x480 "$out/800x480"
