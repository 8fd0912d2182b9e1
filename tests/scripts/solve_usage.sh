#!/usr/bin/env bash
# solve_usage.sh SPHSOLVE SPHCOMPARE: command-line handling of the solver tools.
set -u
sphsolve=$1 sphcompare=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/expect.sh"
expect 0 "$sphsolve" --help
grep -q "usage: sphsolve" "$work/out" || { echo "FAIL: sphsolve --help"; fail=1; }
expect 0 "$sphsolve" --version
grep -q "sphsolve (sphysics-c)" "$work/out" || { echo "FAIL: sphsolve --version"; fail=1; }
expect 2 "$sphsolve" --bogus
expect 2 "$sphsolve" "$work" "$work"
expect 2 "$sphsolve" "$work/none"
grep -q "INDAT: cannot open" "$work/err" || { echo "FAIL: missing case directory message"; fail=1; }
expect 0 "$sphcompare" --help
expect 2 "$sphcompare" "$work"
expect 2 "$sphcompare" --max-dev x "$work" "$work"
expect 2 "$sphcompare" "$work" "$work"
# --bits: identical files, then one changed character found by line and column
mkdir "$work/a" "$work/b"
printf '  0.10000000E+01  0.20000000E+01\n  0.30000000E+01  0.40000000E+01\n' > "$work/a/PART_0001"
cp "$work/a/PART_0001" "$work/b/PART_0001"
cp "$work/a/PART_0001" "$work/a/DT"
cp "$work/a/PART_0001" "$work/b/DT"
expect 0 "$sphcompare" --bits "$work/a" "$work/b"
grep -q "2 files byte-identical" "$work/out" || { echo "FAIL: --bits on identical runs: $(cat "$work/out")"; fail=1; }
sed -i '2s/0.40000000E+01/0.40000001E+01/' "$work/b/DT"
expect 1 "$sphcompare" --bits "$work/a" "$work/b"
grep -q "DT: first difference at line 2, column 28" "$work/out" || { echo "FAIL: --bits location: $(cat "$work/out")"; fail=1; }
[ $fail -eq 0 ] && echo ok
exit $fail
