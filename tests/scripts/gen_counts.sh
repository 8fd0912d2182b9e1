#!/usr/bin/env bash
# gen_counts.sh SPHGEN CASEFILE NP NB NBF NBFM FILE... [-- CHECK...]
# For the demo cases without legacy generator output (Case4, Case8): sphgen
# generates CASEFILE with the particle counts of GENERATOR_SPEC.md §5.14
# (INDAT lines 26-28, Floating_Bodies.txt line 2) and writes every FILE
# that §6.1 lists for the case. Each CHECK is "FILE:LINE:TEXT": that line
# of that file is TEXT exactly (values the spec quotes).
set -u
sphgen=$1 input=$2 np=$3 nb=$4 nbf=$5 nbfm=$6
shift 6
[ -f "$input" ] || { echo "SKIP: $input not found (set SPH_LEGACY_DIR)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! (cd "$work" && "$sphgen" -q "$input" > .stdout 2> .stderr); then
    echo "FAIL: sphgen exited with $? on $input"
    cat "$work/.stderr"
    exit 1
fi
fail=0
line() { sed -n "$2p" "$work/$1" | tr -d ' '; }
for want in "np:26:$np" "nb:27:$nb" "nbf:28:$nbf"; do
    IFS=: read -r what n value <<< "$want"
    got=$(line INDAT "$n")
    [ "$got" = "$value" ] || { echo "FAIL: INDAT line $n ($what) is '$got', want $value"; fail=1; }
done
got=$(line Floating_Bodies.txt 2)
[ "$got" = "$nbfm" ] || { echo "FAIL: Floating_Bodies.txt line 2 (nbfm) is '$got', want $nbfm"; fail=1; }
nipart=$(wc -l < "$work/IPART")
[ "$nipart" -eq "$np" ] || { echo "FAIL: IPART has $nipart rows, want $np"; fail=1; }
checks=0
for f in "$@"; do
    if [ "$f" = -- ]; then checks=1; continue; fi
    if [ $checks -eq 0 ]; then
        [ -f "$work/$f" ] || { echo "FAIL: sphgen did not write $f"; fail=1; }
    else
        file=${f%%:*} rest=${f#*:}
        n=${rest%%:*} text=${rest#*:}
        got=$(sed -n "${n}p" "$work/$file")
        [ "$got" = "$text" ] || { echo "FAIL: $file line $n is '$got', want '$text'"; fail=1; }
    fi
done
[ $fail -eq 0 ] && echo "ok: np, nb, nbf, nbfm = $np, $nb, $nbf, $nbfm; files and quoted values as the spec gives them"
exit $fail
