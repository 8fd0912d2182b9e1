#!/usr/bin/env bash
# Generator timings (not part of the test suite).
#
#   tests/bench/gen_bench.sh [--build DIR] [--repeat N] [CASEFILE...]
#
# sphgen on each demo case (default: cases/Case*/Case*.txt) into a fresh
# directory, --repeat times (default 5): the median wall time, the peak
# resident memory and the particle count. Quote medians: shared machines
# are noisy.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build="$src/build" repeat=5
while [ $# -gt 0 ]; do
    case $1 in
    --build) build=$(cd "$2" && pwd); shift ;;
    --repeat) repeat=$2; shift ;;
    -h | --help) sed -n '2,9p' "$0"; exit 0 ;;
    -*) echo "gen_bench.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
    esac
    shift
done
sphgen="$build/sphgen/sphgen"
[ -x "$sphgen" ] || { echo "gen_bench.sh: build first (no $sphgen)" >&2; exit 2; }
[ $# -gt 0 ] || set -- "$src"/cases/Case*/Case*.txt
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "| case | np | wall ms (median of $repeat) | runs (ms) | peak RSS MB |"
echo "|---|---|---|---|---|"
for c in "$@"; do
    times=() rss=0
    for ((r = 0; r < repeat; r++)); do
        rm -rf "$work/out" && mkdir "$work/out"
        t0=$EPOCHREALTIME
        /usr/bin/time -f "%M" -o "$work/t" "$sphgen" -q -o "$work/out" "$c" > /dev/null 2>&1
        t1=$EPOCHREALTIME
        read -r m < "$work/t"
        times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", (b - a) * 1000 }')")
        [ "$m" -gt "$rss" ] && rss=$m
    done
    np=$(sed -n 26p "$work/out/INDAT" | tr -d ' ')
    med=$(printf '%s\n' "${times[@]}" | median)
    echo "| $(basename "$c" .txt) | $np | $med | ${times[*]} | $(awk -v k="$rss" 'BEGIN { printf "%.1f", k / 1024 }') |"
done
