#!/usr/bin/env bash
# ctest_all_ran.sh LOG: fails (exit 1) when the ctest output in LOG shows a
# test that was skipped or not run, or no summary line; .ci/run checks every
# ctest run with it, so a missing tool or reference cannot pass as a skip.
set -u
log=$1
[ -f "$log" ] || { echo "ctest_all_ran: $log: no such file"; exit 2; }
summary=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1)
[ -n "$summary" ] || { echo "ctest_all_ran: $log: no ctest summary line"; exit 1; }
bad=$(grep -E '\*\*\*(Skipped|Not Run)|Disabled' "$log" | grep -E '^ *[0-9]+/[0-9]+ Test' )
if [ -n "$bad" ]; then
    echo "ctest_all_ran: tests that did not run (a tool or the reference data is missing):"
    echo "$bad"
    exit 1
fi
echo "ctest_all_ran: every test ran ($summary)"
