#!/usr/bin/env bash
# Writes a gzipped man page for PROGRAM from its own --help and --version (help2man), so the
# page never drifts from the program. With --subcommands, PROGRAM's --help lists commands
# ("Commands:" then "  name  summary" lines) and each command's --help becomes a subsection.
#   manpage.sh OUT.1.gz PROGRAM "one-line description" [--subcommands]
set -euo pipefail
out=$1 program=$2 name=$3 mode=${4:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Text printed by the program, made safe for roff: backslashes, and dots or quotes that
# would start a request at the beginning of a line.
roff_text() { sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }

include=()
if [ "$mode" = --subcommands ]; then
    commands=$("$program" --help | sed -n '/^Commands:/,$p' | sed -n 's/^  \([a-z][a-z0-9-]*\) .*/\1/p')
    [ -n "$commands" ] || { echo "manpage.sh: $program --help lists no commands" >&2; exit 1; }
    {
        echo "[COMMANDS]"
        for command in $commands; do
            echo ".SS $command"
            echo ".nf"
            "$program" "$command" --help | roff_text
            echo ".fi"
        done
    } >"$work/commands.h2m"
    include=(--include "$work/commands.h2m")
fi
help2man --no-info --no-discard-stderr --section 1 --name "$name" "${include[@]}" \
         --output "$work/page.1" "$program"
gzip -9n -c "$work/page.1" >"$out"
