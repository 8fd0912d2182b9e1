#!/usr/bin/env bash
# threads.sh SPHGEN SPHSOLVE CASEFILE TMAX: the PART, DT and ENERGY files of a
# 1-thread and a 2-thread run are byte-identical.
set -u
sphgen=$1 sphsolve=$2 input=$3 tmax=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/t1" "$work/t2"
(cd "$work/t1" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
sed -i "31s/.*/$tmax/" "$work/t1/INDAT"
cp "$work"/t1/* "$work/t2/"
"$sphsolve" -q -t 1 "$work/t1" || { echo "FAIL: 1-thread run"; exit 1; }
"$sphsolve" -q -t 2 "$work/t2" || { echo "FAIL: 2-thread run"; exit 1; }
fail=0 n=0
for f in "$work"/t1/PART_* "$work/t1/EPART" "$work/t1/DT" "$work/t1/ENERGY" "$work/t1/RESTART"; do
    name=$(basename "$f")
    n=$((n + 1))
    cmp -s "$f" "$work/t2/$name" || { echo "FAIL: $name differs between 1 and 2 threads"; fail=1; }
done
[ $n -gt 5 ] || { echo "FAIL: only $n files"; fail=1; }
[ $fail -eq 0 ] && echo "ok: $n files byte-identical between 1 and 2 threads"
exit $fail
