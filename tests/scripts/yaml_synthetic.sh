#!/usr/bin/env bash
# yaml_synthetic.sh SPHGEN SYNTHETIC_DIR
# Every synthetic legacy input (walls, obstacles, particle sets, drops,
# periodic boxes, other equations of state, odd legacy values ...) converts
# to YAML and generates the same files as the Case file, byte for byte;
# an input the Case-file reader refuses is refused by --to-yaml too, with
# the same message.
set -u
sphgen=$1 dir=$2
[ -d "$dir" ] || { echo "SKIP: $dir not found (set SPH_LEGACY_DIR)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0 n=0
for t in "$dir"/*/; do
    in="$t/input.txt"
    [ -f "$in" ] || continue
    name=$(basename "$t")
    mkdir -p "$work/$name/txt" "$work/$name/yaml"
    "$sphgen" -q -o "$work/$name/txt" "$in" > /dev/null 2> "$work/$name/txt.err"
    rc=$?
    "$sphgen" -q --to-yaml -o "$work/$name/case.yaml" "$in" 2> "$work/$name/convert.err"
    rcy=$?
    if [ $rc -eq 2 ] && grep -q "is not supported yet" "$work/$name/txt.err"; then
        # read but not generated: the YAML stops at generation, too
        [ $rcy -eq 0 ] || { echo "FAIL: $name: --to-yaml exited $rcy"; cat "$work/$name/convert.err"; fail=1; continue; }
        "$sphgen" -q -o "$work/$name/yaml" "$work/$name/case.yaml" > /dev/null 2> "$work/$name/yaml.err"
        [ $? -eq 2 ] && grep -q "is not supported yet" "$work/$name/yaml.err" ||
            { echo "FAIL: $name: the YAML is not refused as unsupported"; fail=1; }
    elif [ $rc -ne 0 ]; then
        [ $rcy -eq $rc ] || { echo "FAIL: $name: the Case file exits $rc, --to-yaml $rcy"; fail=1; continue; }
        cmp -s "$work/$name/txt.err" "$work/$name/convert.err" ||
            { echo "FAIL: $name: different messages:"; cat "$work/$name/txt.err" "$work/$name/convert.err"; fail=1; }
    else
        [ $rcy -eq 0 ] || { echo "FAIL: $name: --to-yaml exited $rcy"; cat "$work/$name/convert.err"; fail=1; continue; }
        if ! "$sphgen" -q -o "$work/$name/yaml" "$work/$name/case.yaml" > /dev/null 2> "$work/$name/yaml.err"; then
            echo "FAIL: $name: the YAML does not generate:"; cat "$work/$name/yaml.err"; fail=1; continue
        fi
        for f in $(cd "$work/$name/txt" && ls); do
            [ "$f" = sph_options.h ] && continue # names its source
            cmp -s "$work/$name/txt/$f" "$work/$name/yaml/$f" ||
                { echo "FAIL: $name: $f differs"; fail=1; }
        done
        [ "$(cd "$work/$name/txt" && ls)" = "$(cd "$work/$name/yaml" && ls)" ] ||
            { echo "FAIL: $name: not the same set of files"; fail=1; }
    fi
    n=$((n + 1))
done
[ $n -gt 0 ] || { echo "FAIL: no synthetic inputs in $dir"; exit 1; }
[ $fail -eq 0 ] && echo "ok: $n synthetic inputs agree through YAML"
exit $fail
