#!/usr/bin/env bash
# threads.sh SPHGEN SPHSOLVE CASEFILE TMAX THREADS...: one run per THREADS
# entry (its thread count), each to TMAX; every file the first run wrote
# (PART_nnnn, EPART, DT, ENERGY, RESTART, RESUME.bin, ...; not the log
# sph.out, with its wall-clock times) is byte-identical
# in every other run. "1 2": the thread count changes nothing; "2 2 2 ...":
# repeated parallel runs give the same files.
set -u
sphgen=$1 sphsolve=$2 input=$3 tmax=$4
shift 4
[ $# -ge 2 ] || { echo "usage: threads.sh SPHGEN SPHSOLVE CASEFILE TMAX THREADS THREADS..."; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/gen"
(cd "$work/gen" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
sed -i "31s/.*/$tmax/" "$work/gen/INDAT"
fail=0 k=0
for t in "$@"; do
    k=$((k + 1))
    cp -r "$work/gen" "$work/r$k"
    "$sphsolve" -q -t "$t" "$work/r$k" || { echo "FAIL: run $k ($t threads) exited $?"; exit 1; }
done
n=$(ls "$work/r1" | grep -c '^PART_')
[ "$n" -ge 3 ] || { echo "FAIL: only $n PART files"; fail=1; }
for ((j = 2; j <= k; j++)); do
    for f in "$work"/r1/*; do
        name=$(basename "$f")
        [ "$name" = sph.out ] && continue # the log: wall-clock times
        cmp -s "$f" "$work/r$j/$name" || { echo "FAIL: $name of run $j differs from run 1 (threads: $*)"; fail=1; }
    done
done
[ $fail -eq 0 ] && echo "ok: $k runs ($*) threads: all $(ls "$work/r1" | wc -l) files byte-identical ($n PART files)"
exit $fail
