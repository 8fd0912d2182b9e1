#!/usr/bin/env bash
# gen_hand.sh SPHGEN CASEFILE EXPECT
# Generates CASEFILE (in a fresh directory; files the case uses by name are
# found beside it) and checks it against EXPECT, values worked out by hand
# from GENERATOR_SPEC.md's formulas (each EXPECT file shows its working):
#   counts NP NB NBF [NBFM]   INDAT lines 26-28, Floating_Bodies.txt line 2
#   particle N X Z [U W]      row N of IPART, within 1e-6 (relative above 1)
#   value FILE N V            line N of FILE holds the number V (within 1e-6)
#   field FILE N K V          the K-th value on line N of FILE is the number V
#   rows FILE N               FILE has N lines
#   file FILE                 FILE was written;  nofile FILE: it was not
#   warns REGEX               sphgen's stderr matches REGEX
set -u
sphgen=$1 input=$2 expect=$3
[ -f "$input" ] || { echo "SKIP: $input not found (set SPH_LEGACY_DIR)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! (cd "$work" && "$sphgen" -q "$input" > .stdout 2> .stderr); then
    echo "FAIL: sphgen exited with $? on $input"
    cat "$work/.stderr"
    exit 1
fi
fail=0 checks=0
near() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; t = 1e-6 * (b < 0 ? (b < -1 ? -b : 1) : (b > 1 ? b : 1)); exit !(d <= t && d >= -t) }'; }
bad() { echo "FAIL: $expect: $*"; fail=1; }
nth() { sed -n "$2p" "$work/$1"; }
while read -r kind a b c d e; do
    case $kind in '' | '#'*) continue ;; esac
    checks=$((checks + 1))
    case $kind in
    counts)
        for w in "26 np $a" "27 nb $b" "28 nbf $c"; do
            set -- $w
            got=$(nth INDAT "$1" | tr -d ' ')
            [ "$got" = "$3" ] || bad "INDAT line $1 ($2) is $got, want $3"
        done
        if [ -n "$d" ]; then
            got=$(nth Floating_Bodies.txt 2 | tr -d ' ')
            [ "$got" = "$d" ] || bad "nbfm (Floating_Bodies.txt line 2) is $got, want $d"
        fi ;;
    particle)
        row=$(nth IPART "$a")
        [ -n "$row" ] || { bad "IPART has no row $a"; continue; }
        set -- $row
        near "$1" "$b" && near "$2" "$c" || bad "particle $a is at ($1, $2), want ($b, $c)"
        if [ -n "$d" ]; then near "$3" "$d" && near "$4" "$e" || bad "particle $a moves at ($3, $4), want ($d, $e)"; fi ;;
    value)
        got=$(nth "$a" "$b" | tr -d ' ')
        near "${got:-nan}" "$c" || bad "$a line $b is '$got', want $c" ;;
    field)
        got=$(nth "$a" "$b" | awk -v k="$c" '{ print $k }')
        near "${got:-nan}" "$d" || bad "$a line $b value $c is '$got', want $d" ;;
    rows)
        got=$(wc -l < "$work/$a" 2> /dev/null || echo missing)
        [ "$got" = "$b" ] || bad "$a has $got lines, want $b" ;;
    file) [ -f "$work/$a" ] || bad "$a was not written" ;;
    nofile) [ ! -e "$work/$a" ] || bad "$a was written" ;;
    warns) grep -qE -- "$a${b:+ $b}${c:+ $c}${d:+ $d}${e:+ $e}" "$work/.stderr" || bad "no warning matching /$a${b:+ $b}${c:+ $c}.../: $(cat "$work/.stderr")" ;;
    *) bad "unknown check '$kind'" ;;
    esac
done < "$expect"
[ $checks -gt 0 ] || bad "no checks"
[ $fail -eq 0 ] && echo "ok: $checks hand-worked checks of $(basename "$input")"
exit $fail
