#!/usr/bin/env bash
# replay_h5.sh MAKE_H5_REGRESSIONS FUZZ_REPLAY [DIR...]: writes the malformed
# PART.h5 files of make_h5_regressions.c and reads them, and the files of
# each DIR, through the fuzzing harness's HDF5 reader (fuzz_replay h5).
set -u
make=$1 replay=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$make" "$work" || { echo "FAIL: make_h5_regressions"; exit 1; }
n=$(ls "$work" | wc -l)
[ "$n" -ge 2 ] || { echo "FAIL: only $n regression files made"; exit 1; }
dirs=()
for d in "$@"; do [ -d "$d" ] && dirs+=("$d"); done
"$replay" h5 "$work" "${dirs[@]}"
