#!/usr/bin/env bash
# compare_strict.sh SPHCOMPARE REF_DIR: sphcompare cannot be fooled by a run
# that lacks what the reference has, and its thresholds do fail. Each check
# damages a copy of the legacy run REF_DIR and compares it with the original.
set -u
sphcompare=$1 ref=$2
[ -d "$ref" ] || { echo "SKIP: $ref not found (set SPH_LEGACY_DIR)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/expect.sh"
fresh() { rm -rf "$work/run" && cp -r "$ref" "$work/run"; }
says() { # says TEXT: the last sphcompare output contains TEXT
    grep -qF -- "$1" "$work/out" || { echo "FAIL: expected '$1' in:"; tail -n 5 "$work/out"; fail=1; }
}

# the reference against an untouched copy: every mode agrees
fresh
expect 0 "$sphcompare" -q "$ref" "$work/run"
expect 0 "$sphcompare" --bits "$ref" "$work/run"
says "46 files byte-identical"

# a PART file the reference has is missing
fresh
rm "$work/run/PART_0010"
expect 1 "$sphcompare" -q "$ref" "$work/run"
says "MISSING: $work/run/PART_0010: the reference has it (t = 0.2"
expect 1 "$sphcompare" --bits "$ref" "$work/run"
says "MISSING: $work/run/PART_0010"
# ... but outside the window it is not needed; inside it is
expect 0 "$sphcompare" -q --until 0.19 "$ref" "$work/run"
expect 1 "$sphcompare" -q --until 0.21 "$ref" "$work/run"
expect 0 "$sphcompare" --bits --until 0.19 "$ref" "$work/run"
expect 1 "$sphcompare" --bits --until 0.21 "$ref" "$work/run"

# a run that wrote only PART_0001 (the old sphcompare passed it)
fresh
find "$work/run" -name 'PART_*' ! -name PART_0001 -delete
expect 1 "$sphcompare" -q "$ref" "$work/run"
says "MISSING: $work/run/PART_0149"

# ENERGY cut short: the reference's rows must all be there
fresh
head -n 100 "$ref/ENERGY" > "$work/run/ENERGY"
expect 1 "$sphcompare" -q "$ref" "$work/run"
says "MISSING: $work/run/ENERGY rows 101 to 149"
expect 1 "$sphcompare" --bits "$ref" "$work/run"
says "ENERGY: first difference at line 101"
expect 1 "$sphcompare" --bits --until 2.5 "$ref" "$work/run"
says "MISSING: $work/run/ENERGY: fewer than the reference's"
# the rows that remain cover the window up to their last time
expect 0 "$sphcompare" -q --until 1.9 "$ref" "$work/run"

# DT cut short, DT missing in the run, DT missing in the reference
fresh
head -n 50 "$ref/DT" > "$work/run/DT"
expect 1 "$sphcompare" -q "$ref" "$work/run"
says "MISSING: $work/run/DT rows 50 to 150"
rm "$work/run/DT"
expect 1 "$sphcompare" -q "$ref" "$work/run"
says "MISSING: $work/run/DT: the output times"
expect 1 "$sphcompare" --bits "$ref" "$work/run"
says "MISSING: $work/run/DT"
fresh
rm "$work/run/ENERGY"
expect 1 "$sphcompare" -q "$ref" "$work/run"
says "MISSING: $work/run/ENERGY"
fresh
rm "$work/run/DT"
# (the damaged copy as the reference: its PART files have no times)
expect 1 "$sphcompare" -q "$work/run" "$ref"
says "MISSING: $work/run/DT: the output times"
says "FAIL: $work/run/PART_0001: its time is unknown"
# a time that is not a number
fresh
sed -i '5s/^ *[^ ]*/        NaN     /' "$work/run/DT"
expect 1 "$sphcompare" -q "$work/run" "$ref"
says "FAIL: $work/run/DT row 4: the time is not a finite number"

# --max-dev: one fluid particle moved by 0.02 dx in PART_0005
fresh
dx=$(sed -n 22p "$ref/INDAT")
awk -v n=2000 -v d="$dx" 'NR == n { x = substr($0, 1, 16) + 0.02 * d; printf "%16.8E%s\n", x, substr($0, 17); next } { print }' \
    "$ref/PART_0005" > "$work/run/PART_0005"
expect 1 "$sphcompare" -q --max-dev 0.01 "$ref" "$work/run"
says "EXCEEDED: max deviation / dx at PART_0005"
expect 0 "$sphcompare" -q --max-dev 0.03 "$ref" "$work/run"
# a threshold limited to earlier outputs does not see it
expect 0 "$sphcompare" -q --max-dev 0.01:0.09 "$ref" "$work/run"
expect 1 "$sphcompare" -q --max-dev 0.01:0.11 "$ref" "$work/run"

# --energy: the kinetic energy of row 50 raised by 0.01 E0
fresh
awk 'NR == 1 { e0 = substr($0, 17, 16) + substr($0, 33, 16) }
     NR == 50 { printf "%s%16.8E%s\n", substr($0, 1, 16), substr($0, 17, 16) + 0.01 * e0, substr($0, 33); next }
     { print }' "$ref/ENERGY" > "$work/run/ENERGY"
expect 1 "$sphcompare" -q --energy 0.005 "$ref" "$work/run"
says "EXCEEDED: energy difference / E0 at ENERGY row 50"
expect 0 "$sphcompare" -q --energy 0.02 "$ref" "$work/run"

[ $fail -eq 0 ] && echo "ok: missing files and rows, NaN times, and exceeded thresholds all fail"
exit $fail
