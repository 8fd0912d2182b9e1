#!/usr/bin/env bash
# wedge.sh SPHGEN SPHSOLVE CASEFILE TMAX: the sliding wedge follows its motion
# table. For every PART file to TMAX (its time from the DT row), each wedge
# particle (nbf+1..nb) sits at x = x0 - X, z = z0 - X s, with X the
# table's travel interpolated at t (cm to m; at most two steps earlier), x0,
# z0 its IPART position (to the 8 digits of the PART format) and s
# the bed slope of Tsunami_Landslide.txt; its velocity points down the slope
# (w = s u, u < 0 once it moves). sphgen copies the table beside its outputs;
# without it sphsolve refuses the case (exit 2, naming the file).
set -u
sphgen=$1 sphsolve=$2 input=$3 tmax=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
die() { echo "FAIL: $*"; exit 1; }
(cd "$work" && mkdir run && cd run && "$sphgen" -q "$input") || die "sphgen"
[ -s "$work/run/Benchmark_4_run30.txt" ] || die "sphgen did not copy the wedge's motion table"
sed -i "31s/.*/$tmax/" "$work/run/INDAT"
# without its table the run is refused before it writes anything
cp -r "$work/run" "$work/notable" && rm "$work/notable/Benchmark_4_run30.txt"
"$sphsolve" -q "$work/notable" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] || die "a wedge without its table: exit $rc, want 2"
grep -qE "Tsunami_Landslide.txt:1: a sliding wedge needs its motion table Benchmark_4_run30.txt beside it.*Benchmark_4_run30.txt: cannot open" "$work/err" ||
    die "a wedge without its table: $(cat "$work/err")"
ls "$work/notable" | grep -q '^PART_' && die "a wedge without its table: PART files written"
echo "ok: without its table: $(cat "$work/err")"
"$sphsolve" -q "$work/run" || die "sphsolve exited with $?"
n=$(ls "$work/run" | grep -c '^PART_[0-9]*$')
[ "$n" -ge 3 ] || die "expected at least 3 PART files, got $n"
for f in "$work/run"/PART_[0-9]*; do
    k=$((10#${f##*_}))
    awk -v k="$k" -v name="$(basename "$f")" '
        FILENAME ~ /INDAT$/ { if (FNR == 27) nb = $1 + 0; if (FNR == 28) nbf = $1 + 0; next }
        FILENAME ~ /Tsunami_Landslide.txt$/ { if (FNR == 2) s = $1 + 0; next }
        FILENAME ~ /Benchmark_4_run30.txt$/ { if (FNR > 1) { nt++; tt[nt] = $1 + 0; xx[nt] = 0.01 * $2 } next }
        FILENAME ~ /DT$/ { if (FNR == k + 1) t = $1 + 0; next }
        FILENAME ~ /IPART$/ { if (FNR > nbf && FNR <= nb) { x0[FNR] = $1; z0[FNR] = $2 } next }
        function travel(t,   r) {
            for (r = 2; r <= nt; r++)
                if (t > tt[r - 1] && t <= tt[r]) return xx[r - 1] + (t - tt[r - 1]) / (tt[r] - tt[r - 1]) * (xx[r] - xx[r - 1])
            return t <= tt[1] ? xx[1] : xx[nt]
        }
        FNR > nbf && FNR <= nb {
            # the wedge moves at the end of each step with the time before
            # the step: between the table at t - 2e-4 s (two steps) and at t
            X = travel(t); Xlo = travel(t - 2e-4)
            got = x0[FNR] - $1
            if (got < Xlo - 2e-7 || got > X + 2e-7) { printf "FAIL: %s (t = %g): particle %d travelled %.9f m, expected %.9f to %.9f\n", name, t, FNR, got, Xlo, X; bad++ }
            dz = $2 - (z0[FNR] - got * s)
            if (dz > 2e-7 || dz < -2e-7) { printf "FAIL: %s: particle %d at z = %.9f, %.3g off the slope\n", name, FNR, $2, dz; bad++ }
            if (X > 0 && !($3 < 0 && ($4 - s * $3 < 1e-6 * -$3 && s * $3 - $4 < 1e-6 * -$3))) { printf "FAIL: %s: particle %d velocity (%g, %g) not down the slope %g\n", name, FNR, $3, $4, s; bad++ }
            seen++
        }
        END {
            if (!seen) { print "FAIL: " name ": no wedge particles"; exit 1 }
            if (bad) exit 1
            printf "ok: %s (t = %.4f s, travel %.5f m): %d wedge particles on the table\n", name, t, X, seen
        }' "$work/run/INDAT" "$work/run/Tsunami_Landslide.txt" "$work/run/Benchmark_4_run30.txt" \
        "$work/run/DT" "$work/run/IPART" "$f" || exit 1
done
