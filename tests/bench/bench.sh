#!/usr/bin/env bash
# Benchmark of sphsolve (not part of the test suite).
#
#   tests/bench/bench.sh [--build DIR] [--solver NAME] [--threads "1 2"] [--repeat N]
#                        [--sizes "50k 500k 2M"] [--no-case1] [--legacy PATH]
#                        [--sizes3d "30k 260k 1M"] [--physics]
#
# Case1 (the demo dam break, 5 123 particles) to t = 3 s, and the same dam
# break at a finer spacing (about 50 k, 500 k and 2 M particles) for a short
# physical time; with --sizes3d, the 3D Case5 (29 814 particles) and the
# same case at finer spacings (about 260 k and 1 M particles), run by
# sphsolve's 3D solver (--sizes "" --no-case1 --sizes3d "..." for 3D
# alone). Per run: wall time (median of --repeat runs), steps,
# particle-steps per second, ns per particle-step, threads, peak RSS and
# bytes per particle. With --legacy PATH, the legacy SPHYSICS_2D binary runs
# on the same generator output in the same invocation and Case1 gets the
# ratio. Quote medians: shared machines are noisy.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build="$src/build" solver=sphsolve threads="1 2" repeat=3 sizes="50k 500k 2M" case1=1 legacy=""
sizes3d="" physics=0
while [ $# -gt 0 ]; do
    case $1 in
    --build) build=$(cd "$2" && pwd); shift ;;
    --solver) solver=$2; shift ;;
    --threads) threads=$2; shift ;;
    --repeat) repeat=$2; shift ;;
    --sizes) sizes=$2; shift ;;
    --sizes3d) sizes3d=$2; shift ;;
    --no-case1) case1=0 ;;
    --physics) physics=1 ;;
    --legacy) legacy=$(realpath "$2"); shift ;;
    -h | --help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option $1" >&2; exit 2 ;;
    esac
    shift
done
sphgen="$build/sphgen/sphgen" sphsolve="$build/sphsolve/$solver"
[ -x "$sphgen" ] && [ -x "$sphsolve" ] || { echo "bench.sh: build first (no $sphsolve)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# measure DIR THREADS: sets np, steps, med (median wall s), rss (peak kB), all
measure() {
    local dir=$1 t=$2 times=() wall kb
    np=$(sed -n 26p "$dir/INDAT" | tr -d ' ') rss=0 steps=0
    for ((r = 1; r <= repeat; r++)); do
        rm -rf "$work/run" && cp -r "$dir" "$work/run"
        /usr/bin/time -f "%e %M" -o "$work/time" "$sphsolve" -t "$t" "$work/run" > "$work/log"
        read -r wall kb < "$work/time"
        times+=("$wall")
        [ "$kb" -gt "$rss" ] && rss=$kb
        steps=$(grep -oE '^done: [0-9]+ steps' "$work/log" | awk '{print $2}')
    done
    med=$(printf '%s\n' "${times[@]}" | median)
    all="${times[*]}"
}

# row NAME THREADS NS_PER_PARTICLE_STEP -> one table row from the last measure
row() {
    awk -v n="$1" -v t="$2" -v ns="$3" -v np="$np" -v s="$steps" -v w="$med" -v kb="$rss" \
        -v all="$all" 'BEGIN {
        printf "| %s | %d | %d | %d | %.1f | %.3g | %.0f | %.1f | %.0f | %s |\n", n, np, t, s, w,
               np * s / w, ns, kb / 1024, kb * 1024 / np, all }'
}

header() {
    echo "| case | particles | threads | steps | wall s (median) | particle-steps/s | ns per particle-step (*) | peak RSS MB | bytes/particle | all runs (s) |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
}

