#!/usr/bin/env bash
# octave_bodies.sh SPHGEN SPHSOLVE MATLAB_DIR CASEFILE TMAX: the floating
# bodies' history in MATLAB/Octave. Runs CASEFILE (with bodies) to TMAX
# (right at a PART output: the bodies' last state in Floating_Bodies.RESTART
# is then the last snapshot's) with --output legacy,hdf5; sph_read_bodies
# reads PART.h5: one row per snapshot, the last row's centres and
# velocities those of Floating_Bodies.RESTART (to its printed digits), the
# times those of DT's rows; sph_plot_bodies writes a PNG. Exit 77 (skip) without
# octave or a headless graphics route (as octave.sh).
set -u
sphgen=$1 sphsolve=$2 mdir=$3 input=$4 tmax=$5
mdir=$(cd "$mdir" && pwd)
command -v octave > /dev/null 2>&1 || { echo "SKIP: octave is not installed (Debian: octave gnuplot-nox)"; exit 77; }
command -v gnuplot > /dev/null 2>&1 || { echo "SKIP: gnuplot is not installed (Debian: gnuplot-nox)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
die() { echo "FAIL: $*"; exit 1; }
(cd "$work" && "$sphgen" -q "$input") || die "sphgen"
sed -i "31s/.*/$tmax/" "$work/INDAT"
"$sphsolve" -q --output legacy,hdf5 "$work" || die "sphsolve exited with $?"
nparts=$(ls "$work" | grep -c '^PART_[0-9]')
# the last state, from Floating_Bodies.RESTART: per body its centre line
# (8th of the block) and velocity line (9th)
awk 'NR > 2 { k = (NR - 3) % 10; if (k == 7) print $1, $2; if (k == 8) print $1, $2 }' \
    "$work/Floating_Bodies.RESTART" > "$work/restart.txt"
cat > "$work/t.m" << OCT
warning('off', 'Octave:gnuplot-graphics'); graphics_toolkit('gnuplot');
addpath('$mdir');
b = sph_read_bodies('$work');
r = load('$work/restart.txt');
c = r(1:2:end, :); v = r(2:2:end, :);
ok = b.n == size(c, 1) && numel(b.time) == $nparts;
ok = ok && max(abs(b.xc(end, :)' - c(:, 1))) < 1e-12 && max(abs(b.zc(end, :)' - c(:, 2))) < 1e-12;
ok = ok && max(abs(b.u(end, :)' - v(:, 1))) < 1e-6 * max(1, max(abs(v(:, 1))));
ok = ok && max(abs(b.w(end, :)' - v(:, 2))) < 1e-6 * max(1, max(abs(v(:, 2))));
dt = load('$work/DT', '-ascii');
ok = ok && max(abs(b.time - dt(1:numel(b.time), 1))) < 1e-6;  % (EPART adds a row)
sph_plot_bodies(b, 'File', '$work/bodies.png');
fprintf('bodies %d snapshots %d ok %d\n', b.n, numel(b.time), ok);
exit(~ok);
OCT
tail -n +2 "$work/DT" > "$work/DT.x" && mv "$work/DT.x" "$work/DT"
octave --no-gui --norc --quiet --no-window-system "$work/t.m" > "$work/out" 2>&1 ||
    die "octave: $(grep -v -i gnuplot "$work/out" | tail -n 5)"
[ "$(head -c 8 "$work/bodies.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    die "bodies.png is not a PNG"
[ "$(stat -c %s "$work/bodies.png")" -gt 10000 ] || die "bodies.png is tiny"
echo "ok: $(grep '^bodies' "$work/out"), bodies.png $(stat -c %s "$work/bodies.png") bytes"
