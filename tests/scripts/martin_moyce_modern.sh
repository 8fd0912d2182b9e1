#!/usr/bin/env bash
# martin_moyce_modern.sh SPHGEN SPHSOLVE CHECKER CASE_YAML CSV FRONT_TOL COLUMN_TOL
# cases/Case1/Case1_modern.yaml against Martin & Moyce (issue 15): the case
# to t = 0.8 s (past the last compared point, tau = 2.21 at t = 0.71 s),
# then check_martin_moyce with the tolerances (fractions).
set -u
sphgen=$1 sphsolve=$2 checker=$3 yaml=$4 csv=$5 tol_front=$6 tol_column=$7
[ -f "$csv" ] || { echo "SKIP: $csv not found (../shared/validation beside ../shared/legacy)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep -qE '^  end: 3.0 ' "$yaml" || { echo "FAIL: $yaml: no 'end: 3.0' line to shorten"; exit 1; }
sed 's/^  end: 3.0 /  end: 0.8 /' "$yaml" > "$work/case.yaml"
mkdir "$work/run"
"$sphgen" -q -o "$work/run" "$work/case.yaml" || { echo "FAIL: sphgen exited with $?"; exit 1; }
[ -f "$work/run/PHYSICS" ] || { echo "FAIL: the case wrote no PHYSICS"; exit 1; }
"$sphsolve" -q -t 2 "$work/run" || { echo "FAIL: sphsolve exited with $?"; exit 1; }
"$checker" "$work/run" "$csv" "$tol_front" "$tol_column"
