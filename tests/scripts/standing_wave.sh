#!/usr/bin/env bash
# standing_wave.sh SPHGEN SPHSOLVE CASEFILE: the first sloshing mode of a
# tank of still water keeps the period of linear theory within 3 %.
# CASEFILE is a still tank (tests/data/hydrostatic_tank.txt: walls at
# x = 0 and 1 m, water 0.4 m deep); the run starts from its flat surface
# with the velocity of the standing wave eta = a cos(k x') sin(w t) at t = 0,
#   u = -a w sin(k x') cosh(k z') / sinh(k d),  w = a w cos(k x') sinh(k z') / sinh(k d),
# x', z' from the fluid's left and bottom edges (half a spacing beyond the
# outermost particles), k = pi / L, L the fluid's width, w^2 = g k tanh(k d),
# a = 0.02 m. The sloshing moves the fluid's centre of mass to and fro
# with the wave's period (every 0.02 s from the PART files): its extremes
# are half a period apart, and their mean spacing gives the period.
set -u
sphgen=$1 sphsolve=$2 input=$3
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
die() { echo "FAIL: $*"; exit 1; }
sed -e 's/^1.0,0.1                 end time.*/2.6,0.02/' "$input" > "$work/case.txt"
grep -q '^2.6,0.02$' "$work/case.txt" || die "the case's time line was not found"
(mkdir "$work/run" && cd "$work/run" && "$sphgen" -q "$work/case.txt") || die "sphgen"
run=$work/run
nb=$(sed -n 27p "$run/INDAT" | tr -d ' ') dx=$(sed -n 22p "$run/INDAT" | tr -d ' ')
# the fluid's extent, then the wave's velocity
read -r x0 x1 z0 z1 < <(awk -v nb="$nb" -v dx="$dx" 'NR > nb {
        if (n++ == 0) { a = b = $1; c = e = $2 }
        if ($1 < a) a = $1; if ($1 > b) b = $1; if ($2 < c) c = $2; if ($2 > e) e = $2 }
    END { printf "%.9f %.9f %.9f %.9f\n", a - dx / 2, b + dx / 2, c - dx / 2, e + dx / 2 }' "$run/IPART")
awk -v nb="$nb" -v x0="$x0" -v x1="$x1" -v z0="$z0" -v z1="$z1" 'BEGIN {
        pi = 4 * atan2(1, 1); L = x1 - x0; d = z1 - z0; k = pi / L; a = 0.02
        t = (exp(2 * k * d) - 1) / (exp(2 * k * d) + 1); w = sqrt(9.81 * k * t)
        sh = (exp(k * d) - exp(-k * d)) / 2
    }
    NR <= nb { print; next }
    {
        xp = $1 - x0; zp = $2 - z0
        ch = (exp(k * zp) + exp(-k * zp)) / 2; s = (exp(k * zp) - exp(-k * zp)) / 2
        u = -a * w * sin(k * xp) * ch / sh; v = a * w * cos(k * xp) * s / sh
        printf "%16.8E%16.8E%16.8E%16.8E%16.8E%16.8E%16.8E\n", $1, $2, u, v, $5, $6, $7
    }' "$run/IPART" | sed 's/E\([-+]\)/E\1/g' > "$run/IPART.new" && mv "$run/IPART.new" "$run/IPART"
"$sphsolve" -q "$run" || die "sphsolve exited with $?"
for f in "$run"/PART_[0-9]*; do
    k=$((10#${f##*_}))
    t=$(awk -v k="$k" 'NR == k + 1 { print $1 }' "$run/DT")
    awk -v nb="$nb" -v t="$t" 'NR > nb { s += $7 * $1; m += $7 } END { printf "%.6f %.9f\n", t, s / m }' "$f"
done > "$work/eta"
awk -v x0="$x0" -v x1="$x1" -v z0="$z0" -v z1="$z1" '
    { t[NR] = $1; e[NR] = $2 }
    END {
        n = NR
        # the extremes of the centre of mass, each refined by the parabola
        # through it and its neighbours (equal output intervals)
        for (i = 2; i < n; i++)
            if ((e[i] - e[i - 1]) * (e[i + 1] - e[i]) < 0) {
                den = e[i - 1] - 2 * e[i] + e[i + 1]
                c[++nc] = t[i] + (den != 0 ? 0.5 * (e[i - 1] - e[i + 1]) / den : 0) * (t[i + 1] - t[i - 1]) / 2
            }
        pi = 4 * atan2(1, 1); L = x1 - x0; d = z1 - z0; k = pi / L
        th = (exp(2 * k * d) - 1) / (exp(2 * k * d) + 1); T = 2 * pi / sqrt(9.81 * k * th)
        if (nc < 3) { printf "FAIL: the centre of mass had %d extremes\n", nc; exit 1 }
        Ts = 2 * (c[nc] - c[1]) / (nc - 1)
        printf "basin %.4f m, depth %.4f m: linear period %.4f s; SPH %.4f s from %d extremes of the centre of mass (%+.2f %%)\n", L, d, T, Ts, nc, 100 * (Ts - T) / T
        if (Ts > 1.03 * T || Ts < 0.97 * T) { print "FAIL: the period is more than 3 % off"; exit 1 }
        print "ok"
    }' "$work/eta"
