#!/usr/bin/env bash
# gen_errors.sh SPHGEN BASECASE NAME
# Bad input, one kind per NAME: BASECASE (our Case1) is edited at one line,
# and sphgen must exit 2 with "FILE:LINE: <field>: expected <what>, got
# '<text>'" (or, for a file the case uses, "FILE:LINE: ..." naming that
# file), leaving no file behind and not touching files already there.
set -u
sphgen=$1 base=$2 name=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bad="$work/$name.txt"

# edit LINE TEXT: replace line LINE of the base case by TEXT
edit() { awk -v n="$1" -v t="$2" 'NR == n { print t; next } { print }' "$base" > "$bad"; }
# the new sections: a box with a paddle, a box with a floating body, an
# external geometry; a file the case uses by name lies beside the case
box_paddle() { # box_paddle AMPLITUDE_LINE: a piston paddle after line 22
    awk -v a="$1" 'NR == 23 { print "1  wavemaker"; print "1  piston"; print "0.5  x"; print "0.0,1.0  z"; print "0.0  t"; print "1  nfreq"; print a; print "1.0 period"; print "0 phase"; print "0 tinit"; print "0  another"; next } { print }' "$base" > "$bad"
}
box_file_paddle() { # box_file_paddle FILE: a paddle driven by FILE
    awk -v f="$1" 'NR == 23 { print "1  wavemaker"; print "3  from file"; print "0.5  x"; print f; print "0.5  swl"; print "0.0,1.0  z"; print "0.0  t"; print "1  nfreq"; print "0 stroke"; print "1.0 period"; print "0 phase"; print "0 tinit"; print "0  another"; next } { print }' "$base" > "$bad"
}
box_body() { # box_body SIZE_LINE WEIGHT_LINE: a square body after line 24
    awk -v s="$1" -v w="$2" 'NR == 25 { print "1  body"; print "1  square"; print s; print w; print "2.0,1.0"; print "0,0"; print "0,0"; print "0,0"; print "0.2"; print "0  another"; next } { print }' "$base" > "$bad"
}
external() { { head -n 14 "$base"; echo "3  external geometry"; tail -n +31 "$base"; } > "$bad"; }
at=
line=0 regex=
case $name in
word_for_number)  line=17; edit 17 "4.0,four  box";  regex="domain height LZ: expected a real number, got 'four'" ;;
word_for_int)     line=2;  edit 2 "wendland kernel"; regex="kernel \(i_kernel\): expected an integer, got 'wendland'" ;;
real_for_int)     line=10; edit 10 "1.0 eos";        regex="expected an integer, got '1.0'" ;;
option_range_bc)  line=13; edit 13 "7   boundaries"; regex="boundary condition \(iBC\): expected 1 \(repulsive\) or 2 \(dynamic\), got '7'" ;;
option_range_eos) line=10; edit 10 "5   eos";        regex="equation of state \(i_EoS\): expected 1 \(Tait\), 2 \(ideal gas\) or 3 \(Morris\), got '5'" ;;
option_range_restart) line=1; edit 1 "9";            regex="start option \(i_restartRun\): expected 0 \(new\)" ;;
option_range_periodic) line=20; edit 20 "0,0,3";     regex="periodic z: expected 0 or 1, got '3'" ;;
missing_line)     head -n 30 "$base" > "$bad"; line=31; regex="end time \(tmax\): expected a real number, got end of file" ;;
truncated_value)  line=31; head -n 30 "$base" > "$bad"; printf '3.0' >> "$bad"; line=31; regex="output interval \(out\): expected a real number, got end of file" ;;
empty_file)       line=1;  : > "$bad"; regex="start option \(i_restartRun\): expected an integer, got end of file" ;;
zero_spacing)     line=18; edit 18 "0.0,0.03  spacing"; regex="spacing dx: expected a number > 0, got '0'" ;;
negative_spacing) line=18; edit 18 "0.03,-0.03  spacing"; regex="spacing dz: expected a number > 0, got '-0.03'" ;;
fill_outside_box) line=28; edit 28 "5.0,6.0  fill x"; regex="fill XMin, XMax: expected a range that overlaps the box \[0, 4\], got '5, 6'" ;;
fill_below_box)   line=29; edit 29 "-2.0,-1.0  fill z"; regex="fill ZMin, ZMax: expected a range that overlaps the box" ;;
box_too_small)    line=18; edit 18 "3.0,0.03  spacing"; regex="spacing dx: expected at most half the box length 4, got '3': the box is too small for one particle" ;;
negative_box)     line=17; edit 17 "-4.0,4.0"; regex="domain length LX: expected a number > 0, got '-4'" ;;
nan_value)        line=8;  edit 8 "NaN  alpha"; regex="viscosity value: expected a finite number, got 'nan'" ;;
riemann_artificial) line=37; edit 37 "1  riemann"; regex="Riemann solver \(iRiemannSolver\): expected 0: a Riemann solver cannot be combined with artificial viscosity" ;;
paddle_word)      box_paddle "big amplitude"; line=29; regex="wave amplitude: expected a real number, got 'big'" ;;
paddle_file_missing) box_file_paddle "nosuch.dat"; line=24
    regex="the paddle motion file 'nosuch.dat' not found in the current directory nor in $work" ;;
