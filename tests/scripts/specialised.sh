#!/usr/bin/env bash
# specialised.sh SPHGEN GENERIC SPECIALISED CASE1 CASE2 TMAX
# A solver specialised to CASE1's sph_options.h gives the same files as the
# generic one, and refuses CASE2 (other options), naming option and values.
set -u
sphgen=$1 generic=$2 special=$3 case1=$4 case2=$5 tmax=$6
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/g" "$work/s" "$work/c2"
(cd "$work/g" && "$sphgen" -q "$case1") && (cd "$work/c2" && "$sphgen" -q "$case2") || { echo "FAIL: sphgen"; exit 1; }
sed -i "31s/.*/$tmax/" "$work/g/INDAT"
cp "$work"/g/* "$work/s/"
"$generic" -q "$work/g" || { echo "FAIL: generic run"; exit 1; }
"$special" -q "$work/s" || { echo "FAIL: specialised run"; exit 1; }
fail=0 n=0
for f in "$work"/g/PART_* "$work/g/EPART" "$work/g/DT" "$work/g/ENERGY"; do
    n=$((n + 1))
    cmp -s "$f" "$work/s/$(basename "$f")" || { echo "FAIL: $(basename "$f") differs"; fail=1; }
done
"$special" -q "$work/c2" 2> "$work/err"
rc=$?
echo "specialised solver on Case2: $(cat "$work/err")"
[ $rc -eq 2 ] || { echo "FAIL: exit status $rc on Case2, want 2"; fail=1; }
grep -qE "INDAT:[0-9]+: [A-Za-z_]+: this solver was specialised for [0-9]+ \(SPH_[A-Z_]+ in its sph_options.h\), the case has '[0-9]+'" "$work/err" || { echo "FAIL: message"; fail=1; }
"$special" --version | grep -q "specialised at compile time" || { echo "FAIL: --version"; fail=1; }
[ $fail -eq 0 ] && echo "ok: $n files identical between the generic and the specialised solver"
exit $fail
