#!/usr/bin/env bash
# Every file the build found on the system (config directories, programs, include directories
# and libraries; see found_paths) belongs to a Debian package that PACKAGES_TXT installs:
# listed there, or a hard dependency of a listed one. CI installs that list without recommends
# on a fresh machine, so a package present here only by hand or as a Recommends fails here
# first, by name.
#   check_packages.sh BUILD_DIR PACKAGES_TXT
set -euo pipefail
build=$1 list=$2
fail() { echo "FAIL: $*" >&2; exit 1; }

mapfile -t listed < <(grep -v '^#' "$list" | sed 's/[[:space:]]//g' | grep -v '^$')
[ ${#listed[@]} -gt 0 ] || fail "$list lists no package"
# Installed packages only: the closure is what a no-recommends install of the list brings.
# Essential packages are on every Debian system.
closure=$({ apt-cache depends --recurse --installed --no-recommends --no-suggests --no-conflicts \
                --no-breaks --no-replaces --no-enhances "${listed[@]}" | grep -v '^ '
            dpkg-query -W -f='${Package} ${Essential}\n' | sed -n 's/ yes$//p'; } | sort -u)
for package in "${listed[@]}"; do
    grep -qxF "$package" <<<"$closure" || fail "$package (listed in $list) is not installed"
done

# What the build uses from the system, one path per line: the *_DIR entries of every
# CMakeCache.txt under BUILD_DIR (find_package's config directories), the programs it found
# (find_program, compilers), and the include directories and libraries on its compile and
# link lines (build.ninja). Optional finds that nothing uses are not listed.
found_paths() {
    local caches ninjas
    caches=$(find "$build" -name CMakeCache.txt)
    ninjas=$(find "$build" -name build.ninja)
    # shellcheck disable=SC2086
    {
        sed -n 's/^[A-Za-z0-9_]*_DIR:PATH=\(\/.*\)/\1/p' $caches
        sed -n 's/^[A-Za-z0-9_.+-]*:FILEPATH=\(\/.*\)/\1/p' $caches \
            | while read -r f; do if [ -f "$f" ] && [ -x "$f" ]; then echo "$f"; fi; done
        grep -ohE -- '(-isystem |-I)/[^ ]+' $ninjas | sed 's/^-isystem //; s/^-I//'
        grep -ohE -- '/usr/[^ ]+\.(so|a)(\.[0-9.]+)?' $ninjas
    } | sort -u
}

# Each path with the file that stands for it: a config directory's first .cmake file, an
# include directory's first header; directories many packages share say nothing and are left out.
probes() {
    local path file
    while read -r path; do
        case "$path" in
            "$build"* | "$source_dir"* | /tmp/*) continue ;;
            /usr/include | /usr/include/*-linux-gnu | /usr/lib | /usr/lib/*-linux-gnu | /usr/share) continue ;;
        esac
        file=$path
        if [ -d "$path" ]; then
            # -quit, not "| head": under pipefail a SIGPIPE'd find would end this loop early.
            file=$(find "$path" -maxdepth 1 -type f -name '*.cmake' -print -quit)
            [ -n "$file" ] || file=$(find "$path" -maxdepth 2 -type f -print -quit)
        fi
        [ -f "$file" ] && printf '%s\t%s\n' "$path" "$file"
    done < <(found_paths)
}

# dpkg knows a file by the name its package ships: itself, the target of its symlinks, or
# (merged /usr) the same path without /usr.
names_of() { local f=$1 r; r=$(readlink -f "$f"); printf '%s\n' "$f" "$r" "${f#/usr}" "${r#/usr}"; }

source_dir=$(cd "$(dirname "$0")/../.." && pwd)
mapfile -t pairs < <(probes)
[ ${#pairs[@]} -gt 0 ] || fail "no configured path found in $build"
owners=$(for pair in "${pairs[@]}"; do names_of "${pair#*$'\t'}"; done | grep '^/' | sort -u \
             | xargs dpkg -S 2>/dev/null || true)

checked=0 missing=""
for pair in "${pairs[@]}"; do
    path=${pair%%$'\t'*} file=${pair#*$'\t'}
    pkgs=$(names_of "$file" | while read -r name; do
               awk -v n="$name" -F': ' '$2 == n { gsub(/, /, "\n", $1); print $1 }' <<<"$owners"
           done | sed 's/:[a-z0-9]*$//' | sort -u)
    [ -n "$pkgs" ] || continue # not from a package (e.g. /usr/local): nothing to install
    checked=$((checked + 1))
    ok=0
    for p in $pkgs; do grep -qxF "$p" <<<"$closure" && ok=1; done
    [ $ok = 1 ] || missing="$missing
  $path  (package: $(tr '\n' ' ' <<<"$pkgs"))"
done

[ $checked -gt 0 ] || fail "no configured path in $build maps to a Debian package: nothing was checked"
[ -z "$missing" ] || fail "the build uses packages that $list does not install (without recommends):$missing
Add them to $list."
echo "$checked configured paths, all from the ${#listed[@]} listed packages or their hard dependencies"
