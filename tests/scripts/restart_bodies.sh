#!/usr/bin/env bash
# restart_bodies.sh SPHGEN SPHSOLVE SPHCOMPARE CASEFILE T1 T2 MAXDEV CENTRE
# The legacy restart of a run with floating bodies: a run stopped at T1 and
# continued with i_restartRun = 1 (RESTART, its PART_nnnn and the bodies'
# Floating_Bodies.RESTART) to T2 lands near the uninterrupted run to T2:
# particles within MAXDEV dx, body centres within CENTRE m (a legacy restart
# is not exact: RESTART keeps 8 digits of dt, the thermal energies and the
# reconstruction's gradients start afresh; T1 must end the run right at a
# PART output, for the bodies' last state to be that output's). Without
# Floating_Bodies.RESTART the restart is refused, naming the file; after a
# run that went on past its last PART file it is said that the bodies
# start from a later state (the legacy's Floating_Bodies.RESTART is the
# last output's, EPART's).
set -u
sphgen=$1 sphsolve=$2 sphcompare=$3 input=$4 t1=$5 t2=$6 maxdev=$7 centre=$8
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
die() { echo "FAIL: $*"; exit 1; }
(mkdir "$work/gen" && cd "$work/gen" && "$sphgen" -q "$input") || die "sphgen"
set_line() { awk -v n="$2" -v t="$3" 'NR == n { print t; next } { print }' "$1/INDAT" > "$1/.x" && mv "$1/.x" "$1/INDAT"; }
cp -r "$work/gen" "$work/ref" && cp -r "$work/gen" "$work/rs" && cp -r "$work/gen" "$work/late"
set_line "$work/ref" 31 "$t2"
set_line "$work/rs" 31 "$t1"
"$sphsolve" -q "$work/ref" || die "the uninterrupted run exited with $?"
"$sphsolve" -q "$work/rs" || die "the run to $t1 s exited with $?"
grep -q '^ *1$' <(head -n 1 "$work/rs/Floating_Bodies.RESTART") || die "the run wrote no bodies' state"
set_line "$work/rs" 31 "$t2"
set_line "$work/rs" 37 "           1"
"$sphsolve" --check -v "$work/rs" | grep -qE "i_restartRun +1 " || die "INDAT line 37 is not i_restartRun"
# without the bodies' state the restart is refused
cp -r "$work/rs" "$work/nobodies" && rm "$work/nobodies/Floating_Bodies.RESTART"
"$sphsolve" -q "$work/nobodies" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] && grep -q "Floating_Bodies.RESTART" "$work/err" ||
    die "a restart without Floating_Bodies.RESTART: exit $rc, $(cat "$work/err")"
"$sphsolve" -q "$work/rs" || die "the restart exited with $?"
"$sphcompare" --parts-only "$work/ref" "$work/rs" --max-dev "$maxdev" --body-centre "$centre" > "$work/cmp" ||
    die "the restarted run is not near the uninterrupted one: $(tail -n 4 "$work/cmp")"
# a run that went on after its last PART file: the restart says so
set_line "$work/late" 31 "$(awk -v t="$t1" 'BEGIN { print t + 0.02 }')"
"$sphsolve" -q "$work/late" || die "the run past $t1 s exited with $?"
set_line "$work/late" 31 "$t2"
set_line "$work/late" 37 "           1"
"$sphsolve" --check "$work/late" 2> "$work/late.err" > /dev/null || die "--check of the late restart failed"
grep -q "holds the bodies as the earlier run ended" "$work/late.err" ||
    die "no warning for a restart whose bodies' state is the run's end: $(cat "$work/late.err")"
echo "ok: restarted at $t1 s to $t2 s: $(tail -n 3 "$work/cmp" | head -n 2 | tr '\n' ' ')"
