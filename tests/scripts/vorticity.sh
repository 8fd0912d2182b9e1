#!/usr/bin/env bash
# vorticity.sh SPHGEN SPHSOLVE CASEFILE: with "write vorticity" = 1 the run
# writes VORT_nnnn beside every PART_nnnn (and only then): np lines of
# (1e16.8), zeros for the nb boundary particles, the fluid's values finite
# and not all zero; with 0 it writes none, and the PART files are the same
# either way (the vorticity is a side product).
set -u
sphgen=$1 sphsolve=$2 input=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
die() { echo "FAIL: $*"; exit 1; }
(cd "$work" && mkdir gen && cd gen && "$sphgen" -q "$input") || die "sphgen"
sed -i "31s/.*/0.11/" "$work/gen/INDAT"
cp -r "$work/gen" "$work/off" && cp -r "$work/gen" "$work/on"
sed -i "44s/.*/           1/" "$work/on/INDAT"
"$sphsolve" -q "$work/off" || die "sphsolve (vorticity off) exited with $?"
"$sphsolve" -q "$work/on" || die "sphsolve (vorticity on) exited with $?"
np=$(sed -n 26p "$work/gen/INDAT" | tr -d ' ') nb=$(sed -n 27p "$work/gen/INDAT" | tr -d ' ')
ls "$work/off" | grep -q '^VORT_' && die "VORT files written with vorticity off"
nparts=$(ls "$work/on" | grep -c '^PART_[0-9]*$')
nvort=$(ls "$work/on" | grep -c '^VORT_[0-9]*$')
[ "$nparts" -ge 2 ] && [ "$nvort" -eq "$nparts" ] || die "$nparts PART files, $nvort VORT files"
for f in "$work/on"/PART_[0-9]*; do
    b=$(basename "$f")
    cmp -s "$f" "$work/off/$b" || die "$b differs with vorticity on"
    v="$work/on/VORT_${b#PART_}"
    awk -v np="$np" -v nb="$nb" -v name="$(basename "$v")" '
        length($0) != 16 || $0 !~ /^ *-?0\.[0-9]+E[-+][0-9][0-9]$/ { printf "FAIL: %s:%d: not (1e16.8): \"%s\"\n", name, NR, $0; exit 1 }
        NR <= nb && $1 + 0 != 0 { printf "FAIL: %s:%d: boundary particle with vorticity %s\n", name, NR, $1; exit 1 }
        NR > nb { s += ($1 < 0 ? -$1 : $1) }
        END {
            if (NR != np) { printf "FAIL: %s: %d lines, expected np = %d\n", name, NR, np; exit 1 }
            if (!(s > 0)) { printf "FAIL: %s: the fluid has no vorticity\n", name; exit 1 }
            printf "ok: %s: %d lines, mean |vorticity| of the fluid %.4g 1/s\n", name, NR, s / (np - nb)
        }' "$v" || exit 1
done
