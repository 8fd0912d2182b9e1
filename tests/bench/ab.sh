#!/usr/bin/env bash
# A/B benchmark of two sphsolve builds (not part of the test suite): the
# same cases run by build A and build B interleaved, A B A B ..., so that a
# change in the machine's speed during the measurement falls on both.
#
#   tests/bench/ab.sh A_BUILD B_BUILD [--runs N] [--threads T] [--cases "1 2"]
#                     [--solver NAME] [--tmax "1:3.0 2:1.2"]
#
# A_BUILD and B_BUILD are build directories (A: before a change, B: after
# it). Each case (our cases/CaseN/CaseN.txt, generated once by A's sphgen)
# runs N times per build (default 5) on T threads (default 2), to the
# case's own tmax unless --tmax gives one per case. Prints per case the
# median wall time of each build, B's median over A's (the change's cost:
# 1.03 is 3 % slower) and whether the two builds' DT, ENERGY and PART
# files are byte-identical. Run it on a quiet machine.
set -euo pipefail

usage() { sed -n '2,15p' "$0"; exit 2; }
[ $# -ge 2 ] || usage
a=$(cd "$1" && pwd) b=$(cd "$2" && pwd)
shift 2
runs=5 threads=2 cases="1 2" solver=sphsolve tmax=""
while [ $# -gt 0 ]; do
    case $1 in
    --runs) runs=$2; shift ;;
    --threads) threads=$2; shift ;;
    --cases) cases=$2; shift ;;
    --solver) solver=$2; shift ;;
    --tmax) tmax=$2; shift ;;
    -h | --help) usage ;;
    *) echo "ab.sh: unknown option $1" >&2; exit 2 ;;
    esac
    shift
done
src=$(cd "$(dirname "$0")/../.." && pwd)
for d in "$a" "$b"; do
    [ -x "$d/sphsolve/$solver" ] || { echo "ab.sh: no $d/sphsolve/$solver (build it first)" >&2; exit 2; }
done
[ -x "$a/sphgen/sphgen" ] || { echo "ab.sh: no $a/sphgen/sphgen" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "A: $a ($("$a/sphsolve/$solver" --version))"
echo "B: $b ($("$b/sphsolve/$solver" --version))"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores; $threads thread(s), $runs runs per build, interleaved A B"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| case | tmax (s) | A median (s) | B median (s) | B / A | A runs | B runs | files |"
echo "|---|---|---|---|---|---|---|---|"
for c in $cases; do
    in="$src/cases/Case$c/Case$c.txt"
    [ -f "$in" ] || { echo "ab.sh: no $in" >&2; exit 2; }
    mkdir -p "$work/gen$c"
    (cd "$work/gen$c" && "$a/sphgen/sphgen" -q "$in")
    t=$(echo " $tmax " | grep -oE " $c:[0-9.eE+-]+ " | cut -d: -f2 | tr -d ' ' || true)
    # INDAT line 31 is tmax
    if [ -n "$t" ]; then sed -i "31s/.*/   $t/" "$work/gen$c/INDAT"; else t=$(sed -n 31p "$work/gen$c/INDAT" | tr -d ' '); fi
    ta=() tb=()
    for ((r = 1; r <= runs; r++)); do
        for side in a b; do
            dir=${!side}
            rm -rf "$work/run_$side" && cp -r "$work/gen$c" "$work/run_$side"
            /usr/bin/time -f "%e" -o "$work/time" "$dir/sphsolve/$solver" -q -t "$threads" \
                "$work/run_$side" > /dev/null
            if [ $side = a ]; then ta+=("$(cat "$work/time")"); else tb+=("$(cat "$work/time")"); fi
        done
    done
    same=identical
    for f in DT ENERGY $(cd "$work/run_a" && ls PART_* 2>/dev/null); do
        cmp -s "$work/run_a/$f" "$work/run_b/$f" || { same="differ ($f)"; break; }
    done
    ma=$(printf '%s\n' "${ta[@]}" | median) mb=$(printf '%s\n' "${tb[@]}" | median)
    awk -v c="Case$c" -v t="$t" -v ma="$ma" -v mb="$mb" -v ra="${ta[*]}" -v rb="${tb[*]}" -v s="$same" \
        'BEGIN { printf "| %s | %s | %.2f | %.2f | %.3f | %s | %s | %s |\n", c, t, ma, mb, mb / ma, ra, rb, s }'
done
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
