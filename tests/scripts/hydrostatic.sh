#!/usr/bin/env bash
# hydrostatic.sh SPHGEN SPHSOLVE CHECKER CASEFILE H [TOL [CHECKER OPTIONS]]:
# a still tank (2D or 3D) stays at rest, its bottom pressure rho0 g (H - z)
# within TOL (check_hydrostatic.c; its options, --vmax and --gap, follow).
set -u
sphgen=$1 sphsolve=$2 checker=$3 input=$4 H=$5 tol=${6:-0.05}
shift $(($# < 6 ? $# : 6))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
"$sphsolve" -q "$work" || { echo "FAIL: sphsolve exited with $?"; exit 1; }
"$checker" "$work" "$H" "$tol" "$@"
