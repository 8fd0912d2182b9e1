#!/usr/bin/env bash
# yaml_bad.sh SPHGEN FILE LINE:COL REGEX
# A malformed YAML case: sphgen must exit 2 with "FILE:LINE:COL: ..."
# matching REGEX, write no file and leave files already there untouched.
set -u
sphgen=$1 input=$2 loc=$3 regex=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/out"
echo "earlier run" > "$work/out/INDAT"
"$sphgen" -q -o "$work/out" "$input" > "$work/stdout" 2> "$work/stderr"
rc=$?
echo "sphgen said: $(cat "$work/stderr")"
fail=0
[ $rc -eq 2 ] || { echo "FAIL: exit status $rc, want 2"; fail=1; }
grep -qF -- "sphgen: $input:$loc: " "$work/stderr" || { echo "FAIL: message does not start with $input:$loc"; fail=1; }
grep -qE -- "$regex" "$work/stderr" || { echo "FAIL: message does not match /$regex/"; fail=1; }
[ "$(ls -A "$work/out")" = INDAT ] || { echo "FAIL: files left behind: $(ls -A "$work/out" | tr '\n' ' ')"; fail=1; }
[ "$(cat "$work/out/INDAT")" = "earlier run" ] || { echo "FAIL: INDAT of an earlier run was touched"; fail=1; }
# --to-yaml and --dump refuse it the same way
"$sphgen" --to-yaml -o "$work/out/converted.yaml" "$input" > /dev/null 2>&1
rc=$?
[ $rc -eq 2 ] || { echo "FAIL: --to-yaml exit status $rc, want 2"; fail=1; }
[ ! -e "$work/out/converted.yaml" ] || { echo "FAIL: --to-yaml wrote a file"; fail=1; }
[ $fail -eq 0 ] && echo "ok: refused at $loc with exit 2, no files"
exit $fail
