#!/usr/bin/env bash
# paraview.sh SPHGEN SPHSOLVE SPHCONVERT CASEFILE TMAX: ParaView's pvpython
# opens the XDMF index and the .pvd series of a short run and reads the
# right number of points and time steps. Skipped (77) without pvpython
# (Debian: apt-get install paraview python3-paraview).
set -u
sphgen=$1 sphsolve=$2 sphconvert=$3 input=$4 tmax=$5
here=$(dirname "$0")
pvpython=$(command -v pvpython || true)
[ -n "$pvpython" ] || { echo "SKIP: pvpython not installed (Debian: apt-get install paraview python3-paraview)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/run"
(cd "$work/run" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
sed -i "31s/.*/$tmax/" "$work/run/INDAT"
"$sphsolve" -q --output hdf5 "$work/run" || { echo "FAIL: sphsolve"; exit 1; }
np=$(sed -n 26p "$work/run/INDAT" | tr -d ' ')
nsnap=$(grep -c '<Time Value=' "$work/run/PART.xmf")
"$sphconvert" -q "$work/run/PART.h5" "$work/run/vtk.pvd" || { echo "FAIL: sphconvert"; exit 1; }
fail=0
export QT_QPA_PLATFORM=offscreen
"$pvpython" --force-offscreen-rendering "$here/paraview_check.py" "$work/run/PART.xmf" "$np" "$nsnap" || fail=1
"$pvpython" --force-offscreen-rendering "$here/paraview_check.py" "$work/run/vtk.pvd" "$np" "$nsnap" || fail=1
exit $fail
