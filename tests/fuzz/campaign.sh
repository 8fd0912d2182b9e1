#!/usr/bin/env bash
# campaign.sh: the long fuzzing campaign of tests/fuzz/RESULTS.md, run by
# CPU time on a shared machine, resumable across sessions.
#
#   campaign.sh queue HARNESS[:CPU_SECONDS[:TAG]]...   append to the queue
#   campaign.sh stream BUILD_DIR NAME                  run queued harnesses
#   campaign.sh table HARNESS...                       RESULTS.md rows
#
# BUILD_DIR is a fuzzing build (CC=clang cmake -DSPH_FUZZ=ON
# -DSPH_FUZZ_SECONDS=7200: the wall limit only). Start one stream per core,
# each with its own build directory; they share the queue. A harness runs
# until it and its children have used CPU_SECONDS (1830 by default) of CPU
# time (run_fuzz.sh, SPH_FUZZ_CPU_SECONDS), from its kept corpus, so a run
# again later (TAG, e.g. .topup, .topup2) continues it; the table sums a
# harness's runs (untagged and .topup*). State: $SPH_CAMPAIGN_DIR (default
# /tmp/fuzzcamp: queue, corpora, artifacts) and $SPH_CAMPAIGN_LOGS (default
# /tmp/fuzzlogs: logs, CPU times, campaign.txt, the journal of starts and
# ends).
set -u
dir=${SPH_CAMPAIGN_DIR:-/tmp/fuzzcamp} logs=${SPH_CAMPAIGN_LOGS:-/tmp/fuzzlogs}
mkdir -p "$dir" "$logs"
stamp() { date -u +%FT%TZ; }
case ${1:-} in
queue)
    shift
    for h in "$@"; do
        IFS=: read -r r cpu tag <<< "$h"
        echo "$r ${cpu:-1830} ${tag:-}" >> "$dir/queue"
    done ;;
stream)
    build=$(cd "$2" && pwd) name=$3
    src=$(cd "$(dirname "$0")/../.." && pwd)
    TIMEFORMAT='%U %S %R'
    while :; do
        line=$(flock "$dir/queue.lock" sh -c "head -n 1 '$dir/queue'; sed -i 1d '$dir/queue'")
        [ -n "$line" ] || break
        read -r r cpu tag <<< "$line"
        mkdir -p "$dir/$r"
        if ! (cd "$build" && cmake --build . --target "fuzz_$r" sphgen sphsolve sphconvert -j1 > "$logs/$r$tag.build" 2>&1); then
            echo "$(stamp) build $r failed" >> "$logs/campaign.txt"
            continue
        fi
        echo "$(stamp) start $r$tag ($(git -C "$src" rev-parse --short HEAD)+, $name, cpu $cpu s)" >> "$logs/campaign.txt"
        { time (cd "$build" && SPH_FUZZ_CPU_SECONDS=$cpu SPH_FUZZ_LOG="$logs/$r$tag.log" \
            SPH_FUZZ_CORPUS="$dir/$r/corpus" SPH_FUZZ_ARTIFACTS="$dir/$r/artifacts" \
            ctest -R "^fuzz_$r\$" --output-on-failure > "$logs/$r$tag.ctest" 2>&1); } 2> "$logs/$r$tag.time"
        rc=$(grep -q "tests passed, 0 tests failed" "$logs/$r$tag.ctest" && echo 0 || echo 1)
        echo "$(stamp) end $r$tag ctest=$rc cpu(user sys wall)=$(cat "$logs/$r$tag.time")" >> "$logs/campaign.txt"
    done
    echo "$(stamp) $name done" >> "$logs/campaign.txt" ;;
table)
    shift
    cd "$logs" || exit 1
    for r in "$@"; do
        cpu=0 wall=0 ex=0 cov=- ft=- corp=- rss=0 runs=0 note=
        for log in "$r.log" "$r".topup*.log; do
            tag=${log#"$r"}; tag=${tag%.log}
            [ -f "$log" ] || continue
            runs=$((runs + 1))
            if [ -s "$r$tag.time" ]; then
                read -r u s w < "$r$tag.time"
            else # an early run by wall time: ctest's time only
                u=0 s=0 w=$(grep -oE "Passed +[0-9.]+ sec" "$r$tag.ctest" | grep -oE "[0-9.]+" | tail -n 1)
                note=" (CPU not recorded; wall shown)"
            fi
            cpu=$(awk -v a="$cpu" -v u="$u" -v s="$s" 'BEGIN { print a + u + s }')
            wall=$(awk -v a="$wall" -v w="${w:-0}" 'BEGIN { print a + w }')
            last=$(grep -E "^#[0-9]+:?[[:space:]].*cov: [0-9]+ ft:" "$log" | tail -n 1)
            [ -n "$last" ] || continue
            if grep -qE "^#[0-9]+: cov:" "$log"; then # fork mode
                e=$(echo "$last" | sed -E 's/^#([0-9]+):.*/\1/')
                corp=$(echo "$last" | sed -E 's/.*corp: ([0-9]+).*/\1/')
            else
                e=$(grep "stat::number_of_executed_units" "$log" | awk '{ print $2 }' | tail -n 1)
                [ -n "$e" ] || e=$(echo "$last" | sed -E 's/^#([0-9]+).*/\1/')
                corp=$(echo "$last" | sed -E 's/.*corp: ([0-9]+)\/([0-9]+[a-zA-Z]*).*/\1 (\2)/')
            fi
            ex=$((ex + e))
            cov=$(echo "$last" | sed -E 's/.*cov: ([0-9]+).*/\1/')
            ft=$(echo "$last" | sed -E 's/.*ft: ([0-9]+).*/\1/')
            m=$(grep "stat::peak_rss_mb" "$log" | awk '{ print $2 }' | tail -n 1)
            [ -n "$m" ] || m=$(echo "$last" | sed -nE 's/.*rss: ([0-9]+)Mb.*/\1/p')
            [ -n "$m" ] && [ "$m" -gt "$rss" ] && rss=$m
        done
        if [ $runs -eq 0 ]; then
            echo "| $r | - | - | - | - | - | - | - | not run yet |"
            continue
        fi
        printf '| %s | %.1f | %.1f | %s | %s | %s | %s | %s | %s%s |\n' "$r" \
            "$(awk -v c="$cpu" 'BEGIN { print c / 60 }')" "$(awk -v c="$wall" 'BEGIN { print c / 60 }')" \
            "$ex" "$cov" "$ft" "$corp" "$rss" "$runs" "$note"
    done ;;
*) sed -n '2,19p' "$0"; exit 2 ;;
esac
