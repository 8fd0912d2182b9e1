#!/usr/bin/env bash
# yaml_gen_compare.sh SPHGEN CASEFILE.txt [--fresh-only]
# The YAML versions of a Case file generate the same files, byte for byte:
# the committed CASEFILE.yaml beside it and a fresh 'sphgen --to-yaml'
# conversion. Only the case's own name in the comment at the top of
# sph_options.h may differ.
set -u
sphgen=$1 txt=$2
committed=${txt%.txt}.yaml
# --fresh-only: a Case file with no committed YAML beside it
[ "${3:-}" = --fresh-only ] && committed=
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
gen() { # gen INPUT DIR
    mkdir -p "$2"
    if ! "$sphgen" -q -o "$2" "$1" > "$2.stdout" 2> "$2.stderr"; then
        echo "FAIL: sphgen exited with $? on $1"
        cat "$2.stderr"
        fail=1
        return 1
    fi
}
# the files the case uses by name (a paddle's or the wedge's motion file)
# lie beside the case; the fresh conversion finds them beside itself too
for f in "$(dirname "$txt")"/*; do
    [ "$(realpath "$f")" = "$(realpath "$txt")" ] && continue
    case $f in *.yaml | *.yml | *.sh) ;; *) ln -s "$(realpath "$f")" "$work/" ;; esac
done
"$sphgen" --to-yaml "$txt" > "$work/fresh.yaml" 2> "$work/convert.stderr" ||
    { echo "FAIL: sphgen --to-yaml $txt exited with $?"; cat "$work/convert.stderr"; exit 1; }
gen "$txt" "$work/txt" || exit 1
for y in ${committed:+"$committed"} "$work/fresh.yaml"; do
    out="$work/yaml_$(basename "$y" .yaml)"
    gen "$y" "$out" || continue
    a=$(cd "$work/txt" && ls) b=$(cd "$out" && ls)
    [ "$a" = "$b" ] || { echo "FAIL: $y gives the files [$b], the Case file [$a]"; fail=1; }
    for f in $a; do
        if [ "$f" = sph_options.h ]; then
            # the header names its source case; the rest must agree
            if ! diff <(grep -vF -e "$txt" "$work/txt/$f") <(grep -vF -e "$y" "$out/$f") > /dev/null; then
                echo "FAIL: sph_options.h from $y differs beyond the case name"
                fail=1
            fi
        elif ! cmp -s "$work/txt/$f" "$out/$f"; then
            echo "FAIL: $f from $y differs from the Case file's; first differing lines:"
            diff "$work/txt/$f" "$out/$f" | head -n 8
            fail=1
        fi
    done
    [ $fail -eq 0 ] && echo "ok: $y: $(echo $a | wc -w) files byte-identical to those of $txt"
done
exit $fail
