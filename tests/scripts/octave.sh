#!/usr/bin/env bash
# octave.sh SPHGEN SPHSOLVE MATLAB_DIR CASEFILE: the MATLAB/Octave functions
# of matlab/ on a short run, headless in GNU Octave.
# Generates CASEFILE, runs sphsolve to t = 0.045 s with an output every
# 0.01 s and detailed output (DETPART) every 0.004 s in [0.015, 0.03] (INDAT
# lines 31-36 and matlabin line 5 edited), with --output legacy,hdf5 (PART
# files and PART.h5); then runs tests/scripts/octave_test.m, which reads
# everything back, checks the values (against matlabin, IPART, sphsolve's
# progress lines, and the HDF5 snapshots against the PART files), writes
# PNGs and checks each one's size and that it is not blank (imread: colours,
# pixel spread, share of colourful pixels); then checks here again that each
# PNG it listed is a PNG (signature) of the expected IHDR size, not tiny.
# Exit 77 (skip), saying why, when octave, the FreeFont fonts or a headless
# graphics route (gnuplot, else xvfb-run) is missing. h5dump (hdf5-tools)
# is used when installed (the HDF5 attributes); without it the HDF5 times
# come from DT.
set -u
sphgen=$1 sphsolve=$2 mdir=$3 input=$4
here=$(cd "$(dirname "$0")" && pwd)
mdir=$(cd "$mdir" && pwd)
pkgs="octave gnuplot-nox fonts-freefont-otf"
command -v octave >/dev/null 2>&1 ||
    { echo "SKIP: octave is not installed (Debian: apt-get install $pkgs)"; exit 77; }
# Octave 7 draws text with FreeType and needs these fonts headless
# (without them: 'ft_text_renderer: invalid bounding box')
[ -e /usr/share/fonts/opentype/freefont/FreeSans.otf ] ||
    { command -v fc-list >/dev/null 2>&1 && fc-list : family | grep -qi 'FreeSans'; } ||
    { echo "SKIP: the FreeFont fonts are not installed (Debian: apt-get install fonts-freefont-otf)"; exit 77; }
# headless plotting: the gnuplot toolkit, else the default toolkit on a virtual display
# (the gnuplot toolkit prints PNGs with gnuplot's pngcairo terminal, else through Ghostscript)
if command -v gnuplot >/dev/null 2>&1 &&
    { gnuplot -e 'set terminal' 2>&1 | grep -qw pngcairo || command -v gs >/dev/null 2>&1; }; then
    runner=(octave --no-gui --norc --quiet --no-window-system)
    toolkit="warning('off', 'Octave:gnuplot-graphics'); graphics_toolkit('gnuplot');"
elif command -v xvfb-run >/dev/null 2>&1; then
    runner=(xvfb-run -a octave --no-gui --norc --quiet)
    toolkit=""
else
    echo "SKIP: no headless graphics: install gnuplot-nox (with its pngcairo terminal) or xvfb"
    exit 77
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run=$work/run out=$work/png
mkdir "$run" "$out"
(cd "$run" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
sed -i -e '31s/.*/0.045/' -e '32s/.*/0.01/' -e '34s/.*/0.004/' -e '35s/.*/0.015/' \
    -e '36s/.*/0.03/' "$run/INDAT"
sed -i -e '5s/.*/0.01/' "$run/matlabin"

t0=$(date +%s)
"$sphsolve" -t 1 --output legacy,hdf5 "$run" >"$work/progress.log" 2>&1 ||
    { cat "$work/progress.log"; echo "FAIL: sphsolve --output legacy,hdf5"; exit 1; }
h5=$run/PART.h5
[ -f "$h5" ] || { echo "FAIL: sphsolve --output legacy,hdf5 wrote no PART.h5"; exit 1; }
t1=$(date +%s)
echo "sphsolve: $((t1 - t0)) s"

"${runner[@]}" --eval "$toolkit addpath('$here'); octave_test('$mdir', '$run', '$out', '$work/progress.log', '$h5');" ||
    { echo "FAIL: octave_test.m"; exit 1; }
t2=$(date +%s)
echo "octave: $((t2 - t1)) s"

# every PNG the test listed: a PNG (signature), IHDR width and height, not tiny
[ -s "$out/manifest.txt" ] || { echo "FAIL: no manifest of PNGs"; exit 1; }
fail=0 n=0
while read -r f w h; do
    n=$((n + 1))
    [ -f "$f" ] || { echo "FAIL: $f missing"; fail=1; continue; }
    sig=$(od -An -tx1 -N8 "$f" | tr -d ' \n')
    [ "$sig" = "89504e470d0a1a0a" ] || { echo "FAIL: $f is not a PNG ($sig)"; fail=1; continue; }
    read -r pw ph < <(od -An -tu1 -j16 -N8 "$f" |
        awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}')
    [ "$pw" = "$w" ] && [ "$ph" = "$h" ] ||
        { echo "FAIL: $f is ${pw}x${ph}, expected ${w}x${h}"; fail=1; }
    size=$(stat -c %s "$f")
    [ "$size" -gt 2000 ] || { echo "FAIL: $f is only $size bytes (blank?)"; fail=1; }
done <"$out/manifest.txt"
[ $n -ge 12 ] || { echo "FAIL: only $n PNGs"; fail=1; }
[ $fail -eq 0 ] && echo "ok: $n PNGs of the expected sizes"
exit $fail
