#!/bin/bash
# Mutation runner: puts one realistic one-line bug at a time into a scratch copy of the
# source tree, rebuilds incrementally, runs the tests and reports which mutants the suite
# kills. Slow (minutes per mutant); not part of CI's test run. See tests/mutation/README.md.
#
#   tests/mutation/run.sh [--only ID]... [--full] [--check] [--list FILE] [--work DIR]
#
# --check    only check the list (every text found exactly once) and stop
# --only ID  run only this mutant (repeatable)
# --full     always run the whole suite (default: the mutant's own suites first, the whole
#            suite only if it survives them, so "survived" always means the whole suite)
# --list     the mutant list (default: mutants.txt next to this script)
# --work     scratch directory (default: build/mutation under the source tree); the source
#            copy, its build, the logs and report.txt live there
# Without --only, the unmutated copy must first pass the whole suite. MUTATION_JOBS (2) sets
# the build and test parallelism, MUTATION_TEST_TIMEOUT_S (600) the timeout of one test.
set -u -o pipefail
run_start=$(date +%s)

here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
list="$here/mutants.txt"
work="$source_dir/build/mutation"
full=0
check=0
only=()
while [ $# -gt 0 ]; do
    case "$1" in
    --only) only+=("$2"); shift 2 ;;
    --full) full=1; shift ;;
    --check) check=1; shift ;;
    --list) list=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    *) echo "run.sh: unknown option '$1' (see the header of $0)" >&2; exit 2 ;;
    esac
done
jobs=${MUTATION_JOBS:-2}
test_timeout_s=${MUTATION_TEST_TIMEOUT_S:-600}

die() { echo "run.sh: $*" >&2; exit 2; }

# --- The list: records of "key: value" lines, separated by blank lines; '#' lines are comments.
ids=() files=() finds=() replaces=() tests=() whys=() equivalents=()
add_record() {
    [ -z "$id" ] && return
    [ -n "$file" ] && [ -n "$find" ] && [ -n "$why" ] && [ -n "$tst" ] \
        || die "$list: mutant '$id' needs file, find, replace, tests and why"
    ids+=("$id") files+=("$file") finds+=("$find") replaces+=("$replace") tests+=("$tst")
    whys+=("$why") equivalents+=("$equivalent")
}
id="" file="" find="" replace="" tst="" why="" equivalent=""
while IFS= read -r line || [ -n "$line" ]; do
    case "$line" in
    '#'*) continue ;;
    '') add_record; id="" file="" find="" replace="" tst="" why="" equivalent="" ; continue ;;
    esac
    key=${line%%: *}
    value=${line#*: }
    [ "$key" = "$line" ] && die "$list: line without 'key: ' prefix: $line"
    case "$key" in
    id) id=$value ;;
    file) file=$value ;;
    find) find=$value ;;
    replace) replace=$value ;;
    tests) tst=$value ;;
    why) why=$value ;;
    equivalent) equivalent=$value ;;
    *) die "$list: unknown key '$key' in mutant '$id'" ;;
    esac
done <"$list"
add_record

