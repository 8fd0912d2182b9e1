#!/usr/bin/env bash
# martin_moyce.sh --build DIR [--work DIR] [--threads N] [--resolution]
#                 [--write RESULTS.md]
# The 2D dam break (cases/Case1) against Martin & Moyce (1952), n^2 = 2
# (../shared/validation/martin_moyce_1952_n2.csv), as issue 15 measures it:
# the surge front over T <= 3.3 and the residual column over tau <= 2.21
# (tests/check_martin_moyce.c says how). Runs, each to t = 0.8 s (past the
# last compared point, tau = 2.21 at t = 0.71 s), Case1 with the legacy
# numerics, cases/Case1/Case1_modern.yaml, and the variants below (each a
# YAML case with sed edits); with --resolution, the modern case at dx =
# 0.03, 0.015 and 0.0075 m too (the last about 20 minutes on two cores).
# Prints one Markdown table row per run with the largest deviations and the
# cost per particle-step, then each run's table; writes a plot of front and
# column against the experiment (SVG, gnuplot) into the work directory, and
# with --write, the table and the plot into RESULTS.md's section between
# its martin_moyce.sh markers (the SVG beside it). The runs stay in the
# work directory (default: a temporary one, removed), each run's front and
# column time series in series.csv.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build= work= threads=2 resolution=0 results=
usage() { echo "usage: martin_moyce.sh --build DIR [--work DIR] [--threads N] [--resolution] [--write RESULTS.md]" >&2; exit 2; }
while [ $# -gt 0 ]; do
    case $1 in
    --build) build=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --resolution) resolution=1; shift ;;
    --write) results=$2; shift 2 ;;
    *) usage ;;
    esac
done
[ -n "$build" ] || { echo "martin_moyce.sh: --build DIR is required" >&2; exit 2; }
legacy=${SPH_LEGACY_DIR:-$root/../shared/legacy}
csv=$(cd "$legacy/.." && pwd)/validation/martin_moyce_1952_n2.csv
[ -f "$csv" ] || { echo "martin_moyce.sh: $csv: not found" >&2; exit 2; }
sphgen=$build/sphgen/sphgen sphsolve=$build/sphsolve/sphsolve check=$build/tests/check_martin_moyce
for t in "$sphgen" "$sphsolve" "$check"; do
    [ -x "$t" ] || { echo "martin_moyce.sh: $t: not built" >&2; exit 2; }
done
if [ -z "$work" ]; then
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work"
plain=$root/cases/Case1/Case1.yaml modern=$root/cases/Case1/Case1_modern.yaml

# name | case | sed edits of the case (; between)
variants=(
    "legacy numerics|$plain|"
    "modern (Case1_modern.yaml)|$modern|"
    "legacy boundary, Fourtakas|$plain|/^domain:/i physics: {density_diffusion: fourtakas}"
    "modern, no-slip mDBC|$modern|s/mdbc: free_slip /mdbc: no_slip /"
    "modern, alpha 0.1|$modern|s/viscosity_value: 0.85 /viscosity_value: 0.1 /"
    "modern, alpha 0.1, sound_coef 10|$modern|s/viscosity_value: 0.85 /viscosity_value: 0.1 /;s/sound_coef: 20.0 /sound_coef: 10.0 /"
    "modern, delta-SPH|$modern|s/density_diffusion: fourtakas /density_diffusion: antuono /"
    "modern, delta-SPH, alpha 0.1|$modern|s/density_diffusion: fourtakas /density_diffusion: antuono /;s/viscosity_value: 0.85 /viscosity_value: 0.1 /"
)
if [ $resolution -eq 1 ]; then
    for dx in 0.015 0.0075; do
        variants+=("modern, dx = $dx m|$modern|s/^  dx: 0.03 /  dx: $dx /;s/^  dz: 0.03\$/  dz: $dx/;s/xmin: 0.03, xmax: 1.0, zmin: 0.03/xmin: $dx, xmax: 1.0, zmin: $dx/")
    done
fi

