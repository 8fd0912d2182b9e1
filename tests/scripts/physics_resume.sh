#!/usr/bin/env bash
# physics_resume.sh SPHGEN SPHSOLVE CASEFILE [MODERN_YAML]: --resume refuses
# a run whose PHYSICS changed since it started (exit 2, naming PHYSICS and
# the snapshot): another member, the file removed, the file added to a run
# of the legacy numerics; the unchanged file resumes. With MODERN_YAML (a
# case with mDBC), a short run of it: the mirrored velocities the fluid
# sees at the wall stay out of the files (every boundary particle of every
# PART at rest, as the case starts it), the wall's densities at least rho0,
# and the run resumes.
set -u
sphgen=$1 sphsolve=$2 input=$3 modern=${4:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
mkdir "$work/run" && (cd "$work/run" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
sed -i '31s/.*/   0.06/' "$work/run/INDAT"
cp -r "$work/run" "$work/legacy"
printf 'version = 1\ndensity_diffusion = fourtakas\n' > "$work/run/PHYSICS"
"$sphsolve" -q "$work/run" || { echo "FAIL: the run exited with $?"; exit 1; }
"$sphsolve" -q "$work/legacy" || { echo "FAIL: the legacy run exited with $?"; exit 1; }
# expect DIR REGEX: --resume exits 2 with the message
expect() {
    "$sphsolve" -q --resume "$1" 2> "$work/err"
    local rc=$?
    [ $rc -eq 2 ] && grep -qE -- "$2" "$work/err" ||
        { echo "FAIL: $3: exit $rc, $(cat "$work/err")"; fail=1; }
}
printf 'version = 1\ndensity_diffusion = molteni\n' > "$work/run/PHYSICS"
expect "$work/run" "/PHYSICS: the physics options differ from those the run started with \(kept in .*/RESUME.bin\): --resume" "another member"
rm "$work/run/PHYSICS"
expect "$work/run" "/PHYSICS: the physics options differ from those the run started with \(kept in .*/RESUME.bin\): --resume" "PHYSICS removed"
printf 'version = 1\ndensity_diffusion = molteni\n' > "$work/legacy/PHYSICS"
expect "$work/legacy" "\(kept in .*/RESUME.bin\): it started with none" "PHYSICS added"
# the same settings spelt otherwise (a comment, the default delta) resume
printf '# again\nversion = 1\ndensity_diffusion = fourtakas\ndensity_diffusion_delta = 0.1\n' > "$work/run/PHYSICS"
"$sphsolve" -q --resume "$work/run" || { echo "FAIL: the unchanged physics did not resume: exit $?"; fail=1; }
if [ -n "$modern" ]; then
    mkdir "$work/modern"
    "$sphgen" -q -o "$work/modern" "$modern" || { echo "FAIL: sphgen $modern"; exit 1; }
    grep -q '^mdbc = ' "$work/modern/PHYSICS" || { echo "FAIL: $modern has no mdbc"; exit 1; }
    sed -i '31s/.*/   0.07/' "$work/modern/INDAT"
    "$sphsolve" -q "$work/modern" || { echo "FAIL: the mDBC run exited with $?"; fail=1; }
    nb=$(sed -n 27p "$work/modern/INDAT" | tr -d ' ')
    parts=$(ls "$work/modern" | grep -c '^PART_')
    [ "$parts" -ge 3 ] || { echo "FAIL: the mDBC run wrote $parts PART files"; fail=1; }
    for f in "$work/modern"/PART_*; do
        awk -v nb="$nb" -v f="$(basename "$f")" 'NR <= nb && ($3 + 0 != 0 || $4 + 0 != 0 || $5 + 0 < 1000) {
            print "FAIL: " f ": boundary particle " NR " has u = " $3 ", w = " $4 ", rho = " $5; bad = 1; exit }
            END { exit bad }' "$f" || fail=1
    done
    "$sphsolve" -q --resume "$work/modern" || { echo "FAIL: the mDBC run did not resume: exit $?"; fail=1; }
fi
[ $fail -eq 0 ] && echo "ok: a changed PHYSICS is refused, the same one resumes"
exit $fail
