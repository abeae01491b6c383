#!/usr/bin/env bash
# Builds the Debian package from a built tree, checks its file list and control fields,
# runs lintian on it (every warning not listed with its reason in
# packaging/debian/lintian-suppressions fails), unpacks it into a scratch root and runs the
# programs from there, without a display. With CI=true as root it also installs the package
# with dpkg -i, runs it from /usr/bin and removes it again.
#   package_deb.sh BUILD_DIR VERSION SOURCE_DIR APP_ID LINTIAN
set -euo pipefail
build=$1 version=$2 source=$3 app_id=$4 lintian=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# --- build the package ---
if ! cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1; then
    cat "$work/cpack.log" >&2
    fail "cpack -G DEB failed"
fi
deb=$(ls "$work"/out/spoonbot_*.deb)
echo "package: $(basename "$deb") ($(stat -c %s "$deb") bytes)"

# --- file list ---
dpkg-deb -c "$deb" | awk '{print $NF}' | sed 's|^\./|/|' >"$work/files"
for path in /usr/bin/spoonbot /usr/bin/spoonbot-cli \
    /usr/share/spoonbot/robots/parikh-5dof.json /usr/share/spoonbot/poses/example-poses.json \
    /usr/share/spoonbot/firmware/spoonbot-firmware.hex \
    /usr/share/spoonbot/translations/spoonbot_de.qm \
    /usr/share/applications/$app_id.desktop \
    /usr/share/metainfo/$app_id.metainfo.xml \
    /usr/share/doc/spoonbot/copyright /usr/share/doc/spoonbot/changelog.Debian.gz \
    /usr/share/man/man1/spoonbot.1.gz /usr/share/man/man1/spoonbot-cli.1.gz \
    /usr/lib/udev/rules.d/70-spoonbot.rules \
    /usr/share/icons/hicolor/scalable/apps/spoonbot.svg \
    /usr/share/icons/hicolor/{48x48,64x64,128x128,256x256}/apps/spoonbot.png; do
    grep -qx "$path" "$work/files" || fail "the package lacks $path"
done
outside=$(grep -v '^/usr/' "$work/files" | grep -v '^/$' || true)
[ -z "$outside" ] || fail "files outside /usr: $outside"
! grep -E '/(tst_|fuzz_|spoonbot-bench|spoonbot-sim|spoonbot-svgtopng)' "$work/files" || fail "test or build tools packaged"

# --- control fields ---
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = spoonbot ] || fail "Package is '$(field Package)'"
[ "$(field Version)" = "$version-1" ] || fail "Version is '$(field Version)', expected $version-1"
[ "$(field Section)" = electronics ] || fail "Section is '$(field Section)'"
[ "$(field Priority)" = optional ] || fail "Priority is '$(field Priority)'"
[ -z "$(field Homepage)" ] || fail "Homepage '$(field Homepage)': the project has no web site, so none"
[ "$(field Recommends)" = avrdude ] || fail "Recommends is '$(field Recommends)'"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
[ "$(field Description | wc -l)" -ge 3 ] || fail "Description has no long part"
! field Description | grep -n '^ *;' || fail "Description lines start with ';' (a CMake list)"
long=$(field Description | awk 'length > 80 { print NR": "length" columns" }')
[ -z "$long" ] || fail "Description lines over 80 columns: $long"
depends=$(field Depends)
depends_names=$(sed 's/ ([^)]*)//g; s/, /\n/g' <<<"$depends")
twice=$(sort <<<"$depends_names" | uniq -d)
[ -z "$twice" ] || fail "Depends names these more than once: $twice ($depends)"
for package in libqt6core6 libqt6gui6 libqt6widgets6 libqt6charts6 libqt6serialport6 libqt6svg6 libc6 libstdc++6; do
    grep -qxF "$package" <<<"$depends_names" || fail "Depends lacks $package: $depends"
done
! grep -q -- '-dev' <<<"$depends" || fail "Depends names a -dev package: $depends"
echo "Depends: $depends"

# --- maintainer script ---
dpkg-deb -e "$deb" "$work/control"
[ -x "$work/control/postinst" ] || fail "postinst missing or not executable"
sh -n "$work/control/postinst" || fail "postinst is not valid sh"

