#!/usr/bin/env bash
# tools_help.sh TOOL...: every tool answers --help (a usage text, exit 0),
# --version (its name, "(sphysics-c)" and a version number, exit 0) and an
# unknown option (exit 2, a message on stderr).
set -u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
for tool in "$@"; do
    name=$(basename "$tool")
    "$tool" --help > "$work/out" 2> "$work/err"; rc=$?
    [ $rc -eq 0 ] && grep -q "^usage: " "$work/out" || { echo "FAIL: $name --help (exit $rc)"; fail=1; }
    "$tool" --version > "$work/out" 2> "$work/err"; rc=$?
    [ $rc -eq 0 ] && grep -qE "^${name%%-*}[a-z-]* \(sphysics-c\) [0-9]+\.[0-9]+\.[0-9]+" "$work/out" ||
        { echo "FAIL: $name --version (exit $rc): $(cat "$work/out")"; fail=1; }
    "$tool" --no-such-option > "$work/out" 2> "$work/err"; rc=$?
    [ $rc -eq 2 ] && [ -s "$work/err" ] || { echo "FAIL: $name --no-such-option: exit $rc, want 2"; fail=1; }
done
[ $fail -eq 0 ] && echo "ok: --help, --version and unknown options of $# tools"
exit $fail
