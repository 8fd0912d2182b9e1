#!/usr/bin/env bash
# triage.sh FUZZER INPUT FOREIGN: runs INPUT through the harness once and
# says whose failure it is. Prints one word and the report:
#   clean    - the input runs without a report (e.g. a leak now suppressed)
#   foreign  - the failure is inside a library matching the regex FOREIGN
#              (e.g. libhdf5): the first frame of the report that is neither
#              the sanitizers' nor libFuzzer's nor libc's is in it, and so is
#              the first such frame of where the bad memory was allocated,
#              freed or lies on the stack, when the report says
#   ours     - anything else (a crash in our code, or in a library on our
#              memory: a buffer we passed too small)
# Exit status 0 for clean and foreign, 1 for ours.
set -u
fuzzer=$1 input=$2 foreign=$3
# the same environment as run_fuzz.sh
export LSAN_OPTIONS="suppressions=$(dirname "$0")/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export ASAN_OPTIONS="allocator_may_return_null=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
report=$(timeout 60 "$fuzzer" -timeout=10 -rss_limit_mb=2048 "$input" 2>&1)
rc=$?
# An out-of-memory report from the resident-size watchdog has no stack:
# again with a malloc limit below it, which reports the allocation's stack
if [ $rc -ne 0 ] && printf '%s' "$report" | grep -q "out-of-memory (used:" &&
    ! printf '%s' "$report" | grep -q "in malloc"; then
    report=$(timeout 60 "$fuzzer" -timeout=10 -rss_limit_mb=4096 -malloc_limit_mb=1024 "$input" 2>&1)
    rc=$?
fi
if [ $rc -eq 0 ]; then
    echo clean
    exit 0
fi
# frames: "#N 0xADDR in FUNC FILE:LINE" or "#N 0xADDR (MODULE+0xOFF)"; one
# verdict per section (the failure, then each "allocated/freed/stack" part)
verdict=$(printf '%s\n' "$report" | awk -v foreign="$foreign" '
    function meaningful(line) {
        if (line !~ /^ *#[0-9]+ 0x/) return 0
        if (line ~ /libc\.so|ld-linux|libstdc\+\+|libgcc_s|libm\.so/) return 0
        if (line ~ /in (__sanitizer|__asan|__lsan|__ubsan|__interceptor|fuzzer::|malloc|calloc|realloc|free|abort|raise)[ (]/) return 0
        if (line ~ /\.so[.0-9]*\+0x/) return 1   # a shared library, without symbols
        if (line ~ / \/[^ ]*:[0-9]+/) return 1     # a source location
        return 0
    }
    /allocated by thread|freed by thread|located in stack of thread/ { need = 1; next }
    need && meaningful($0) {
        need = 0
        if ($0 ~ foreign) nf++; else no++
    }
    !started && meaningful($0) {
        started = 1
        if ($0 ~ foreign) nf++; else no++
    }
    END { print (started && no == 0) ? "foreign" : "ours" }')
echo "$verdict"
printf '%s\n' "$report" | grep -v "^INFO:\|^\*\*\*\|^Running:\|^Executed" | head -n 40
[ "$verdict" = foreign ]
