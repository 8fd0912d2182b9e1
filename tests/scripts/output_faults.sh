#!/usr/bin/env bash
# output_faults.sh SPHGEN SPHSOLVE SPHCOMPARE CASEFILE [POINTS [LIMITS]]: output that cannot be
# written stops the run with exit 1, naming the file and the cause, and
# leaves no partial file: a file-size limit (ulimit -f) and a full disk (a
# small tmpfs, in a private mount namespace) hit at several points, then the
# run resumed once there is room gives the files of an uninterrupted run; a
# read-only file system and a directory the user may not write to stop the
# run before it writes anything. POINTS: the kB left on the full disk, one
# run each (default "0 400 1000"); LIMITS: the file-size limits in kB
# (default "300 700": RESUME.bin hit at the start, PART.h5 later). The
# sanitizer pass takes one of each: each fault's path once.
set -u
sphgen=$1 sphsolve=$2 sphcompare=$3 input=$4 points=${5:-0 400 1000} limits=${6:-300 700}
here=$(cd "$(dirname "$0")" && pwd)
fail=0

# what a failed run must leave: no temporaries, every PART file whole, DT
# and ENERGY ending with a whole line; and the message naming file and cause
after_failure() { # DIR LABEL ERRFILE REGEX
    local f
    ls -a "$1" | grep -E '^\..*\.tmp' && { echo "FAIL: $2: temporaries left"; fail=1; }
    for f in "$1"/PART_[0-9]*; do
        [ -e "$f" ] || continue
        cmp -s "$f" "$ref/$(basename "$f")" || { echo "FAIL: $2: $(basename "$f") is partial"; fail=1; }
    done
    for f in DT ENERGY; do
        [ ! -s "$1/$f" ] || [ "$(tail -c 1 "$1/$f" | od -An -c | tr -d ' ')" = '\n' ] ||
            { echo "FAIL: $2: $f ends inside a line"; fail=1; }
    done
    grep -qE "$4" "$3" || { echo "FAIL: $2: expected /$4/ in: $(cat "$3")"; fail=1; }
}
# the resumed run against the uninterrupted one
same_as_ref() { # DIR LABEL
    "$sphcompare" --bits "$ref" "$1" > "$work/bits" || { echo "FAIL: $2: $(cat "$work/bits")"; fail=1; }
    h5diff "$ref/PART.h5" "$1/PART.h5" > /dev/null 2>&1 || { echo "FAIL: $2: PART.h5 differs"; fail=1; }
}

if [ "${1:-}" = --disk ]; then
    # inside the mount namespace: LEFT_KB ...; $work, $ref come from the caller.
    # The run is paused inside the write of PART_0002 (the test hook), the
    # disk is filled up to LEFT_KB kB, and the run goes on into it.
    shift
    sphgen=$1 sphsolve=$2 sphcompare=$3 work=$4 ref=$5
    shift 5
    disk=$work/disk
    mkdir -p "$disk"
    mount -t tmpfs -o size=64m tmpfs "$disk" || { echo "FAIL: mount tmpfs"; exit 1; }
    for left in "$@"; do
        rm -rf "$disk/run" && cp -r "$work/gen" "$disk/run"
        SPH_TEST_PAUSE_WRITE=PART_0002 "$sphsolve" -q --output legacy,hdf5 "$disk/run" 2> "$work/err" &
        pid=$!
        for ((k = 0; k < 2400; k++)); do
            [ -e "$disk/run/PART_0002.paused" ] && break
            sleep 0.05
        done
        avail=$(df --output=avail -k "$disk" | tail -n 1)
        fallocate -l $(((avail - left) * 1024)) "$disk/filler" || { echo "FAIL: fallocate"; fail=1; }
        rm -f "$disk/run/PART_0002.paused"
        wait $pid
        rc=$?
        if [ $rc -ne 1 ]; then
            echo "FAIL: full disk ($left kB left): exit $rc, want 1: $(cat "$work/err")"; fail=1
        else
            after_failure "$disk/run" "full disk ($left kB left)" "$work/err" \
                "$disk/run/[A-Za-z_0-9.]+: .*(No space left on device|no room for snapshot)"
            echo "full disk ($left kB left): $(head -n 1 "$work/err")"
        fi
        rm "$disk/filler"
        "$sphsolve" -q --resume "$disk/run" || { echo "FAIL: full disk ($left kB left): the resume exited $?"; fail=1; }
        same_as_ref "$disk/run" "full disk ($left kB left), resumed"
    done
    # a read-only file system: nothing can be written, nothing is
    rm -rf "$disk/run" && cp -r "$work/gen" "$disk/run"
    mount -o remount,ro "$disk"
    "$sphsolve" -q "$disk/run" 2> "$work/err"
    rc=$?
    [ $rc -eq 1 ] || { echo "FAIL: read-only: exit $rc, want 1"; fail=1; }
    grep -q "$disk/run/sph.out: cannot write: Read-only file system" "$work/err" ||
        { echo "FAIL: read-only: $(cat "$work/err")"; fail=1; }
    umount "$disk"
    exit $fail