paddle_file_truncated) box_file_paddle "motion.dat"; printf '0.0 0.5\n' > "$work/motion.dat"
    at="$work/motion.dat:2: "; regex="paddle u: expected a real number, got end of file" ;;
paddle_file_word) box_file_paddle "motion.dat"; printf '0.0 0.5 0.0\n0.1 half 0.0\n' > "$work/motion.dat"
    at="$work/motion.dat:2: "; regex="paddle x: expected a real number, got 'half'" ;;
body_word)        box_body "wide,0.2  size" "1.0"; line=27; regex="body width: expected a real number, got 'wide'" ;;
body_zero_size)   box_body "0.0,0.2  size" "1.0"; line=27; regex="body width: expected a number > 0, got '0'" ;;
body_negative_density) box_body "0.2,0.2  size" "-1.0  weight"; line=28; regex="body specific weight: expected a number > 0, got '-1'" ;;
external_missing) external; line=15
    regex="the external geometry's particle file 'INI_POS_VEL' not found in the current directory nor in $work" ;;
external_truncated) external; printf '10 4 2\n0.1 0.1\n1\n0 0 0 0\n0.1 0 0 0\n0.2 0 0 0\n' > "$work/INI_POS_VEL"
    at="$work/INI_POS_VEL:1: "; regex="np: expected 10 particle records \(x, z, u, w\), found 3" ;;
external_word) external; printf '3 2 2\n0.1 0.1\n1\n0 0 0 0\n0.1 abc 0 0\n0.2 0.1 0 0\n' > "$work/INI_POS_VEL"
    at="$work/INI_POS_VEL:5: "; regex="particle z: expected a real number, got 'abc'" ;;
*) echo "unknown error case $name"; exit 1 ;;
esac

mkdir "$work/out"
# a file from an earlier run must survive a refused run untouched
echo "earlier run" > "$work/out/INDAT"
# from inside the output directory: a file the case uses by name is then
# found only beside the case file
(cd "$work/out" && "$sphgen" -q -o "$work/out" "$bad") > "$work/stdout" 2> "$work/stderr"
rc=$?
msg=$(cat "$work/stderr")
echo "sphgen said: $msg"
fail=0
[ $rc -eq 2 ] || { echo "FAIL: exit status $rc, want 2"; fail=1; }
[ -n "$at" ] || at="$bad:$line: "
grep -qF -- "$at" "$work/stderr" || { echo "FAIL: message does not name ${at% }"; fail=1; }
grep -qE -- "$regex" "$work/stderr" || { echo "FAIL: message does not match /$regex/"; fail=1; }
left=$(ls -A "$work/out" | grep -v '^INDAT$')
[ -z "$left" ] || { echo "FAIL: files left behind: $left"; fail=1; }
[ "$(cat "$work/out/INDAT")" = "earlier run" ] || { echo "FAIL: an existing INDAT was changed"; fail=1; }
[ $fail -eq 0 ] && echo "ok"
exit $fail
