#!/usr/bin/env bash
# resume_kill.sh SPHGEN SPHSOLVE SPHCOMPARE CASEFILE TMAX: a run killed with
# SIGKILL at three moments (while it computes, inside a PART file write,
# inside the write of its resume snapshot), resumed each time with
# `sphsolve --resume`, finishes with the files of an uninterrupted run, byte
# for byte: every PART file, DT, ENERGY, EPART, RESTART, PART.xmf, and the
# datasets and attributes of PART.h5 (h5diff). After each kill every output
# file is complete or absent, and a second sphsolve in the directory is
# refused while the first runs.
set -u
sphgen=$1 sphsolve=$2 sphcompare=$3 input=$4 tmax=$5
command -v h5diff > /dev/null || { echo "SKIP: h5diff not installed (Debian: hdf5-tools)"; exit 77; }
work=$(mktemp -d)
pids=()
trap 'kill -9 "${pids[@]}" 2> /dev/null; rm -rf "$work"' EXIT
fail=0
die() { echo "FAIL: $*"; exit 1; }
(cd "$work" && mkdir gen && cd gen && "$sphgen" -q "$input") || die "sphgen"
sed -i "31s/.*/$tmax/" "$work/gen/INDAT"
cp -r "$work/gen" "$work/ref" && cp -r "$work/gen" "$work/run"
"$sphsolve" -q --output legacy,hdf5 "$work/ref" || die "the uninterrupted run exited with $?"

# wait_for FILE: up to 120 s
wait_for() {
    local k
    for ((k = 0; k < 2400; k++)); do
        [ -e "$1" ] && return 0
        sleep 0.05
    done
    die "$1 did not appear"
}
# after a kill: what is there is whole (PART files as the uninterrupted
# run's; DT and ENERGY end with a whole line), and the run had not finished
check_after_kill() {
    local f
    [ -e "$work/run/EPART" ] && die "$1: the run had finished before the kill"
    for f in "$work/run"/PART_[0-9]*; do
        [ -e "$f" ] || continue
        cmp -s "$f" "$work/ref/$(basename "$f")" ||
            { echo "FAIL: $1: $(basename "$f") is not whole after the kill"; fail=1; }
    done
    for f in DT ENERGY; do
        [ "$(tail -c 1 "$work/run/$f" | od -An -c | tr -d ' ')" = '\n' ] ||
            { echo "FAIL: $1: $f ends inside a line"; fail=1; }
    done
}
kill_now() { kill -9 "$1"; wait "$1" 2> /dev/null; }

# 1. while it computes: after PART_0003
"$sphsolve" -q --output legacy,hdf5 "$work/run" & pids+=($!)
wait_for "$work/run/PART_0003"
kill_now "${pids[-1]}"
check_after_kill "kill 1 (computing)"

# 2. inside the write of PART_0008 (the test hook pauses it half-way)
SPH_TEST_PAUSE_WRITE=PART_0008 "$sphsolve" -q --resume "$work/run" & pids+=($!)
wait_for "$work/run/PART_0008.paused"
ls -a "$work/run" | grep -q '^\.PART_0008\.tmp' || { echo "FAIL: kill 2: no temporary of PART_0008"; fail=1; }
# (meanwhile a second sphsolve in the same directory is refused)
"$sphsolve" -q --resume "$work/run" 2> "$work/err2"
rc=$?
[ $rc -eq 1 ] && grep -q "another sphsolve is running in this directory" "$work/err2" ||
    { echo "FAIL: a second sphsolve in the directory: exit $rc, $(cat "$work/err2")"; fail=1; }
kill_now "${pids[-1]}"
rm "$work/run/PART_0008.paused"
[ -e "$work/run/PART_0008" ] && { echo "FAIL: kill 2: PART_0008 exists after a kill inside its write"; fail=1; }
check_after_kill "kill 2 (inside PART_0008)"

# 3. inside the write of the resume snapshot (the first one this resume writes)
SPH_TEST_PAUSE_WRITE=RESUME.bin "$sphsolve" -q --resume "$work/run" & pids+=($!)
wait_for "$work/run/RESUME.bin.paused"
kill_now "${pids[-1]}"
rm "$work/run/RESUME.bin.paused"
check_after_kill "kill 3 (inside RESUME.bin)"

# resumed to the end, on 2 threads (results do not depend on the count)
"$sphsolve" -q --resume -t 2 "$work/run" || die "the last resume exited with $?"

# the finished files: the same set, and the same bytes
(cd "$work/ref" && ls -A) > "$work/ref.ls"
(cd "$work/run" && ls -A) > "$work/run.ls"
diff "$work/ref.ls" "$work/run.ls" > /dev/null ||
    { echo "FAIL: the directories differ (< uninterrupted, > resumed):"; diff "$work/ref.ls" "$work/run.ls"; fail=1; }
"$sphcompare" --bits "$work/ref" "$work/run" > "$work/bits" ||
    { echo "FAIL: $(cat "$work/bits")"; fail=1; }
cmp -s "$work/ref/PART.xmf" "$work/run/PART.xmf" || { echo "FAIL: PART.xmf differs"; fail=1; }
h5diff "$work/ref/PART.h5" "$work/run/PART.h5" > "$work/h5diff" 2>&1 ||
    { echo "FAIL: PART.h5 differs: $(head -n 5 "$work/h5diff")"; fail=1; }
nparts=$(ls "$work/ref" | grep -c '^PART_[0-9]')
[ $fail -eq 0 ] && echo "ok: killed 3 times, resumed: $(cat "$work/bits") ($nparts PART files), PART.h5 and PART.xmf identical"
exit $fail
