#!/usr/bin/env bash
# builds.sh SPHGEN SOLVER_REF SOLVER SPHCOMPARE CASEFILE TMAX [sphcompare thresholds...]
# One case, two solvers: the run of SOLVER against that of SOLVER_REF (the
# legacy-exact build, where that build is the one checked against the
# legacy Fortran), both to TMAX (INDAT line 31), within the thresholds.
set -u
sphgen=$1 ref_solver=$2 solver=$3 sphcompare=$4 input=$5 tmax=$6
shift 6
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$sphgen" -q -o "$work/gen" "$input" || { echo "FAIL: sphgen"; exit 1; }
sed -i "31s/.*/$tmax/" "$work/gen/INDAT"
cp -r "$work/gen" "$work/ref"
cp -r "$work/gen" "$work/run"
"$ref_solver" -q "$work/ref" || { echo "FAIL: $ref_solver exited $?"; exit 1; }
"$solver" -q "$work/run" || { echo "FAIL: $solver exited $?"; exit 1; }
"$sphcompare" "$work/ref" "$work/run" "$@"
