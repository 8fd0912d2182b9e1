#!/usr/bin/env bash
# gen_compare.sh SPHGEN CASEFILE EXPECTED_DIR
# Runs sphgen on CASEFILE in a fresh directory and requires every file the
# legacy generator wrote into EXPECTED_DIR to be byte-identical (the legacy
# makefile, precision_kind.2D and logs excepted: sph_options.h replaces them).
set -u
sphgen=$1 input=$2 expected=$3
[ -d "$expected" ] || { echo "SKIP: $expected not found (set SPH_LEGACY_DIR)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! (cd "$work" && "$sphgen" -q "$input" > "$work/.stdout" 2> "$work/.stderr"); then
    echo "FAIL: sphgen exited with $? on $input"
    cat "$work/.stderr"
    exit 1
fi
fail=0 compared=0
for ref in "$expected"/*; do
    name=$(basename "$ref")
    case $name in SPHYSICS.mak | precision_kind.2D | stdout.txt | *.out) continue ;; esac
    compared=$((compared + 1))
    if [ ! -f "$work/$name" ]; then
        echo "FAIL: sphgen did not write $name"
        fail=1
    elif ! cmp -s "$work/$name" "$ref"; then
        echo "FAIL: $name differs from $ref; first differing lines (< ours, > legacy):"
        diff "$work/$name" "$ref" | head -n 12
        fail=1
    fi
done
[ -f "$work/sph_options.h" ] || { echo "FAIL: sph_options.h was not written"; fail=1; }
[ $compared -gt 0 ] || { echo "FAIL: nothing to compare in $expected"; fail=1; }
[ $fail -eq 0 ] && echo "ok: $compared files byte-identical to $expected"
exit $fail
