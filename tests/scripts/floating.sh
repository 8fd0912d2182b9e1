#!/usr/bin/env bash
# floating.sh SPHGEN SPHSOLVE CASE.yaml archimedes|tilt: a box of density
# ratio s, W wide and H high (the case's only body), let go in a still tank
# and run to the case's end (3 s); over the last 1.5 s (30 outputs):
#  archimedes: the box's mean height above the still water equals the one
#    Archimedes' principle gives for the body as SPH particles stand for
#    it: each particle holds the volume of its spacing dx, so the outline
#    particles bound a hull dx/2 wider on each side, which floats at the
#    draught d = s W H / (W + dx) below the water; the outline's centre
#    then lies H/2 + dx/2 - d above the surface. Within 2 % of H.
#    The surface: the top fluid particle of each dx column away from the
#    box (x < 0.25 m or x > 0.95 m), plus dx/2, averaged.
#  tilt: the box let go turned by 5 degrees (anticlockwise) in the same
#    water (stable: its metacentre lies above its centre of gravity) rights
#    itself: its tilt (PART.h5's body_angle: clockwise turn since the
#    start) never exceeds 1.5 times the initial one and averages below a
#    third of it over the last 1.5 s.
set -u
sphgen=$1 sphsolve=$2 input=$3 mode=$4
for t in h5dump awk; do
    command -v $t > /dev/null || { echo "FAIL: $t is needed (hdf5-tools)"; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case=$work/case.yaml
if [ "$mode" = tilt ]; then
    sed 's/^\(    angle:\) 0.0$/\1 5.0/' "$input" > "$case"
    grep -q '^    angle: 5.0$' "$case" || { echo "FAIL: no body angle to set in $input"; exit 1; }
else
    cp "$input" "$case"
fi
"$sphgen" -q -o "$work/run" "$case" || { echo "FAIL: sphgen"; exit 1; }
"$sphsolve" -q --output legacy,hdf5 "$work/run" || { echo "FAIL: sphsolve exited $?"; exit 1; }
fb=$work/run/Floating_Bodies.txt
# the body's particles (1-based lines of IPART) and its data
first=$(($(sed -n 2p "$fb") + 1)) last=$(awk 'END {print $1}' "$fb")
read -r W H <<< "$(sed -n 6p "$fb")"
s=$(sed -n 8p "$fb" | awk '{print $1}')
dx=$(awk '/^  dx:/ {print $2}' "$case")
[ -n "$dx" ] || { echo "FAIL: no dx in $input"; exit 1; }
nout=$(ls "$work/run" | grep -c '^PART_')
[ "$nout" -ge 55 ] || { echo "FAIL: only $nout PART files (the case runs to 3 s)"; exit 1; }
if [ "$mode" = archimedes ]; then
    for f in $(ls "$work/run"/PART_* | tail -30); do
        awk -v a="$first" -v b="$last" -v dx="$dx" '
            NR >= a && NR <= b {zb += $2; nb++}
            NR > b && ($1 < 0.25 || $1 > 0.95) {c = int($1 / dx); if (!(c in m) || $2 > m[c]) m[c] = $2}
            END {for (c in m) {t += m[c]; n++}; printf "%.6f\n", zb / nb - (t / n + dx / 2)}' "$f"
    done | awk -v W="$W" -v H="$H" -v s="$s" -v dx="$dx" '
        {sum += $1; n++}
        END {
            d = s * W * H / (W + dx); want = H / 2 + dx / 2 - d; got = sum / n
            err = (got - want) / H
            printf "box %g x %g m, s = %g, dx = %g: centre %.5f m above the water (Archimedes, hull W + dx: %.5f m; nominal: %.5f m): off by %.2f %% of H\n", W, H, s, dx, got, want, H / 2 - s * H, 100 * err
            if (err > 0.02 || err < -0.02) {print "FAIL: more than 2 % of H"; exit 1}
            print "ok"
        }'
    exit $?
fi
tilt0=$(awk 'BEGIN {printf "%.9f", 5 * atan2(0, -1) / 180}')
for ((k = 1; k <= nout; k++)); do
    h5dump -d "/snapshot_$(printf %04d $k)/body_angle" "$work/run/PART.h5" | awk '/^ *\(0\): [-0-9.]/ {print $2}'
done | awk -v t0="$tilt0" -v n="$nout" '
    {tilt = t0 - $1; a = tilt < 0 ? -tilt : tilt; if (a > max) max = a; if (NR > n - 30) {sum += tilt; k++}}
    END {
        if (NR != n) {print "FAIL: " NR " body angles read for " n " outputs"; exit 1}
        printf "tilt %.4f rad at the start: largest %.4f rad, mean over the last 1.5 s %.4f rad\n", t0, max, sum / k
        m = sum / k; if (m < 0) m = -m
        if (max > 1.5 * t0) {print "FAIL: the tilt grew past 1.5 times the initial one"; exit 1}
        if (m > t0 / 3) {print "FAIL: the box did not right itself"; exit 1}
        print "ok"
    }'
