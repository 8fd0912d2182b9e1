#!/usr/bin/env bash
# gen_refuse.sh SPHGEN CASEFILE LINE [REGEX]
# Input the legacy generator refused: sphgen must exit 2, name the file and
# LINE ("CASEFILE:LINE: ..."), optionally match REGEX, and write no file.
set -u
sphgen=$1 input=$2 line=$3 regex=${4:-}
[ -f "$input" ] || { echo "SKIP: $input not found (set SPH_LEGACY_DIR)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/out"
"$sphgen" -q -o "$work/out" "$input" > "$work/stdout" 2> "$work/stderr"
rc=$?
fail=0
[ $rc -eq 2 ] || { echo "FAIL: exit status $rc, want 2"; fail=1; }
grep -qF -- "$input:$line: " "$work/stderr" || { echo "FAIL: message does not name $input:$line"; fail=1; }
if [ -n "$regex" ] && ! grep -qE -- "$regex" "$work/stderr"; then
    echo "FAIL: message does not match /$regex/"
    fail=1
fi
if [ -n "$(ls -A "$work/out")" ]; then
    echo "FAIL: files were left behind: $(ls -A "$work/out" | tr '\n' ' ')"
    fail=1
fi
echo "sphgen said: $(cat "$work/stderr")"
[ $fail -eq 0 ] && echo "ok: refused with exit 2 at line $line, no files"
exit $fail
