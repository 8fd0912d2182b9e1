#!/usr/bin/env bash
# run_fuzz.sh [--foreign REGEX] FUZZER SECONDS MAXLEN SEED... : runs a libFuzzer harness for
# SECONDS from the seeds and fails on any crash, leak, UB report, timeout or
# out-of-memory. Each SEED is a file, a folder (its files) or a glob pattern;
# those that match nothing (no ../shared/legacy) are left out. Seeds are read
# where they are (-seed_inputs); new inputs go to a scratch corpus that is
# thrown away. What a failing run found is kept in
# $SPH_FUZZ_ARTIFACTS (default: ./fuzz-artifacts) and its bytes are shown.
# Extra libFuzzer options: $SPH_FUZZ_FLAGS. For a campaign: $SPH_FUZZ_CORPUS
# keeps the corpus in that folder (created), $SPH_FUZZ_LOG keeps the log,
# and $SPH_FUZZ_CPU_SECONDS stops the fuzzer (gracefully, SIGUSR1) once it
# and its children have used that much CPU time: on a shared machine a fixed
# wall time gives no fixed amount of fuzzing (SECONDS is then a limit).
# --foreign REGEX: failures inside a library that matches (libhdf5, which is
# not ours and fails on many malformed files) do not count: the fuzzer runs
# in fork mode, going on after each failure, and triage.sh sorts what it
# kept; those inputs are kept too, in the artifacts folder's foreign/.
set -u
foreign=
if [ "${1:-}" = --foreign ]; then
    foreign=$2
    shift 2
fi
fuzzer=$1 secs=$2 maxlen=$3
shift 3
name=$(basename "$fuzzer")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shopt -s nullglob

seeds=()
for pattern in "$@"; do
    for f in $pattern; do
        if [ -d "$f" ]; then
            for g in "$f"/*; do [ -f "$g" ] && seeds+=("$g"); done
        elif [ -f "$f" ]; then
            seeds+=("$f")
        fi
    done
done
# libFuzzer splits the list at commas
for f in "${seeds[@]}"; do
    case $f in *,*) echo "FAIL: a seed path with a comma: $f"; exit 1 ;; esac
done
opts=()
[ -n "$foreign" ] && opts+=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
if [ ${#seeds[@]} -gt 0 ]; then
    (IFS=,; printf '%s' "${seeds[*]}") > "$work/seeds"
    opts+=("-seed_inputs=@$work/seeds")
fi
echo "$name: ${#seeds[@]} seed files, ${secs} s, inputs up to $maxlen bytes"

corpus=${SPH_FUZZ_CORPUS:-$work/corpus}
mkdir -p "$corpus" "$work/artifacts" || exit 1
export LSAN_OPTIONS="suppressions=$(dirname "$0")/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# an allocation too large for ASan returns NULL instead of aborting: libhdf5
# tries some on malformed files and copes; our readers report "out of
# memory", which fuzz_readers.c counts as a bug
export ASAN_OPTIONS="allocator_may_return_null=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# one input may take at most 10 s (a hang is a bug); 2 GB in all
# shellcheck disable=SC2086
"$fuzzer" "${opts[@]}" -max_total_time="$secs" -max_len="$maxlen" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
    ${SPH_FUZZ_FLAGS:-} "$corpus" > "$work/log" 2>&1 &
pid=$!
if [ -n "${SPH_FUZZ_CPU_SECONDS:-}" ]; then
    tck=$(getconf CLK_TCK)
    while kill -0 $pid 2> /dev/null; do
        # utime, stime, and those of the children waited for (fork mode)
        cpu=$(awk -v t="$tck" '{print int(($14 + $15 + $16 + $17) / t)}' /proc/$pid/stat 2> /dev/null)
        if [ "${cpu:-0}" -ge "$SPH_FUZZ_CPU_SECONDS" ]; then
            echo "$name: $cpu CPU seconds used: stopping"
            kill -USR1 $pid
            break
        fi
        sleep 5
    done
fi
wait $pid
rc=$?
[ -n "${SPH_FUZZ_LOG:-}" ] && cp "$work/log" "$SPH_FUZZ_LOG"

keep=${SPH_FUZZ_ARTIFACTS:-$PWD/fuzz-artifacts}/$name
ours=()
nforeign=0
for a in "$work"/artifacts/*; do
    if [ -z "$foreign" ]; then
        ours+=("$a")
        continue
    fi
    verdict=$(bash "$(dirname "$0")/triage.sh" "$fuzzer" "$a" "$foreign" | head -n 1)
    case $verdict in
        clean) ;;
        foreign) mkdir -p "$keep/foreign" && cp "$a" "$keep/foreign/" && nforeign=$((nforeign + 1)) ;;
        *) ours+=("$a") ;;
    esac
done
# fork mode exits with the code of the last failure it went on past
ran=$(grep -c "stat::number_of_executed_units\|^INFO: exiting: [0-9]* time:" "$work/log")
if [ ${#ours[@]} -gt 0 ] || [ "$ran" -eq 0 ] || { [ -z "$foreign" ] && [ $rc -ne 0 ]; }; then
    echo "FAIL: $name exited $rc"
    tail -n 60 "$work/log"
    mkdir -p "$keep"
    for a in "${ours[@]}"; do
        cp "$a" "$keep/"
        echo "--- $keep/$(basename "$a") ($(wc -c < "$a") bytes):"
        [ -n "$foreign" ] && bash "$(dirname "$0")/triage.sh" "$fuzzer" "$a" "$foreign"
        od -A d -c "$a" | head -n 20
    done
    cp "$work/log" "$keep/log"
    exit 1
fi
[ $nforeign -gt 0 ] && echo "$nforeign failure(s) inside $foreign (not ours), inputs kept in $keep/foreign"
# the figures: executions, coverage, corpus
grep -E "^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::peak_rss_mb" "$work/log"
[ -n "$foreign" ] && grep -E "^#[0-9]+: cov:" "$work/log" | tail -n 1
echo "corpus: $(ls "$corpus" | wc -l) inputs in $corpus"
echo ok
