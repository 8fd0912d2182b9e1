#!/usr/bin/env bash
# still_tank.sh SPHGEN SPHSOLVE CASEFILE DEPTH: a tank of still water stays
# still: after the run (to the case's tmax, 1 s) the fastest fluid particle
# of EPART moves at less than 2 % of sqrt(g DEPTH), no particle has left the
# domain, and the surface has not risen or fallen by more than 5 % of DEPTH.
set -u
sphgen=$1 sphsolve=$2 input=$3 depth=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
die() { echo "FAIL: $*"; exit 1; }
(cd "$work" && "$sphgen" -q "$input") || die "sphgen"
"$sphsolve" "$work" > "$work/out" 2>&1 || die "sphsolve exited with $?: $(tail -n 3 "$work/out")"
# the run's closing line counts the particles that left the domain
grep -q "; 0 particle(s) left the domain" "$work/out" ||
    die "particles left the tank: $(grep -o '[0-9]* particle(s) left the domain' "$work/out")"
nb=$(sed -n 27p "$work/INDAT" | tr -d ' ') np=$(sed -n 26p "$work/INDAT" | tr -d ' ')
[ "$(wc -l < "$work/EPART")" -eq "$np" ] || die "EPART has $(wc -l < "$work/EPART") rows, expected $np"
awk -v nb="$nb" -v H="$depth" 'NR > nb {
        s = sqrt($3 * $3 + $4 * $4); if (s > m) { m = s; mx = $1; mz = $2 }
        if ($2 > top) top = $2
    }
    END {
        lim = 0.02 * sqrt(9.81 * H)
        printf "fastest fluid particle at 1 s: %.4f m/s at (%.3f, %.3f) = %.2f %% of sqrt(g H) (limit 2 %%); surface at %.4f m (still water %.3f m)\n", m, mx, mz, 100 * m / sqrt(9.81 * H), top, H
        if (!(m < lim)) { print "FAIL: the tank does not stay still"; exit 1 }
        if (top > 1.05 * H || top < 0.95 * H) { print "FAIL: the surface moved by more than 5 %"; exit 1 }
        print "ok"
    }' "$work/EPART"
