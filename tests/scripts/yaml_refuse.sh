#!/usr/bin/env bash
# yaml_refuse.sh SPHGEN CASEFILE.txt KEY_REGEX
# A demo case the generator does not support yet: its YAML version (the
# committed CASEFILE.yaml) must stop the same way as the Case file (exit 2,
# the same message after "file:line: "), name a line of the YAML whose text
# matches KEY_REGEX (the key that selects the feature), and write no file.
set -u
sphgen=$1 txt=$2 key=$3
yaml=${txt%.txt}.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/a" "$work/b"
"$sphgen" -q -o "$work/a" "$txt" > /dev/null 2> "$work/a.err"
rca=$?
"$sphgen" -q -o "$work/b" "$yaml" > /dev/null 2> "$work/b.err"
rcb=$?
fail=0
echo "Case file: $(cat "$work/a.err")"
echo "YAML:      $(cat "$work/b.err")"
[ $rca -eq 2 ] || { echo "FAIL: the Case file gave exit status $rca, want 2"; fail=1; }
[ $rcb -eq 2 ] || { echo "FAIL: the YAML gave exit status $rcb, want 2"; fail=1; }
ma=$(sed -E 's/^sphgen: [^:]*:[0-9]+: //' "$work/a.err")
mb=$(sed -E 's/^sphgen: [^:]*:[0-9]+: //' "$work/b.err")
[ -n "$mb" ] && [ "$ma" = "$mb" ] || { echo "FAIL: the messages differ"; fail=1; }
grep -q "is not supported yet" "$work/b.err" || { echo "FAIL: no 'is not supported yet'"; fail=1; }
line=$(sed -nE "s|^sphgen: $yaml:([0-9]+): .*|\1|p" "$work/b.err")
if [ -z "$line" ]; then
    echo "FAIL: the message does not name $yaml:LINE"
    fail=1
elif ! sed -n "${line}p" "$yaml" | grep -qE -- "$key"; then
    echo "FAIL: line $line of $yaml is '$(sed -n "${line}p" "$yaml")', not /$key/"
    fail=1
fi
[ -z "$(ls -A "$work/b")" ] || { echo "FAIL: files left behind: $(ls -A "$work/b")"; fail=1; }
[ $fail -eq 0 ] && echo "ok: refused at $yaml:$line as the Case file is, no files"
exit $fail
