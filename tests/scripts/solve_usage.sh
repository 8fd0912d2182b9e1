#!/usr/bin/env bash
# solve_usage.sh SPHSOLVE SPHCOMPARE: command-line handling of the solver tools.
set -u
sphsolve=$1 sphcompare=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect() { # expect RC CMD...
    local want=$1; shift
    "$@" > "$work/out" 2> "$work/err"
    local rc=$?
    [ $rc -eq $want ] || { echo "FAIL: '$*' exited $rc, want $want"; cat "$work/err"; fail=1; }
}
expect 0 "$sphsolve" --help
grep -q "usage: sphsolve" "$work/out" || { echo "FAIL: sphsolve --help"; fail=1; }
expect 0 "$sphsolve" --version
grep -q "sphsolve (sphysics-c)" "$work/out" || { echo "FAIL: sphsolve --version"; fail=1; }
expect 2 "$sphsolve" --bogus
expect 2 "$sphsolve" "$work" "$work"
expect 2 "$sphsolve" "$work/none"
grep -q "INDAT: cannot open" "$work/err" || { echo "FAIL: missing case directory message"; fail=1; }
expect 0 "$sphcompare" --help
expect 2 "$sphcompare" "$work"
expect 2 "$sphcompare" --max-dev x "$work" "$work"
expect 2 "$sphcompare" "$work" "$work"
[ $fail -eq 0 ] && echo ok
exit $fail
