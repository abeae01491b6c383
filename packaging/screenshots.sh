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
xvfb-run -a -s "-screen 0 1280x800x24" \
    "$build_dir/app/spoonbot" --port sim --screenshot "$work/shots"

shopt -s nullglob
shots=("$work"/shots/*.png)
[ ${#shots[@]} -gt 0 ] || { echo "spoonbot saved no screenshots" >&2; exit 1; }
mkdir -p "$out"
rm -f "$out"/*.png
for shot in "${shots[@]}"; do
    # Metadata (timestamps) stripped, so unchanged screens give unchanged files.
    convert "$shot" -strip "$out/$(basename "$shot")"
    echo "$out/$(basename "$shot")"
done
