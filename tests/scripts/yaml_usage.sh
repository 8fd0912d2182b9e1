#!/usr/bin/env bash
# yaml_usage.sh SPHGEN CASE1.txt: the command line around YAML case files.
set -u
sphgen=$1 case=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/expect.sh"
expect 0 "$sphgen" --help
grep -q -- "--to-yaml" "$work/out" || { echo "FAIL: --help does not mention --to-yaml"; fail=1; }

# --to-yaml writes YAML to stdout only: no notes there, no files generated
mkdir "$work/cwd"
(cd "$work/cwd" && "$sphgen" --to-yaml "$case" > "$work/c.yaml" 2> "$work/c.err") ||
    { echo "FAIL: --to-yaml failed"; cat "$work/c.err"; fail=1; }
[ -z "$(ls -A "$work/cwd")" ] || { echo "FAIL: --to-yaml wrote files: $(ls -A "$work/cwd")"; fail=1; }
head -n 1 "$work/c.yaml" | grep -q '^# ' || { echo "FAIL: the YAML does not start with its comment"; fail=1; }
grep -q "compiler choice" "$work/c.yaml" && { echo "FAIL: a note went into the YAML"; fail=1; }
grep -q "compiler choice" "$work/c.err" || { echo "FAIL: the compiler note is not on stderr"; fail=1; }
grep -q '^  kernel: wendland' "$work/c.yaml" || { echo "FAIL: no 'kernel: wendland'"; fail=1; }

# -o FILE with --to-yaml; an existing directory is refused
expect 0 "$sphgen" -q --to-yaml -o "$work/o.yaml" "$case"
cmp -s "$work/o.yaml" "$work/c.yaml" || { echo "FAIL: -o FILE differs from stdout"; fail=1; }
expect 2 "$sphgen" -q --to-yaml -o "$work/cwd" "$case"
grep -q "is a directory" "$work/err" || { echo "FAIL: no 'is a directory'"; fail=1; }
expect 2 "$sphgen" --to-yaml --dump "$case"

# the extension selects the reader: .yaml, .yml (any case); --dump works
cp "$work/c.yaml" "$work/c.yml"
cp "$work/c.yaml" "$work/C.YAML"
for y in "$work/c.yaml" "$work/c.yml" "$work/C.YAML"; do
    expect 0 "$sphgen" --dump "$y"
    grep -q "^kernel = 5" "$work/out" || { echo "FAIL: --dump $y"; fail=1; }
done
# YAML to YAML: the same text (the header names the source)
expect 0 "$sphgen" --to-yaml "$work/c.yaml"
diff <(tail -n +2 "$work/out") <(tail -n +2 "$work/c.yaml") > /dev/null ||
    { echo "FAIL: yaml -> yaml changes the text"; fail=1; }

# standard input is a legacy Case file, as before: YAML there is refused
(cd "$work/cwd" && "$sphgen" -q < "$work/c.yaml" > /dev/null 2> "$work/err")
rc=$?
[ $rc -eq 2 ] || { echo "FAIL: YAML on stdin exited $rc, want 2 (read as a Case file)"; fail=1; }
grep -q "<stdin>:" "$work/err" || { echo "FAIL: stdin message does not name <stdin>"; fail=1; }
[ -z "$(ls -A "$work/cwd")" ] || { echo "FAIL: files written from bad stdin"; fail=1; }

# a missing YAML file
expect 2 "$sphgen" "$work/missing.yaml"
grep -q "missing.yaml: cannot open" "$work/err" || { echo "FAIL: missing file message"; fail=1; }
[ $fail -eq 0 ] && echo ok
exit $fail
