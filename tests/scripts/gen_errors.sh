#!/usr/bin/env bash
# gen_errors.sh SPHGEN BASECASE NAME
# Bad input, one kind per NAME: BASECASE (our Case1) is edited at one line,
# and sphgen must exit 2 with "FILE:LINE: <field>: expected <what>, got
# '<text>'" (or "... is not supported yet"), leaving no file behind and not
# touching files that were already there.
set -u
sphgen=$1 base=$2 name=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bad="$work/$name.txt"

# edit LINE TEXT: replace line LINE of the base case by TEXT
edit() { awk -v n="$1" -v t="$2" 'NR == n { print t; next } { print }' "$base" > "$bad"; }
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
unsupported_external)
    # an external geometry has no geometry records: options, then the times
    { head -n 14 "$base"; echo "3  external geometry"; tail -n +31 "$base"; } > "$bad"
    line=15; regex="external \(complex\) geometry is not supported yet" ;;
unsupported_wavemaker)
    awk 'NR == 23 { print "1  wavemaker"; print "1  piston"; print "0.5  x"; print "0.0,1.0  z"; print "0.0  t"; print "1  nfreq"; print "0.05  amplitude"; print "1.0 period"; print "0 phase"; print "0 tinit"; print "0  another"; next } { print }' "$base" > "$bad"
    line=24; regex="a paddle wavemaker is not supported yet" ;;
unsupported_body)
    awk 'NR == 25 { print "1  body"; print "1  square"; print "0.2,0.2"; print "1.0"; print "2.0,1.0"; print "0,0"; print "0,0"; print "0,0"; print "0.2"; print "0  another"; next } { print }' "$base" > "$bad"
    line=26; regex="a floating body is not supported yet" ;;
*) echo "unknown error case $name"; exit 1 ;;
esac

mkdir "$work/out"
# a file from an earlier run must survive a refused run untouched
echo "earlier run" > "$work/out/INDAT"
"$sphgen" -q -o "$work/out" "$bad" > "$work/stdout" 2> "$work/stderr"
rc=$?
msg=$(cat "$work/stderr")
echo "sphgen said: $msg"
fail=0
[ $rc -eq 2 ] || { echo "FAIL: exit status $rc, want 2"; fail=1; }
grep -qF -- "$bad:$line: " "$work/stderr" || { echo "FAIL: message does not name $bad:$line"; fail=1; }
grep -qE -- "$regex" "$work/stderr" || { echo "FAIL: message does not match /$regex/"; fail=1; }
left=$(ls -A "$work/out" | grep -v '^INDAT$')
[ -z "$left" ] || { echo "FAIL: files left behind: $left"; fail=1; }
[ "$(cat "$work/out/INDAT")" = "earlier run" ] || { echo "FAIL: an existing INDAT was changed"; fail=1; }
[ $fail -eq 0 ] && echo "ok"
exit $fail