fi

command -v h5diff > /dev/null || { echo "SKIP: h5diff not installed (Debian: hdf5-tools)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
(mkdir "$work/gen" && cd "$work/gen" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
sed -i "31s/.*/0.1/" "$work/gen/INDAT"
ref=$work/ref
cp -r "$work/gen" "$ref"
"$sphsolve" -q --output legacy,hdf5 "$ref" || { echo "FAIL: the uninterrupted run exited $?"; exit 1; }

# a file-size limit, hit by RESUME.bin (at the start) or by PART.h5
for kb in $limits; do
    rm -rf "$work/run" && cp -r "$work/gen" "$work/run"
    (ulimit -f $kb; exec "$sphsolve" -q --output legacy,hdf5 "$work/run") 2> "$work/err"
    rc=$?
    [ $rc -eq 1 ] || { echo "FAIL: ulimit -f $kb: exit $rc, want 1"; fail=1; continue; }
    after_failure "$work/run" "ulimit -f $kb" "$work/err" \
        "$work/run/[A-Za-z_0-9.]+: .*(File too large|no room for snapshot)"
    echo "ulimit -f $kb: $(head -n 1 "$work/err")"
    "$sphsolve" -q --resume --output legacy,hdf5 "$work/run" ||
        { echo "FAIL: ulimit -f $kb: the resume exited $?"; fail=1; }
    same_as_ref "$work/run" "ulimit -f $kb, resumed"
done

# a line of DT that reaches the file-size limit is cut back off: a legacy
# restart appends to a DT grown (here: padded) to 30 bytes below the limit
rm -rf "$work/run" && cp -r "$work/gen" "$work/run"
sed -i "31s/.*/0.05/" "$work/run/INDAT"
"$sphsolve" -q "$work/run" || { echo "FAIL: the run before the restart exited $?"; fail=1; }
sed -i -e "31s/.*/0.1/" -e "37s/.*/           1/" "$work/run/INDAT"
limit=1000
pad="   0.00000000       0.00000000       0.00000000       0.00000000    "
short=$((limit * 1024 - 30 - 100 - $(stat -c %s "$work/run/DT")))
[ "$short" -gt 0 ] && yes "$pad" | head -n $(((short + ${#pad}) / (${#pad} + 1))) >> "$work/run/DT"
head -c $((limit * 1024 - 30 - $(stat -c %s "$work/run/DT") - 1)) /dev/zero | tr '\0' ' ' >> "$work/run/DT"
echo >> "$work/run/DT"
before=$(stat -c %s "$work/run/DT")
(ulimit -f $limit; exec "$sphsolve" -q "$work/run") 2> "$work/err"
rc=$?
[ $rc -eq 1 ] || { echo "FAIL: DT at the limit: exit $rc, want 1"; fail=1; }
grep -q "$work/run/DT: write error: File too large" "$work/err" || { echo "FAIL: DT at the limit: $(cat "$work/err")"; fail=1; }
[ "$(stat -c %s "$work/run/DT")" -eq "$before" ] ||
    { echo "FAIL: DT at the limit: $before bytes before, $(stat -c %s "$work/run/DT") after"; fail=1; }
echo "DT at the limit: $(head -n 1 "$work/err"); DT kept its $before bytes"

# a directory this user may not write to (as root: run as nobody)
rm -rf "$work/run" && cp -r "$work/gen" "$work/run"
chmod 555 "$work/run"
as_user=()
[ "$(id -u)" -eq 0 ] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
"${as_user[@]}" "$sphsolve" -q "$work/run" 2> "$work/err"
rc=$?
chmod 755 "$work/run"
[ $rc -eq 1 ] || { echo "FAIL: unwritable directory: exit $rc, want 1"; fail=1; }
grep -q "$work/run/sph.out: cannot write: Permission denied" "$work/err" ||
    { echo "FAIL: unwritable directory: $(cat "$work/err")"; fail=1; }
[ "$(ls "$work/run" | wc -l)" -eq "$(ls "$work/gen" | wc -l)" ] ||
    { echo "FAIL: unwritable directory: files appeared"; fail=1; }

# a full disk, at several points, and a read-only file system, in a mount
# namespace of their own (root, or a user namespace)
ns=(unshare -m)
[ "$(id -u)" -eq 0 ] || ns=(unshare -r -m)
if ! "${ns[@]}" true 2> /dev/null; then
    echo "SKIP: cannot make a mount namespace ('${ns[*]}') for the full-disk test"
    exit 77
fi
"${ns[@]}" bash "$here/output_faults.sh" --disk "$sphgen" "$sphsolve" "$sphcompare" "$work" "$ref" \
    $points || fail=1
[ $fail -eq 0 ] && echo "ok: file-size limit, full disk, read-only and unwritable directories"
exit $fail
