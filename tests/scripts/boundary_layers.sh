#!/usr/bin/env bash
# boundary_layers.sh SPHGEN CASE1_YAML
# YAML domain.boundary_layers (issue 15: the thick walls mDBC needs):
#  - boundary_layers: 2 writes the files of the case without the key;
#  - boundary_layers: 5 writes the same fluid and the same first particles
#    (the legacy's two layers, in their order), and a boundary that is
#    exactly the points of the staggered lattice (half spacings a = 2x/dx,
#    b = 2z/dz with a = b mod 2) in the shell -4 <= a <= 2N + 4,
#    -4 <= b <= 2L outside the box's inside (a <= 1, a >= 2N - 1 or
#    b <= 0: the end walls take the columns next to them, which the legacy
#    leaves empty), each once; sphgen does not warn of particles outside
#    the box;
#  - --to-yaml keeps the key; out-of-range values and cases that cannot
#    have more layers are refused with the line and what is expected.
set -u
sphgen=$1 yaml=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
with() { # with FILE LINE...: the case with the lines after its periodic line
    local out=$1
    shift
    awk -v add="$(printf '%s\n' "$@")" '{ print } /^  periodic:/ { printf "%s\n", add }' "$yaml" > "$out"
}
gen() { # gen INPUT DIR
    mkdir -p "$2"
    "$sphgen" -o "$2" "$1" > "$2.stdout" 2> "$2.stderr" ||
        { echo "FAIL: sphgen exited with $? on $1"; cat "$2.stderr"; fail=1; return 1; }
}

gen "$yaml" "$work/plain" || exit 1
with "$work/two.yaml" "  boundary_layers: 2"
gen "$work/two.yaml" "$work/two" || exit 1
for f in IPART INDAT matlabin; do
    cmp -s "$work/plain/$f" "$work/two/$f" || { echo "FAIL: boundary_layers 2: $f differs"; fail=1; }
done

with "$work/five.yaml" "  boundary_layers: 5"
gen "$work/five.yaml" "$work/five" || exit 1
if grep -q "outside the box" "$work/five.stderr"; then
    echo "FAIL: sphgen warns of the layers as outside the box:"
    cat "$work/five.stderr"
    fail=1
fi
nb0=$(sed -n 27p "$work/plain/INDAT" | tr -d ' ') nb=$(sed -n 27p "$work/five/INDAT" | tr -d ' ')
np0=$(sed -n 26p "$work/plain/INDAT" | tr -d ' ') np=$(sed -n 26p "$work/five/INDAT" | tr -d ' ')
[ "$np" -eq $((np0 - nb0 + nb)) ] || { echo "FAIL: np $np, want $((np0 - nb0 + nb))"; fail=1; }
# the fluid, and every INDAT line but the counts, as without the key
cmp -s <(tail -n +$((nb0 + 1)) "$work/plain/IPART") <(tail -n +$((nb + 1)) "$work/five/IPART") ||
    { echo "FAIL: boundary_layers 5: the fluid differs"; fail=1; }
cmp -s <(sed '26,28d' "$work/plain/INDAT") <(sed '26,28d' "$work/five/INDAT") ||
    { echo "FAIL: boundary_layers 5: INDAT differs beyond np, nb, nbf"; fail=1; }
dx=$(awk '/^  dx:/ { print $2 }' "$yaml") dz=$(awk '/^  dz:/ { print $2 }' "$yaml")
lx=$(awk '/^  length:/ { print $2 }' "$yaml") lz=$(awk '/^  height:/ { print $2 }' "$yaml")
# each side's legacy layers come before its extra ones: the left wall's
# two (2 (L + 1) particles) open the file as without the key
nleft=$(awk -v lz="$lz" -v dz="$dz" 'BEGIN { printf "%d", 2 * (int(lz / dz + 0.5) + 1) }')
cmp -s <(head -n "$nleft" "$work/plain/IPART") <(head -n "$nleft" "$work/five/IPART") ||
    { echo "FAIL: boundary_layers 5: the left wall's legacy layers moved"; fail=1; }
msg=$(head -n "$nb" "$work/five/IPART" | awk -v dx="$dx" -v dz="$dz" -v lx="$lx" -v lz="$lz" -v nl=5 '
    function rnd(v) { return v < 0 ? -int(-v + 0.5) : int(v + 0.5) }
    BEGIN { N = rnd(lx / dx); L = rnd(lz / dz); lo = -(nl - 1) }
    {
        a = rnd(2 * $1 / dx); b = rnd(2 * $2 / dz)
        if ((a * 0.5 * dx - $1) ^ 2 + (b * 0.5 * dz - $2) ^ 2 > 1e-12) { print "off the lattice: " $1 " " $2; bad++; next }
        if ((a - b) % 2) { print "wrong parity: " $1 " " $2; bad++; next }
        if (a < lo || a > 2 * N - lo || b < lo || b > 2 * L || (a > 1 && a < 2 * N - 1 && b > 0)) { print "outside the shell: " $1 " " $2; bad++; next }
        if (seen[a, b]++) { print "twice: " $1 " " $2; bad++ }
        n++
    }
    END {
        for (a = lo; a <= 2 * N - lo; a++)
            for (b = lo; b <= 2 * L; b++)
                if ((a - b) % 2 == 0 && (a <= 1 || a >= 2 * N - 1 || b <= 0)) want++
        if (n != want) { print "boundary particles " n ", the shell has " want; bad++ }
        if (!bad) print "ok " n
    }' | head -n 5)
case $msg in
ok*) echo "boundary_layers 5: $nb boundary particles (the legacy $nb0): the shell's lattice points, each once" ;;
*) echo "FAIL: boundary_layers 5: $msg"; fail=1 ;;
esac

"$sphgen" --to-yaml "$work/five.yaml" > "$work/back.yaml" 2> /dev/null
grep -qE '^  boundary_layers: 5( |$)' "$work/back.yaml" ||
    { echo "FAIL: --to-yaml drops boundary_layers"; fail=1; }

refused() { # refused NAME REGEX LINE...: sphgen exits 2 naming the key's line
    local name=$1 regex=$2
    shift 2
    with "$work/$name.yaml" "$@"
    local line
    line=$(grep -n "boundary_layers" "$work/$name.yaml" | cut -d: -f1)
    "$sphgen" -o "$work/$name" "$work/$name.yaml" > /dev/null 2> "$work/$name.err"
    local rc=$?
    if [ $rc -ne 2 ] || ! grep -qE "$name.yaml:$line:[0-9]+: domain.boundary_layers: expected $regex" "$work/$name.err"; then
        echo "FAIL: $name: exit $rc, message:"
        cat "$work/$name.err"
        fail=1
    fi
}
refused seven "2 \(the legacy's two staggered layers\) to 6" "  boundary_layers: 7"
awk '{ sub(/^  boundary: dynamic /, "  boundary: repulsive ") } /^  dbc_period:/ { print "  wall_viscosity: 0.01"; next } { print }' "$yaml" > "$work/rep_base.yaml"
yaml_saved=$yaml
yaml=$work/rep_base.yaml
refused repulsive "2: more layers need dynamic boundaries" "  boundary_layers: 4"
yaml=$yaml_saved
awk '{ sub(/^  slope: 0.0 /, "  slope: 2.0 ") } { print }' "$yaml" > "$work/slope_base.yaml"
yaml=$work/slope_base.yaml
refused slope "2: more layers are implemented for a box with a flat floor only" "  boundary_layers: 4"
yaml=$yaml_saved
[ $fail -eq 0 ] && echo "boundary_layers: all checks passed"
exit $fail