# Exactly one occurrence of $2 in file $1, else a loud failure.
count_of() {
    local content rest n=0
    content=$(<"$1")
    rest=$content
    while [[ "$rest" == *"$2"* ]]; do
        rest=${rest#*"$2"}
        n=$((n + 1))
    done
    echo "$n"
}

seen=" "
for i in "${!ids[@]}"; do
    [[ "$seen" == *" ${ids[$i]} "* ]] && die "$list: mutant id '${ids[$i]}' used twice"
    seen+="${ids[$i]} "
    f="$source_dir/${files[$i]}"
    [ -f "$f" ] || die "mutant ${ids[$i]}: no file ${files[$i]}"
    n=$(count_of "$f" "${finds[$i]}")
    [ "$n" = 1 ] || die "mutant ${ids[$i]}: the text is found $n times in ${files[$i]}, must be once: ${finds[$i]}"
    [ "${finds[$i]}" != "${replaces[$i]}" ] || die "mutant ${ids[$i]}: the replacement equals the text"
done
for o in "${only[@]+"${only[@]}"}"; do
    [[ "$seen" == *" $o "* ]] || die "--only $o: no such mutant in $list"
done

if [ "$check" = 1 ]; then
    echo "$list: ${#ids[@]} mutants, each text found exactly once"
    exit 0
fi

# --- The scratch copy, configured and built once.
src="$work/src"
build="$src/build"
logs="$work/logs"
mkdir -p "$work" "$logs"
echo "copying $source_dir to $src"
# Only files whose content differs are copied (and so get a new time stamp): a copy made
# before builds incrementally, and a file edited since is always rebuilt.
incoming="$work/incoming"
rm -rf "$incoming"
mkdir -p "$incoming" "$src"
tar -C "$source_dir" --exclude=./build --exclude='./build-*' --exclude=./.git -cf - . | tar -C "$incoming" -xf -
(cd "$incoming" && find . -type f) | while read -r f; do
    if ! cmp -s "$incoming/$f" "$src/$f"; then
        mkdir -p "$(dirname "$src/$f")"
        cp "$incoming/$f" "$src/$f"
    fi
done
rm -rf "$incoming"
# An interrupted run may have left a mutant's object behind: every mutated file is rebuilt.
for f in "${files[@]}"; do touch "$src/$f"; done
echo "configuring and building the scratch copy (log: $logs/baseline-build.log)"
(cd "$src" && cmake --preset ci && cmake --build --preset ci -j "$jobs") >"$logs/baseline-build.log" 2>&1 \
    || die "the unmutated copy does not build; see $logs/baseline-build.log"
if [ ${#only[@]} -eq 0 ]; then
    echo "running the whole suite on the unmutated copy (log: $logs/baseline-suite.log)"
    (cd "$src" && ctest --preset ci -j "$jobs") >"$logs/baseline-suite.log" 2>&1 \
        || die "the unmutated suite fails; see $logs/baseline-suite.log"
fi

# Failed test names from a ctest log, comma-separated.
failed_tests() { sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (.*/\1/p' "$1" | paste -sd, -; }

# Build targets of the tests matching regex $1: their executables (which depend on whatever
# else they run, e.g. the CLI or the firmware).
targets_for() {
    (cd "$src" && ctest --preset ci -N -V -R "$1") | sed -n 's/^.*Test command: \([^ ]*\).*/\1/p' |
        while read -r exe; do
            case "$exe" in "$build"/*) basename "$exe" ;; esac
        done | sort -u
}

# Runs ctest (extra args "$@"), log in $log; returns 0 if every test passed.
run_tests() { (cd "$src" && ctest --preset ci -j "$jobs" --timeout "$test_timeout_s" "$@") >"$log" 2>&1; }

report="$work/report.txt"
rows=()
killed=0 survived=0 compile_errors=0 equivalent_count=0

for i in "${!ids[@]}"; do
    mid=${ids[$i]}
    if [ ${#only[@]} -gt 0 ] && [[ " ${only[*]} " != *" $mid "* ]]; then
        continue
    fi
    if [ -n "${equivalents[$i]}" ]; then
        equivalent_count=$((equivalent_count + 1))
        rows+=("$(printf '%-10s %-44s %-14s %-40s %5s' "$mid" "${files[$i]}" "equivalent" "-" "-")")
        continue
    fi
    start=$(date +%s)
    target="$src/${files[$i]}"
    cp -p "$target" "$work/original"
    content=$(<"$target")
    printf '%s\n' "${content/"${finds[$i]}"/"${replaces[$i]}"}" >"$target"
    result="" by="-"
    log="$logs/$mid-build.log"
    if [ "$full" = 1 ]; then
        built=$( (cd "$src" && cmake --build --preset ci -j "$jobs") >"$log" 2>&1 && echo yes)
    else
        mapfile -t wanted < <(targets_for "${tests[$i]}")
        [ ${#wanted[@]} -gt 0 ] || die "mutant $mid: tests '${tests[$i]}' match no test"
        built=$( (cd "$src" && cmake --build --preset ci -j "$jobs" --target "${wanted[@]}") >"$log" 2>&1 && echo yes)
    fi
    if [ "$built" != yes ]; then
        result="compile error"
        compile_errors=$((compile_errors + 1))
    else
        log="$logs/$mid-tests.log"
        if [ "$full" = 0 ] && ! run_tests -R "${tests[$i]}"; then
            result="killed" by=$(failed_tests "$log")
        else
            log="$logs/$mid-build-all.log"
            if ! (cd "$src" && cmake --build --preset ci -j "$jobs") >"$log" 2>&1; then
                result="compile error"
                compile_errors=$((compile_errors + 1))
            else
                log="$logs/$mid-suite.log"
                if run_tests; then
                    result="SURVIVED"
                    survived=$((survived + 1))
                else
                    result="killed (all)" by=$(failed_tests "$log")
                fi
            fi
        fi
        [[ "$result" == killed* ]] && killed=$((killed + 1))
    fi
    # Restore; a newer time stamp makes the next build see the file (ccache has its objects).
    cp "$work/original" "$target"
    touch "$target"
    seconds=$(($(date +%s) - start))
    rows+=("$(printf '%-10s %-44s %-14s %-40s %5s' "$mid" "${files[$i]}" "$result" "$by" "$seconds")")
    echo "${rows[-1]}"
done
wall=$(($(date +%s) - run_start))

{
    printf '%-10s %-44s %-14s %-40s %5s\n' "id" "file" "result" "killed by" "s"
    printf '%s\n' "${rows[@]}"
    echo
    scored=$((killed + survived))
    if [ "$scored" -gt 0 ]; then
        echo "score: $killed of $scored non-equivalent mutants killed ($((100 * killed / scored)) %, rounded down)"
    fi
    echo "survived: $survived; compile errors (not scored): $compile_errors; equivalent (not run): $equivalent_count"
    echo "mutants in the list: ${#ids[@]}; wall time of this run (copy, build, baseline included): ${wall} s ($((wall / 60)) min)"
} | tee "$report"
echo "report written to $report"
[ "$survived" -eq 0 ]
