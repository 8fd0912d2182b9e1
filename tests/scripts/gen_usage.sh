#!/usr/bin/env bash
# gen_usage.sh SPHGEN CASE: command-line handling.
set -u
sphgen=$1 case=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/expect.sh"
expect 0 "$sphgen" --help
grep -q "usage: sphgen" "$work/out" || { echo "FAIL: --help prints no usage"; fail=1; }
expect 0 "$sphgen" --version
grep -q "sphgen (sphysics-c)" "$work/out" || { echo "FAIL: --version"; fail=1; }
expect 2 "$sphgen" --no-such-option
expect 2 "$sphgen" "$case" "$case"
expect 2 "$sphgen" "$work/missing.txt"
grep -q "missing.txt: cannot open" "$work/err" || { echo "FAIL: missing file message"; fail=1; }
expect 2 "$sphgen" -o
# a missing output directory is created; one that cannot be is an error
expect 0 "$sphgen" -q -o "$work/new/sub/dir" "$case"
[ -f "$work/new/sub/dir/IPART" ] || { echo "FAIL: -o did not create the directory"; fail=1; }
touch "$work/afile"
expect 2 "$sphgen" -q -o "$work/afile/sub" "$case"
grep -q "output directory cannot be created" "$work/err" || { echo "FAIL: uncreatable output dir message"; fail=1; }
# standard input and -o DIR write the same files
mkdir "$work/a" "$work/b"
(cd "$work/a" && "$sphgen" < "$case" > "$work/a/run.out") || fail=1
expect 0 "$sphgen" -o "$work/b" "$case"
grep -q "compiler choice" "$work/a/run.out" || { echo "FAIL: the compiler note is not on stdout"; fail=1; }
for f in IPART INDAT matlabin gate obstacle wavemaker Floating_Bodies.txt Tsunami_Landslide.txt sph_options.h; do
    [ -f "$work/b/$f" ] || { echo "FAIL: $f not written"; fail=1; continue; }
    [ "$f" = sph_options.h ] && continue
    cmp -s "$work/a/$f" "$work/b/$f" || { echo "FAIL: $f differs between stdin and file input"; fail=1; }
done
# no temporary files remain
[ -z "$(ls -A "$work/b" | grep tmp)" ] || { echo "FAIL: temporary files left in $work/b"; fail=1; }
expect 0 "$sphgen" --dump "$case"
grep -q "^kernel = 5" "$work/out" || { echo "FAIL: --dump"; fail=1; }
[ $fail -eq 0 ] && echo ok
exit $fail
