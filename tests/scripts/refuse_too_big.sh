#!/usr/bin/env bash
# refuse_too_big.sh SPHGEN SPHSOLVE CASEFILE: a case too big for this
# machine is refused at once (exit 2, the numbers in the message) and writes
# nothing: sphgen before it generates (Case1 with dx = 1e-5 would make
# 3.8e10 particles), sphsolve before it allocates (np, the cell grid, the
# memory budget) and before it runs (the outputs against the free disk).
set -u
sphgen=$1 sphsolve=$2 input=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/expect.sh"
says() { grep -qE -- "$1" "$work/err" || { echo "FAIL: expected /$1/ in: $(cat "$work/err")"; fail=1; }; }
line=$(grep -n 'particle spacing' "$input" | cut -d: -f1)
spacing() { sed "${line}s/^[^ ]*/$1/" "$input" > "$work/case.txt"; }

# sphgen
spacing 1e-5,1e-5
expect 2 timeout 20 "$sphgen" "$work/case.txt" -o "$work/gen_out"
says "case.txt:$line: spacing dx = 1e-05, dz = 1e-05: the case would have about 3\.8[0-9]e\+10 particles, more than the 2147483647 the legacy files \(np\) can count$"
[ -e "$work/gen_out" ] && { echo "FAIL: sphgen wrote $work/out"; fail=1; }
spacing 5e-4,5e-4
SPH_MEMORY_LIMIT=1G expect 2 timeout 20 "$sphgen" "$work/case.txt" -o "$work/gen_out"
says "case.txt:$line: spacing dx = 0\.0005, dz = 0\.0005: the case would have about 1\.5[0-9]e\+07 particles; generating them needs about 2\.[0-9]+ GB of memory, 1 GB are available$"
[ -e "$work/gen_out" ] && { echo "FAIL: sphgen wrote $work/out"; fail=1; }

# sphsolve: INDAT edited; nothing may be written
(mkdir "$work/gen" && cd "$work/gen" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
solve() { # solve LINE VALUE [ENV...]: sphsolve on the case with INDAT line LINE set
    rm -rf "$work/run" && cp -r "$work/gen" "$work/run"
    sed -i "$1s/.*/$2/" "$work/run/INDAT"
    shift 2
    expect 2 env "$@" timeout 20 "$sphsolve" "$work/run"
    [ -e "$work/run/DT" ] && { echo "FAIL: sphsolve wrote DT"; fail=1; }
}
solve 26 "  2000000000"
says "run/INDAT:26: np = 2000000000 particles need about [0-9.]+ GB of memory \([0-9]+ bytes each\), [0-9.]+ [kMGT]?B are available$"
solve 25 "1e-9"
says "run/INDAT:25: h = 1e-09 over a 4 x 4 m domain makes a grid of about 4e\+18 cells of side 2h, more than its 1073741823-cell limit$"
solve 31 "3.0" SPH_MEMORY_LIMIT=1M
says "run/INDAT:26: np = 5123 particles need about [0-9.]+ MB of memory \([0-9]+ bytes each\), 1 MB are available$"
solve 32 "1e-7"
says "run: the run would write about [0-9.]+ (TB|PB) \(30000000 outputs of 579 kB each, to t = 3 s\) and [0-9.]+ [kMGT]?B are free there"
[ $fail -eq 0 ] && echo "ok: too-big cases refused before they allocate, with the numbers"
exit $fail
