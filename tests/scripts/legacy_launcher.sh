#!/usr/bin/env bash
# sphsolve-legacy picks the engine of the case's position precision:
# SPH_PRECISION_XZ of its sph_options.h, else --positions, else float.
#   legacy_launcher.sh SPHGEN SPHSOLVE_LEGACY SRC
set -u
sphgen=$1 legacy=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect() { # WHAT PATTERN COMMAND...
    local what=$1 pat=$2
    shift 2
    local out
    out=$("$@" 2>&1)
    if echo "$out" | grep -qE -- "$pat"; then echo "ok: $what"; else echo "FAIL: $what: got [$out], want /$pat/"; fail=1; fi
}
"$sphgen" -q -o "$work/c3" "$src/cases/Case3/Case3.txt" || exit 1
"$sphgen" -q -o "$work/c1" "$src/cases/Case1/Case1.txt" || exit 1
grep -q "define SPH_PRECISION_XZ SPH_PRECISION_XZ_DOUBLE" "$work/c3/sph_options.h" || { echo "FAIL: Case3 is not precision 2"; exit 1; }
expect "Case3 (XYZ precision 2) runs the double-position engine" "double positions" "$legacy" --version "$work/c3"
expect "Case1 (precision 1) runs the float-position engine" "float positions" "$legacy" --version "$work/c1"
cp -r "$work/c3" "$work/nohdr" && rm "$work/nohdr/sph_options.h"
expect "no sph_options.h: float" "float positions" "$legacy" --version "$work/nohdr"
expect "no sph_options.h, --positions double" "double positions" "$legacy" --positions double --version "$work/nohdr"
expect "--positions=single overrides the header, with a note" "note: --positions single overrides" "$legacy" --positions=single --version "$work/c3"
expect "the override runs the float engine" "float positions" "$legacy" --positions=single --version "$work/c3"
expect "a bad --positions is refused" "--positions: expected single or double, got 'quad'" "$legacy" --positions quad "$work/c3"
"$legacy" -q --positions quad "$work/c3" > /dev/null 2>&1
rc=$?
[ $rc -eq 2 ] && echo "ok: exit 2" || { echo "FAIL: exit $rc, want 2"; fail=1; }
sed -i 's/define SPH_PRECISION_XZ SPH_PRECISION_XZ_DOUBLE.*/define SPH_PRECISION_XZ 7/' "$work/c3/sph_options.h"
expect "a header with an unknown precision is refused" "SPH_PRECISION_XZ: expected" "$legacy" --version "$work/c3"
exit $fail
