#!/usr/bin/env bash
# legacy_exact.sh SPHGEN SPHSOLVE_LEGACY CASEFILE REF_DIR MODE
# The legacy-exact solver reproduces the Fortran's files byte for byte.
#   window T     run to t = T; the PART files, DT rows and ENERGY rows that
#                REF_DIR has up to t = T must be in the run, identical (the
#                counts come from the reference)
#   whole [T]    the whole run (INDAT as generated, or to t = T when the
#                reference ran a Case file with that tmax): every output file
#                REF_DIR has (PART_nnnn, DT, ENERGY, EPART, RESTART and, where
#                it has them, Floating_Bodies.RESTART, MovingBodyHistory.out)
#                identical
#   trace        the per-step trace (INDAT tmax 0.0204, out 1e-5, trec_ini -1e-5):
#                every PART file REF_DIR keeps, and the whole DT and ENERGY
#   traceopt     the same states through --trace, with the INDAT unchanged
set -u
sphgen=$1 solve=$2 input=$3 ref=$4 mode=$5
shift 5
[ -d "$ref" ] || { echo "SKIP: $ref not found (set SPH_LEGACY_DIR)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
set_line() { awk -v n="$1" -v t="$2" 'NR == n { print t; next } { print }' "$work/INDAT" > "$work/.x" && mv "$work/.x" "$work/INDAT"; }
fail=0 same=0
same_file() { # same_file NAME [LINES]: the whole file, or its first LINES lines
    local a="$ref/$1" b="$work/$1"
    if [ -n "${2:-}" ]; then
        head -n "$2" "$ref/$1" > "$work/.ref" && head -n "$2" "$work/$1" > "$work/.run"
        a="$work/.ref" b="$work/.run"
    fi
    if ! cmp -s "$a" "$b"; then
        echo "FAIL: $1${2:+ (first $2 lines)} differs from the legacy; first differing lines (< legacy, > ours):"
        diff "$a" "$b" | head -n 6
        fail=1
    else
        same=$((same + 1))
    fi
}
# rows_upto FILE T HEADER: the leading rows of FILE (after HEADER lines) whose
# time (first field) is <= T
rows_upto() { awk -v t="$2" -v h="$3" 'NR > h { if ($1 + 0 > t + 0) exit; n++ } END { print n + 0 }' "$1"; }
case $mode in
window)
    tmax=$1
    set_line 31 "$tmax"
    "$solve" -q "$work" || { echo "FAIL: sphsolve exited with $?"; exit 1; }
    ndt=$(rows_upto "$ref/DT" "$tmax" 1) nen=$(rows_upto "$ref/ENERGY" "$tmax" 0)
    [ "$ndt" -gt 0 ] && [ "$nen" -gt 0 ] || { echo "FAIL: $ref has no DT or ENERGY rows to t = $tmax"; exit 1; }
    # the k-th DT row is PART_k's
    for ((k = 1; k <= ndt; k++)); do
        f=$(printf 'PART_%04d' $k)
        [ -f "$ref/$f" ] && same_file "$f"
    done
    same_file DT $((ndt + 1))
    same_file ENERGY "$nen"
    ;;
whole)
    [ -n "${1:-}" ] && set_line 31 "$1"
    "$solve" -q "$work" || { echo "FAIL: sphsolve exited with $?"; exit 1; }
    n=0
    for f in "$ref"/PART_* "$ref"/DETPART_* "$ref"/DT "$ref"/ENERGY "$ref"/EPART "$ref"/RESTART \
        "$ref"/Floating_Bodies.RESTART "$ref"/MovingBodyHistory.out; do
        [ -f "$f" ] || continue
        same_file "$(basename "$f")"
        n=$((n + 1))
    done
    [ $n -ge 4 ] || { echo "FAIL: $ref holds only $n output files"; exit 1; }
    ;;
trace | traceopt)
    set_line 31 "0.0204"
    if [ "$mode" = trace ]; then
        set_line 32 "1.0e-5"
        set_line 33 "-1.0e-5"
        "$solve" -q "$work" || { echo "FAIL: sphsolve exited with $?"; exit 1; }
    else
        "$solve" -q --trace "$work" || { echo "FAIL: sphsolve exited with $?"; exit 1; }
    fi
    for f in "$ref"/PART_*; do same_file "$(basename "$f")"; done
    same_file DT
    [ "$mode" = trace ] && same_file ENERGY
    ;;
*) echo "unknown mode $mode"; exit 1 ;;
esac
[ $fail -eq 0 ] && echo "ok: $same files byte-identical to $ref"
exit $fail
