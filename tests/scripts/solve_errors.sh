#!/usr/bin/env bash
# solve_errors.sh SPHGEN SPHSOLVE CASEFILE NAME
# Bad input to sphsolve (exit 2, naming file, line and field) and runs that
# blow up (exit 1, naming step, time and particle, last good state saved).
set -u
sphgen=$1 sphsolve=$2 input=$3 name=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
want=2 regex=
# set_line FILE N TEXT
set_line() { awk -v n="$2" -v t="$3" 'NR == n { print t; next } { print }' "$work/$1" > "$work/.x" && mv "$work/.x" "$work/$1"; }
case $name in
missing_ipart)   rm "$work/IPART"; regex="/IPART: cannot open: No such file or directory" ;;
missing_indat)   rm "$work/INDAT"; regex="/INDAT: cannot open: No such file or directory" ;;
truncated_ipart) # cut inside the pressure field of row 1770 (rows are 113 bytes)
                 head -c 199990 "$work/IPART" > "$work/.x" && mv "$work/.x" "$work/IPART"
                 regex="/IPART:1770: p: expected a finite real number, got '0\\.[0-9]+E'" ;;
short_ipart)     head -n 5000 "$work/IPART" > "$work/.x" && mv "$work/.x" "$work/IPART"
                 regex="/IPART:5001: expected 5123 particle rows, found 5000" ;;
np_mismatch)     set_line INDAT 26 "        5200"; regex="/IPART:5124: expected 5200 particle rows, found 5123" ;;
nan_ipart)       set_line IPART 900 "  0.45000000E-01         NaN  0.00000000E+00  0.00000000E+00  0.10096416E+04  0.19472967E+05  0.45433873E+00"
                 regex="/IPART:900: z: expected a finite real number, got 'NaN'" ;;
word_indat)      set_line INDAT 25 "   h"; regex="/INDAT:25: h: expected a real number, got 'h'" ;;
kernel_correction) set_line INDAT 40 "           3"; regex="/INDAT:40: i_kernelcorrection: expected 0 \(none\), 1 \(KC \(corrected kernel\)\) or 2 \(KGC \(corrected kernel gradient\)\), got '3'" ;;
no_normals)      set_line INDAT 5 "           1"; regex="repulsive boundaries \(iBC = 1\) need NORMALS.init.*/NORMALS.init" ;;
verlet_period)   set_line INDAT 2 "           2"; set_line INDAT 45 "           0"
                 regex="/INDAT:45: ndt_VerletPerform: expected a period >= 1 step between Verlet's Euler steps, got '0'" ;;
wedge_no_moving) printf '           1\n  0.500000000    \n' > "$work/Tsunami_Landslide.txt"
                 regex="/Tsunami_Landslide.txt:1: iopt_RaichlenWedge: 1 asks for a sliding wedge, but the case has no moving boundary particles" ;;
vorticity2)      set_line INDAT 44 "           2"; regex="/INDAT:44: i_vort: expected 0 or 1 \(write VORT files\), got '2'" ;;
gamma64)         set_line INDAT 13 "   64.0000000    "
                 regex="/INDAT:13: gamma: expected an equation-of-state exponent between -63 and 63, got '64'" ;;
kernel4)         set_line INDAT 1 "           4"; regex="/INDAT:1: i_kernel: expected 1 \(Gaussian\), 2 \(quadratic\), 3 \(cubic spline\) or 5 \(Wendland quintic\), got '4'" ;;
zero_density)    set_line IPART 2000 "  0.45000000E-01  0.15000000E-01  0.00000000E+00  0.00000000E+00  0.00000000E+00  0.19472967E+05  0.45433873E+00"
                 regex="/IPART:2000: rho: expected a density > 0, got '0'" ;;
body_mass)       # (data/float_box.yaml) the body's mass 0: the run cannot start
                 set_line Floating_Bodies.txt 4 "   0.00000000    "
                 want=1; regex="floating body 1 \(.*/Floating_Bodies.txt\), t = 0 s: bigMass: expected a mass > 0, got '0'" ;;
body_leaves)     # (data/float_box.yaml) the body thrown at 50 m/s: it leaves the tank
                 set_line Floating_Bodies.txt 11 "   50.0000000       0.00000000       0.00000000    "
                 want=1; regex="step [0-9]+, t = [0-9.e-]+ s: floating body 1 left the domain: its centre is at \([-0-9.e]+, [-0-9.e]+\) m, outside x in" ;;
repulsive_3d)    # (data/dam_break_3d.txt) an option the 3D solver does not have yet
                 set_line INDAT 5 "           1"
                 regex="/INDAT:5: iBC: expected 2 \(dynamic particles \(Dalrymple & Knio\)\), got '1' \(repulsive force \(Monaghan & Kos\) boundary condition: not implemented in 3D yet\)" ;;
periodic_3d)     set_line INDAT 6 "           1"
                 regex="/INDAT:6: i_periodicOBs\(1\): expected 0 \(periodicity is not implemented in 3D yet\), got '1'" ;;
mdbc_legacy_boundary) # PHYSICS: mDBC on the legacy generator's two staggered layers
                 printf 'version = 1\nmdbc = no_slip\n' > "$work/PHYSICS"
                 regex="/PHYSICS: mdbc: the boundary at the x = min side is 0.03 m thick behind its interface, the kernel reaches 2h = 0.07806 m" ;;
shifting_periodic) printf 'version = 1\nshifting = lind\n' > "$work/PHYSICS"; set_line INDAT 6 "           1"
                 regex="/PHYSICS: shifting: not implemented yet with x-periodicity" ;;
fourtakas_no_tait) printf 'version = 1\ndensity_diffusion = fourtakas\n' > "$work/PHYSICS"; set_line INDAT 10 "           3"
                 regex="/PHYSICS: density_diffusion: fourtakas: its hydrostatic correction is the Tait equation of state's; the case has Morris's \(use molteni\)" ;;
physics_bad)     printf 'version = 1\ndensity_diffusion = fourtakis\n' > "$work/PHYSICS"
                 regex="/PHYSICS:2: density_diffusion: expected" ;;
blowup)          # a fixed time step far beyond the stability limit
                 set_line INDAT 29 "           0"; set_line INDAT 30 "   0.05"; set_line INDAT 31 "   1.0"
                 want=1; regex="the run blew up in step [0-9]+ at t = [0-9.e-]+ s: (particle [0-9]+ has rho|the time step)" ;;
*) echo "unknown case $name"; exit 1 ;;
esac
"$sphsolve" -q "$work" > "$work/.out" 2> "$work/.err"
rc=$?
echo "sphsolve said: $(cat "$work/.err")"
fail=0
[ $rc -eq $want ] || { echo "FAIL: exit status $rc, want $want"; fail=1; }
grep -qE -- "$regex" "$work/.err" || { echo "FAIL: message does not match /$regex/"; fail=1; }
if [ "$name" = blowup ]; then
    saved=$(grep -oE 'PART_[0-9]{4}' "$work/.err" | tail -n 1)
    [ -n "$saved" ] && [ -s "$work/$saved" ] || { echo "FAIL: the last good state was not written"; fail=1; }
    [ -n "$saved" ] && [ "$(wc -l < "$work/$saved")" -eq 5123 ] || { echo "FAIL: $saved is not a complete particle file"; fail=1; }
elif [ "$name" != body_leaves ]; then # (that run wrote its outputs until the body left)
    ls "$work"/PART_* > /dev/null 2>&1 && { echo "FAIL: a refused run wrote PART files"; fail=1; }
fi
[ $fail -eq 0 ] && echo ok
exit $fail
