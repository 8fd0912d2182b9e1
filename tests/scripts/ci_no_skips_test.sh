#!/usr/bin/env bash
# ci_no_skips_test.sh CMAKE CTEST CHECKER SOURCE_DIR: a ctest run with a
# skipped or not-run test fails the CI's check; one where all ran passes it;
# and the project's configure with SPH_REQUIRE_ALL_TESTS=ON fails, naming
# the legacy data, when that data is absent.
set -u
cmake=$1 ctest=$2 checker=$3 src=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/expect.sh"
project() { # project NAME TEST...: a project of script tests, each "name:exit code"
    mkdir -p "$work/$1"
    {
        echo 'cmake_minimum_required(VERSION 3.25)'
        echo 'project(t LANGUAGES NONE)'
        echo 'enable_testing()'
        local t
        for t in "${@:2}"; do
            if [ "${t#*:}" = missing ]; then
                echo "add_test(NAME ${t%%:*} COMMAND $work/no_such_program)"
            else
                echo "add_test(NAME ${t%%:*} COMMAND sh -c \"exit ${t#*:}\")"
            fi
            echo "set_tests_properties(${t%%:*} PROPERTIES SKIP_RETURN_CODE 77)"
        done
    } > "$work/$1/CMakeLists.txt"
    "$cmake" -S "$work/$1" -B "$work/$1/build" > /dev/null || { echo "FAIL: configure $1"; fail=1; }
    "$ctest" --test-dir "$work/$1/build" > "$work/$1.log" 2>&1
}
project allran a:0 b:0
expect 0 bash "$checker" "$work/allran.log"
grep -q "every test ran (100% tests passed, 0 tests failed out of 2)" "$work/out" ||
    { echo "FAIL: all-ran message: $(cat "$work/out")"; fail=1; }
project skipped a:0 b:77
expect 1 bash "$checker" "$work/skipped.log"
grep -q "Test #2: b .*Skipped" "$work/out" || { echo "FAIL: the skipped test is not named: $(cat "$work/out")"; fail=1; }
project notrun a:0 c:missing
expect 1 bash "$checker" "$work/notrun.log"
grep -q "Test #2: c .*Not Run" "$work/out" || { echo "FAIL: the test not run is not named: $(cat "$work/out")"; fail=1; }
: > "$work/empty.log"
expect 1 bash "$checker" "$work/empty.log"

# the strict configure without the legacy data stops, naming it
SPH_LEGACY_DIR=$work/no_legacy "$cmake" -S "$src" -B "$work/strict" -DSPH_REQUIRE_ALL_TESTS=ON > "$work/out" 2>&1
rc=$?
[ $rc -ne 0 ] || { echo "FAIL: the strict configure passed without the legacy data"; fail=1; }
grep -q "SPH_REQUIRE_ALL_TESTS is on, but tests would skip without" "$work/out" &&
    grep -q "the legacy reference data ($work/no_legacy/README.md" "$work/out" ||
    { echo "FAIL: the strict configure's message:"; tail -n 8 "$work/out"; fail=1; }
[ $fail -eq 0 ] && echo "ok: skipped and not-run tests fail the check; the strict configure names the missing data"
exit $fail
