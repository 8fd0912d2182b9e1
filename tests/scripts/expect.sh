# Sourced by the command-line tests. Needs $work (a scratch directory) and
# $fail (0 so far). expect RC CMD...: runs CMD, keeps its output in
# $work/out and $work/err, and fails the test unless it exits RC.
expect() {
    local want=$1; shift
    "$@" > "$work/out" 2> "$work/err"
    local rc=$?
    [ $rc -eq $want ] || { echo "FAIL: '$*' exited $rc, want $want"; cat "$work/err"; fail=1; }
}
