#!/usr/bin/env bash
# periodic_channel.sh SPHGEN SPHSOLVE CASEFILE: an x-periodic channel
# (CASEFILE: tests/data/periodic_channel.txt, a frictionless floor, the water
# filling the whole period) started with a uniform velocity u0 = 1 m/s runs
# 1.2 s, farther than the period (1.025 m). Checks, on every PART file:
#  - mass is conserved: no particle left the domain (the run's own count),
#    every fluid particle lies within the period, none parked outside;
#  - the particles leave at the east end and enter at the west: between
#    consecutive outputs a particle's x drops by about the period, and over
#    the run nearly every particle does so once;
#  - the flow stays uniform: the mean u within 1 % of u0, and so is the
#    mean u of each quarter of the period; the spread of u below 1 % of
#    u0; the water column settles on the floor alike everywhere (each
#    quarter's mean w within 0.5 % of u0 of the whole's).
set -u
sphgen=$1 sphsolve=$2 input=$3
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
die() { echo "FAIL: $*"; exit 1; }
(mkdir "$work/run" && cd "$work/run" && "$sphgen" -q "$input") || die "sphgen"
run=$work/run
nb=$(sed -n 27p "$run/INDAT" | tr -d ' ')
awk -v nb="$nb" 'NR <= nb { print; next }
    { printf "%16.8E%16.8E%16.8E%16.8E%16.8E%16.8E%16.8E\n", $1, $2, 1.0, $4, $5, $6, $7 }' \
    "$run/IPART" > "$run/IPART.new" && mv "$run/IPART.new" "$run/IPART"
"$sphsolve" "$run" > "$work/log" 2>&1 || { tail -5 "$work/log"; die "sphsolve exited with $?"; }
grep -q ' 0 particle(s) left the domain' "$work/log" || { tail -3 "$work/log"; die "particles left the domain"; }
# the period, from the run's report: "period P m (x from A to B m)"
read -r x0 x1 < <(sed -n 's/.*periodic in x, period [^ ]* m (x from \([^ ]*\) to \([^ ]*\) m).*/\1 \2/p' "$work/log")
[ -n "${x1:-}" ] || die "the run did not report its period"
parts=("$run"/PART_[0-9]*)
[ ${#parts[@]} -ge 23 ] || die "expected 23 PART files, found ${#parts[@]}"
awk -v nb="$nb" -v x0="$x0" -v x1="$x1" -v nfiles=${#parts[@]} '
    FNR == 1 { f++ }
    FNR <= nb { next }
    {
        k = FNR - nb; n[f]++
        if ($1 < x0 || $1 > x1) { printf "FAIL: %s: particle %d at x = %s, outside [%s, %s]\n", FILENAME, k, $1, x0, x1; bad = 1 }
        if (f > 1 && prev[k] - $1 > 0.5 * (x1 - x0)) { cross++; if (!seen[k]++) once++ }
        if (f > 1 && $1 - prev[k] > 0.5 * (x1 - x0)) back++
        prev[k] = $1
        su[f] += $3; su2[f] += $3 * $3; sw[f] += $4
        q = int(4 * ($1 - x0) / (x1 - x0)); if (q > 3) q = 3
        qu[f, q] += $3; qw[f, q] += $4; qn[f, q]++
    }
    END {
        for (g = 1; g <= f; g++) {
            m = su[g] / n[g]; sd = su2[g] / n[g] - m * m; sd = sd > 0 ? sqrt(sd) : 0; mw = sw[g] / n[g]
            if (n[g] != n[1]) { printf "FAIL: file %d has %d fluid particles, the first %d\n", g, n[g], n[1]; bad = 1 }
            if (m < 0.99 || m > 1.01 || sd > 0.01) { printf "FAIL: file %d: mean u %.5f, spread %.5f m/s\n", g, m, sd; bad = 1 }
            for (q = 0; q < 4; q++) {
                mq = qn[g, q] ? qu[g, q] / qn[g, q] : 0; wq = qn[g, q] ? qw[g, q] / qn[g, q] : 1
                if (mq < 0.99 || mq > 1.01) { printf "FAIL: file %d: quarter %d of the period has mean u %.5f m/s\n", g, q, mq; bad = 1 }
                dw = wq - mw; if (dw < 0) dw = -dw; if (dw > w) w = dw
                if (dw > 0.005) { printf "FAIL: file %d: quarter %d of the period has mean w %.5f m/s, the whole %.5f\n", g, q, wq, mw; bad = 1 }
            }
            if (sd > msd) msd = sd
            dm = m - 1; if (dm < 0) dm = -dm; if (dm > mdm) mdm = dm
        }
        printf "%d files, %d fluid particles: %d seam crossings (%d particles, %.1f %%), %d backwards; mean u off by at most %.2e, spread of u %.2e, a quarter'"'"'s mean w off by %.2e m/s\n", f, n[1], cross, once, 100 * once / n[1], back, mdm, msd, w
        if (once < 0.9 * n[1]) { print "FAIL: fewer than 90 % of the particles crossed the seam"; bad = 1 }
        if (back) { print "FAIL: particles crossed the seam westward"; bad = 1 }
        if (bad) exit 1
        print "ok"
    }' "${parts[@]}"