summary="| run | dx (m) | particles | alpha | c0 coefficient | physics | front, largest deviation | column, largest deviation | steps | ns per particle-step ($threads threads) |
|---|---|---|---|---|---|---|---|---|---|"
details=
series=()
k=0
for v in "${variants[@]}"; do
    IFS='|' read -r name case edits <<< "$v"
    k=$((k + 1))
    dir=$work/run$k
    rm -rf "$dir" && mkdir -p "$dir"
    sed -e 's/^  end: 3.0 /  end: 0.8 /' "$case" > "$dir.yaml"
    [ -z "$edits" ] || sed -i -e "$edits" "$dir.yaml"
    "$sphgen" -q -o "$dir" "$dir.yaml" || { echo "martin_moyce.sh: $name: sphgen exited with $?" >&2; continue; }
    t0=$(date +%s.%N)
    "$sphsolve" -q -t "$threads" "$dir" || echo "martin_moyce.sh: $name: sphsolve exited with $?" >&2
    t1=$(date +%s.%N)
    out=$("$check" "$dir" "$csv" --series "$dir/series.csv" 2>&1 || true)
    front=$(grep -oE 'front: [0-9]+ points \(T <= 3.3\), largest deviation [0-9.]+ %' <<< "$out" | grep -oE '[0-9.]+ %$' || true)
    column=$(grep -oE 'column: [0-9]+ points \(tau <= 2.21\), largest deviation [0-9.]+ %' <<< "$out" | grep -oE '[0-9.]+ %$' || true)
    np=$(sed -n 26p "$dir/INDAT" | tr -d ' ')
    # RESTART: the steps and time of the last PART file, a little before t = 0.8 s
    steps=$(awk 'NR == 1 { print $1 }' "$dir/RESTART" 2> /dev/null || echo 0)
    trest=$(awk 'NR == 1 { print $2 + 0 }' "$dir/RESTART" 2> /dev/null || echo 0)
    y() { grep -E "^  $1:" "$dir.yaml" | head -n 1 | awk '{ print $2 }'; }
    physics=$(awk '/^physics:/ { p = 1; next } p && /^  [a-z_]+: / && $2 != "none" { printf "%s%s %s", n++ ? ", " : "", $1, $2 } p && /^[a-z]/ { p = 0 }' "$dir.yaml" | sed 's/://g')
    [ -n "$physics" ] || physics=$(grep -oE '^physics: \{.*\}' "$dir.yaml" | sed 's/^physics: {//; s/}$//')
    ns=$(awk -v a="$t0" -v b="$t1" -v n="$np" -v s="$steps" -v t="$trest" 'BEGIN { if (n * s > 0) printf "%.0f", (b - a) * (t / 0.8) * 1e9 / (n * s); else print "?" }')
    summary+="
| $name | $(y dx) | $np | $(y viscosity_value) | $(y sound_coef) | ${physics:-none} | ${front:-?} | ${column:-?} | $steps | $ns |"
    details+="
#### $name

$(grep -v '^$' <<< "$out")
"
    series+=("$name|$dir/series.csv")
done
echo "$summary"
echo "$details"

# the plot: the experiment and every run
plot=$work/martin_moyce.svg
if command -v gnuplot > /dev/null; then
    {
        echo "set terminal svg size 1000,420 font 'Sans,11' noenhanced"
        echo "set output '$plot'"
        echo "set datafile separator ','"
        echo "set multiplot layout 1,2"
        # panel SERIES X_COLUMN Y_COLUMN: the experiment's series and every run's
        panel() {
            printf "plot '%s' using (strcol(1) eq '%s' ? \$2 : 1/0):3 with points pt 7 lc rgb 'black' title 'Martin & Moyce (1952)'" "$csv" "$1"
            for s in "${series[@]}"; do
                IFS='|' read -r name file <<< "$s"
                printf ", '%s' using %d:%d with lines title '%s'" "$file" "$2" "$3" "$name"
            done
            echo
        }
        echo "set key left top font 'Sans,9'"
        echo "set xlabel 'T = t sqrt(2g/a)'; set ylabel 'front Z = x / a'; set xrange [0:3.4]"
        panel front 2 3
        echo "set key right top font 'Sans,9'"
        echo "set xlabel 'tau = t sqrt(g/a)'; set ylabel 'column H* = h / 2a'; set xrange [0:2.4]"
        panel height 4 5
        echo "unset multiplot"
    } > "$work/plot.gp"
    gnuplot "$work/plot.gp" && echo "plot: $plot" >&2
fi

# RESULTS.md: the section between the markers
if [ -n "$results" ]; then
    begin='<!-- martin_moyce.sh: begin -->' end='<!-- martin_moyce.sh: end -->'
    grep -qF "$begin" "$results" && grep -qF "$end" "$results" ||
        { echo "martin_moyce.sh: $results: no '$begin' ... '$end' section" >&2; exit 2; }
    svg=$(dirname "$results")/martin_moyce.svg
    [ -f "$plot" ] && cp "$plot" "$svg.tmp" && mv "$svg.tmp" "$svg"
    block="$begin
Written by \`tests/validation/martin_moyce.sh$([ $resolution -eq 1 ] && echo " --resolution")\` ($(git -C "$root" rev-parse --short HEAD 2> /dev/null || echo '?'), $(date -u +%Y-%m-%d), $threads threads):

$summary

![front and column against Martin & Moyce](martin_moyce.svg)
$end"
    awk -v b="$begin" -v e="$end" -v blk="$block" '
        index($0, b) { print blk; skip = 1; next }
        index($0, e) { skip = 0; next }
        !skip { print }' "$results" > "$results.tmp" && mv "$results.tmp" "$results"
    echo "wrote $results and $svg" >&2
fi
