#!/usr/bin/env bash
# agreement.sh SPHGEN SPHSOLVE SPHCOMPARE CASEFILE REF_DIR TMAX [sphcompare thresholds...]
# Generates CASEFILE with our sphgen, runs sphsolve to TMAX (INDAT line 31
# edited, as the legacy trace runs were made) and compares with the legacy
# run in REF_DIR.
set -u
sphgen=$1 sphsolve=$2 sphcompare=$3 input=$4 ref=$5 tmax=$6
shift 6
[ -d "$ref" ] || { echo "SKIP: $ref not found (set SPH_LEGACY_DIR)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
sed -i "31s/.*/$tmax/" "$work/INDAT"
"$sphsolve" -q "$work" || { echo "FAIL: sphsolve exited with $?"; exit 1; }
"$sphcompare" --until "$tmax" "$ref" "$work" "$@"