echo "sphsolve: $("$sphsolve" --version)"
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, $(free -g | awk '/Mem/ {print $2}') GB"
echo
header
if [ $case1 -eq 1 ]; then
    mkdir -p "$work/case1"
    (cd "$work/case1" && "$sphgen" -q "$src/cases/Case1/Case1.txt")
    for t in $threads; do
        measure "$work/case1" "$t"
        row "Case1, t = 3 s" "$t" "$(awk -v w="$med" -v s="$steps" -v np="$np" 'BEGIN { print 1e9 * w / (s * np) }')"
    done
    if [ $physics -eq 1 ]; then
        # ratio BASE_MEDIAN: the last measure's median over it
        ratio() { awk -v a="$med" -v b="$1" 'BEGIN { printf "%.2f", a / b }'; }
        for t in $threads; do
            measure "$work/case1" "$t"
            base=$med
            for term in "density_diffusion = molteni" "density_diffusion = fourtakas" \
                "density_diffusion = antuono" "shifting = lind"; do
                rm -rf "$work/phys" && cp -r "$work/case1" "$work/phys"
                printf 'version = 1\n%s\n' "$term" > "$work/phys/PHYSICS"
                measure "$work/phys" "$t"
                row "Case1 + $term ($(ratio "$base") x)" "$t" "$(awk -v w="$med" -v s="$steps" -v np="$np" 'BEGIN { print 1e9 * w / (s * np) }')"
            done
            rm -rf "$work/thick" && mkdir -p "$work/thick"
            awk '{ print } /^  periodic:/ { print "  boundary_layers: 5" }' "$src/cases/Case1/Case1.yaml" > "$work/thick.yaml"
            "$sphgen" -q -o "$work/thick" "$work/thick.yaml"
            measure "$work/thick" "$t"
            base=$med
            row "Case1, walls 5 layers" "$t" "$(awk -v w="$med" -v s="$steps" -v np="$np" 'BEGIN { print 1e9 * w / (s * np) }')"
            printf 'version = 1\nmdbc = free_slip\n' > "$work/thick/PHYSICS"
            measure "$work/thick" "$t"
            row "Case1, walls 5 layers + mdbc = free_slip ($(ratio "$base") x)" "$t" "$(awk -v w="$med" -v s="$steps" -v np="$np" 'BEGIN { print 1e9 * w / (s * np) }')"
        done
    fi
    if [ -n "$legacy" ]; then
        ltimes=()
        for ((r = 1; r <= repeat; r++)); do
            rm -rf "$work/legacy" && cp -r "$work/case1" "$work/legacy"
            (cd "$work/legacy" && /usr/bin/time -f "%e" -o "$work/ltime" "$legacy" > /dev/null)
            ltimes+=("$(cat "$work/ltime")")
        done
        lmed=$(printf '%s\n' "${ltimes[@]}" | median)
        echo
        echo "legacy SPHYSICS_2D on the same IPART: median ${lmed} s (runs: ${ltimes[*]})"
    fi
fi
# The dam break at finer spacings: dx for the target size, a few tens of
# steps. Reading IPART and writing the last files weigh heavily in so few
# steps, so each size runs twice, to t and to 2t: the cost per
# particle-step is the difference of the two walls over the difference of
# their steps (the time loop alone).
# scaled NAME LABEL CASEFILE DX SPACING_LINE SPACING_VALUES TMAX_LINE TMAX_PER_DX
#        DT_LINE DT_PER_DX: the case at spacing DX (the spacing line written
# as SPACING_VALUES copies of DX), run to t = TMAX_PER_DX dx and to 2t with a
# first dt of DT_PER_DX dx, one row per thread count from the difference
scaled() {
    local name=$1 label=$2 casefile=$3 dx=$4 sl=$5 sv=$6 tl=$7 tk=$8 dl=$9 dk=${10} len t w1 s1
    for len in 1 2; do
        d="$work/${name}_$len"
        mkdir -p "$d"
        awk -v dx="$dx" -v len="$len" -v sl="$sl" -v sv="$sv" -v tl="$tl" -v tk="$tk" -v dl="$dl" \
            -v dk="$dk" 'NR == sl { v = dx; for (k = 1; k < sv; k++) v = v "," dx; print v "  spacing"; next }
                         NR == tl { printf "%.6g,%.6g  tmax, out\n", len * tk * dx, len * tk * dx; next }
                         NR == dl { printf "%.6g,1  dt\n", dk * dx; next } { print }' \
            "$casefile" > "$d/case.txt"
        (cd "$d" && "$sphgen" -q case.txt)
    done
    for t in $threads; do
        measure "$work/${name}_1" "$t"
        w1=$med s1=$steps
        measure "$work/${name}_2" "$t"
        row "$label dx = $dx" "$t" "$(awk -v w1="$w1" -v s1="$s1" -v w2="$med" -v s2="$steps" -v np="$np" \
            'BEGIN { print (s2 > s1) ? 1e9 * (w2 - w1) / ((s2 - s1) * np) : 0 }')"
    done
}
for size in $sizes; do
    case $size in
    50k) dx=0.0096 ;; 500k) dx=0.003 ;; 2M) dx=0.0015 ;;
    *) echo "bench.sh: size $size: expected 50k, 500k or 2M" >&2; exit 2 ;;
    esac
    # same geometry; the first, fixed dt and tmax scale with the spacing
    scaled "dam_$size" "dam break" "$src/cases/Case1/Case1.txt" "$dx" 18 2 31 0.15 34 0.004
done
# 3D: Case5 at finer spacings, the same two-length method
for size in $sizes3d; do
    case $size in
    30k) dx=0.0225 ;; 260k) dx=0.0099 ;; 1M) dx=0.006 ;;
    *) echo "bench.sh: 3D size $size: expected 30k, 260k or 1M" >&2; exit 2 ;;
    esac
    scaled "case5_$size" "3D Case5" "$src/cases/Case5/Case5.txt" "$dx" 18 3 60 0.5 63 0.002
done
echo
echo "(*) Case1: wall / (steps x particles). Dam breaks: the time loop alone, from a run to t and"
echo "one to 2t: (wall(2t) - wall(t)) / ((steps(2t) - steps(t)) x particles); the row shows the 2t run."
