#!/usr/bin/env bash
# Side by side with the legacy Fortran (not part of the test suite): the
# legacy SPHYSICS_2D and one or more sphsolve builds on the same generator
# output, interleaved (L B1 B2 ... L B1 B2 ...), so that a change in the
# machine's speed falls on all of them.
#
#   tests/bench/legacy_sbs.sh --legacy PATH [--case N] [--tmax T] [--runs R]
#                             [--threads T] BUILD...
#
# PATH is an SPHYSICS_2D built from the public source for the case (with
# the makefile list the legacy generator writes for it; Case3: gfortran
# -O3, kind_XZ = 8). The case is our cases/CaseN/CaseN.txt (default 3),
# generated once by the first build's sphgen, run to T (default 1.0 s) R
# times (default 3) per program, the builds on T threads (default 2).
# Prints each program's wall times, median and the legacy's median over
# it (and the median of the rounds' ratios), and a probe of the machine
# before and after: the speed of a loop
# over cached data on one core alone and on every core at once. Where the
# cores are much slower together than alone (a virtual machine whose cores
# share a physical one, or a busy host), the threaded runs are slowed and
# the legacy, on one core, is not: quote ratios from a quiet spell.
set -euo pipefail

usage() { sed -n '2,21p' "$0"; exit 2; }
legacy="" case=3 tmax=1.0 runs=3 threads=2 builds=()
while [ $# -gt 0 ]; do
    case $1 in
    --legacy) legacy=$(realpath "$2"); shift ;;
    --case) case=$2; shift ;;
    --tmax) tmax=$2; shift ;;
    --runs) runs=$2; shift ;;
    --threads) threads=$2; shift ;;
    -h | --help) usage ;;
    -*) echo "legacy_sbs.sh: unknown option $1" >&2; exit 2 ;;
    *) builds+=("$(cd "$1" && pwd)") ;;
    esac
    shift
done
[ -n "$legacy" ] && [ -x "$legacy" ] || { echo "legacy_sbs.sh: --legacy PATH (an executable) is required" >&2; exit 2; }
[ ${#builds[@]} -gt 0 ] || { echo "legacy_sbs.sh: no build given" >&2; exit 2; }
for d in "${builds[@]}"; do
    [ -x "$d/sphsolve/sphsolve" ] || { echo "legacy_sbs.sh: no $d/sphsolve/sphsolve (build it first)" >&2; exit 2; }
done
src=$(cd "$(dirname "$0")/../.." && pwd)
in="$src/cases/Case$case/Case$case.txt"
[ -f "$in" ] || { echo "legacy_sbs.sh: no $in" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# the probe: ns per element of a loop over 320 KB, one core alone, then
# all cores at once (the slowest of them)
cat > "$work/probe.c" << 'EOF'
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
int main(void) {
    enum { N = 20000, REPS = 2000 };
    double *a = malloc(N * sizeof *a), *b = malloc(N * sizeof *b);
    for (int i = 0; i < N; i++) { a[i] = i; b[i] = 0; }
    double t0 = now();
    for (int r = 0; r < REPS; r++)
        for (int i = 0; i < N; i++) b[i] += 1.0001 * a[i];
    printf("%.3f\n", (now() - t0) / REPS / N * 1e9 + 0 * b[1]);
    return 0;
}
EOF
probe() {
    local one all ncpu
    ncpu=$(nproc)
    one=$("$work/probe")
    all=$(for ((c = 0; c < ncpu; c++)); do "$work/probe" & done | sort -g | tail -1; wait)
    echo "probe ($1): one core alone $one ns/element, $ncpu cores at once $all ns/element (slowest)"
}
cc -O2 -o "$work/probe" "$work/probe.c"

echo "legacy: $legacy"
for d in "${builds[@]}"; do echo "build: $d ($("$d/sphsolve/sphsolve" --version))"; done
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores; builds on $threads thread(s); Case$case to t = $tmax s, $runs runs each, interleaved"
probe before
mkdir -p "$work/gen"
(cd "$work/gen" && "${builds[0]}/sphgen/sphgen" -q "$in")
sed -i "31s/.*/   $tmax/" "$work/gen/INDAT" # INDAT line 31 is tmax
declare -A times
for ((r = 1; r <= runs; r++)); do
    for k in L $(seq 0 $((${#builds[@]} - 1))); do
        rm -rf "$work/run" && cp -r "$work/gen" "$work/run"
        if [ "$k" = L ]; then
            (cd "$work/run" && /usr/bin/time -f "%e" -o "$work/time" "$legacy" > /dev/null 2>&1)
        else
            /usr/bin/time -f "%e" -o "$work/time" "${builds[$k]}/sphsolve/sphsolve" -q -t "$threads" \
                "$work/run" > /dev/null
        fi
        times[$k]="${times[$k]:-} $(cat "$work/time")"
    done
done
probe after
echo
# per build: the medians' ratio, and the median of each round's ratio
# (the legacy's run over the build's run just after it: a drift in the
# machine's speed between rounds cancels)
echo "| program | wall s (median) | runs (s) | legacy / it (medians) | legacy / it (median of rounds) |"
echo "|---|---|---|---|---|"
ml=$(printf '%s\n' ${times[L]} | median)
echo "| legacy SPHYSICS_2D | $ml | ${times[L]# } | 1 | 1 |"
for k in $(seq 0 $((${#builds[@]} - 1))); do
    m=$(printf '%s\n' ${times[$k]} | median)
    mr=$(paste <(printf '%s\n' ${times[L]}) <(printf '%s\n' ${times[$k]}) | awk '{ print $1 / $2 }' | median)
    awk -v n="${builds[$k]}" -v m="$m" -v l="$ml" -v r="${times[$k]# }" -v t="$threads" -v mr="$mr" \
        'BEGIN { printf "| %s (%s threads) | %s | %s | %.2fx | %.2fx |\n", n, t, m, r, l / m, mr }'
done
