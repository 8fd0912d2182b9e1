#!/usr/bin/env bash
# sphrun.sh SPHRUN CASEFILE: sphrun generates, builds a specialised solver
# once (cached by the header), reuses it, and gives the generic solver's files.
set -u
sphrun=$1 input=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SPH_CACHE_DIR="$work/cache"
# a short run of the case
sed '31s/^[^ ]*/0.01,0.005/' "$input" > "$work/short.txt"
cd "$work"
fail=0
"$sphrun" -q short.txt a > a.log 2>&1 || { echo "FAIL: first sphrun"; cat a.log; exit 1; }
grep -q "building a solver specialised" a.log || { echo "FAIL: the first run did not build"; fail=1; }
"$sphrun" -q short.txt b > b.log 2>&1 || { echo "FAIL: second sphrun"; cat b.log; exit 1; }
grep -q "using the specialised solver built before" b.log || { echo "FAIL: the second run did not reuse the build"; fail=1; }
"$sphrun" -q --generic short.txt c > c.log 2>&1 || { echo "FAIL: sphrun --generic"; cat c.log; exit 1; }
grep -q "building" c.log && { echo "FAIL: --generic built something"; fail=1; }
n=0
for f in a/PART_* a/EPART a/DT a/ENERGY; do
    n=$((n + 1))
    cmp -s "$f" "c/${f#a/}" || { echo "FAIL: ${f#a/} differs between specialised and generic"; fail=1; }
done
[ $n -ge 3 ] || { echo "FAIL: only $n files"; fail=1; }
"$sphrun" --bogus > /dev/null 2>&1 && { echo "FAIL: a bad option was accepted"; fail=1; }
[ $fail -eq 0 ] && echo "ok: built once, reused, $n files identical to the generic solver's"
exit $fail
