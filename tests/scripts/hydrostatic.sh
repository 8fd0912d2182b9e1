#!/usr/bin/env bash
# hydrostatic.sh SPHGEN SPHSOLVE CHECKER CASEFILE H: a still tank stays at rest.
set -u
sphgen=$1 sphsolve=$2 checker=$3 input=$4 H=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
"$sphsolve" -q "$work" || { echo "FAIL: sphsolve exited with $?"; exit 1; }
"$checker" "$work" "$H"