# --- lintian: no error, no warning without a written reason ---
"$lintian" --no-cfg "$deb" >"$work/lintian" 2>&1 || true
cat "$work/lintian"
! grep -q '^E: ' "$work/lintian" || fail "lintian reports errors (above)"
allowed=$(sed -n 's/^\([a-z0-9-][a-z0-9-]*\) *#.*/\1/p' "$source/packaging/debian/lintian-suppressions")
for tag in $(sed -n 's/^W: [^:]*: \([a-z0-9-]*\).*/\1/p' "$work/lintian" | sort -u); do
    grep -qxF "$tag" <<<"$allowed" || fail "lintian warning '$tag' is not in packaging/debian/lintian-suppressions"
done

# --- unpacked into a scratch root: the programs run and find their files ---
dpkg -x "$deb" "$work/root"
root=$work/root
[ "$("$root/usr/bin/spoonbot-cli" --version)" = "spoonbot-cli $version" ] || fail "spoonbot-cli --version"
# --help and --version need no display.
nodisplay() { env -u QT_QPA_PLATFORM -u DISPLAY -u WAYLAND_DISPLAY "$@"; }
gui_version=$(nodisplay "$root/usr/bin/spoonbot" --version) || fail "spoonbot --version failed without a display"
grep -q "$version" <<<"$gui_version" || fail "spoonbot --version printed '$gui_version'"
nodisplay "$root/usr/bin/spoonbot" --help | grep -q -- '--port' || fail "spoonbot --help without a display"

# --- man pages: generated from --help, so they name every option and subcommand ---
zcat "$root/usr/share/man/man1/spoonbot.1.gz" | grep -q -- 'port' || fail "spoonbot.1 does not mention --port"
commands=$("$root/usr/bin/spoonbot-cli" --help | sed -n '/^Commands:/,$p' | sed -n 's/^  \([a-z][a-z0-9-]*\) .*/\1/p')
[ "$(wc -w <<<"$commands")" -ge 10 ] || fail "spoonbot-cli --help lists only: $commands"
for command in $commands; do
    zcat "$root/usr/share/man/man1/spoonbot-cli.1.gz" | grep -qx "\.SS $command" \
        || fail "spoonbot-cli.1 has no section for '$command'"
done
! zcat "$root/usr/share/man/man1/spoonbot-cli.1.gz" | grep -q "$build" || fail "spoonbot-cli.1 names the build directory"
# The installed CLI flashes the firmware installed beside it (a fake avrdude records how).
mkdir -p "$work/fakebin"
printf '#!/bin/sh\nprintf "%%s\\n" "$@" > "%s/avrdude-args"\n' "$work" >"$work/fakebin/avrdude"
chmod +x "$work/fakebin/avrdude"
touch "$work/ttyFAKE0"
PATH="$work/fakebin:$PATH" XDG_DATA_DIRS="$work/none" XDG_DATA_HOME="$work/none" \
    "$root/usr/bin/spoonbot-cli" flash --port "$work/ttyFAKE0" >/dev/null
grep -qx "flash:w:$root/usr/share/spoonbot/firmware/spoonbot-firmware.hex:i" "$work/avrdude-args" \
    || fail "flash did not use the installed firmware: $(tr '\n' ' ' <"$work/avrdude-args")"
head -c1 "$root/usr/share/spoonbot/firmware/spoonbot-firmware.hex" | grep -q ':' || fail "the firmware is not Intel HEX"

# --- CI only: the real thing ---
if [ "${CI:-}" = true ] && [ "$(id -u)" = 0 ]; then
    if dpkg -s spoonbot >/dev/null 2>&1; then
        echo "spoonbot is already installed on this machine: dpkg -i skipped"
    else
        dpkg -i "$deb"
        trap 'dpkg -r spoonbot >/dev/null; rm -rf "$work"' EXIT
        [ "$(/usr/bin/spoonbot-cli --version)" = "spoonbot-cli $version" ] || fail "installed spoonbot-cli --version"
        nodisplay /usr/bin/spoonbot --version | grep -q "$version" || fail "installed spoonbot --version"
        [ -f /usr/lib/udev/rules.d/70-spoonbot.rules ] || fail "udev rule not installed"
        echo "dpkg -i: installed and ran from /usr/bin"
    fi
fi
echo "package OK"
