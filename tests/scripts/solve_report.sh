#!/usr/bin/env bash
# solve_report.sh SPHGEN SPHSOLVE CASEFILE [TTY_TMAX]: what sphsolve prints. Not on a
# terminal: the resolved options, one line per output and the summary;
# --quiet: nothing; --verbose: every INDAT value and the files written; on a
# terminal (script(1) gives it one): a progress bar with steps/s and ETA,
# no per-output lines. The log sph.out in the case directory holds the
# options with every INDAT value, a line per output and the summary,
# --quiet or not; a resumed run adds to it. MovingBodyHistory.out is there,
# empty (no floating bodies), as the legacy leaves it. TTY_TMAX: the
# terminal run's tmax (default 0.15 s; the sanitizer build, ten times
# slower, redraws the bar as often at 0.07 s).
set -u
sphgen=$1 sphsolve=$2 input=$3 tty_tmax=${4:-0.15}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
mkdir "$work/run"
(cd "$work/run" && "$sphgen" -q "$input") || { echo "FAIL: sphgen"; exit 1; }
sed -i "31s/.*/0.07/" "$work/run/INDAT"
cp -r "$work/run" "$work/clean"
fresh() { rm -rf "$work/run" && cp -r "$work/clean" "$work/run"; }
has() { # has FILE REGEX WHAT
    grep -qE -- "$2" "$1" || { echo "FAIL: $3: no /$2/ in:"; sed 's/^/    /' "$1" | head -40; fail=1; }
}

"$sphsolve" -t 1 "$work/run" > "$work/plain" 2>&1 || { echo "FAIL: plain run"; fail=1; }
has "$work/plain" '^  particles  np = 5123: [0-9]+ fixed boundary, 0 moving boundary, [0-9]+ fluid$' "options: particles"
has "$work/plain" '^  physics    Wendland quintic kernel, h = ' "options: kernel"
has "$work/plain" 'density filter MLS every 30 steps' "options: filter"
has "$work/plain" '^  time       dt = .*, tmax = 0.07 s, output every 0.02 s' "options: time"
has "$work/plain" '^  build      2D, double arithmetic|^  build      2D, single arithmetic' "options: build"
has "$work/plain" '^PART_0001  +t = ' "a line per output"
has "$work/plain" '^PART_0003  +t = ' "a line per output"
has "$work/plain" '^done: [0-9]+ steps to t = 0.070[0-9]* s in [0-9.]+ s \([0-9.e+]+ particle-steps/s\); 0 particle\(s\) left the domain; 3 PART outputs, [0-9]+ files written' "summary"
grep -q $'\r' "$work/plain" && { echo "FAIL: carriage returns (a progress bar) in a log"; fail=1; }

fresh
"$sphsolve" -q -t 1 "$work/run" > "$work/quiet" 2>&1 || { echo "FAIL: --quiet run"; fail=1; }
[ -s "$work/quiet" ] && { echo "FAIL: --quiet printed: $(head -3 "$work/quiet")"; fail=1; }
log=$work/run/sph.out
[ -f "$log" ] || { echo "FAIL: no sph.out"; fail=1; touch "$log"; }
has "$log" '^  particles  np = 5123: ' "sph.out: options"
has "$log" '^  grid       [0-9]+ x [0-9]+ cells of side ' "sph.out: grid"
has "$log" '^    i_kernel +5 ' "sph.out: INDAT values"
has "$log" '^PART_0001  +t = ' "sph.out: a line per output"
has "$log" '^PART_0003  +t = ' "sph.out: a line per output"
has "$log" '^done: [0-9]+ steps to t = 0.070[0-9]* s' "sph.out: summary"
[ -f "$work/run/MovingBodyHistory.out" ] && [ ! -s "$work/run/MovingBodyHistory.out" ] ||
    { echo "FAIL: MovingBodyHistory.out missing or not empty"; fail=1; }
# a run killed inside the write of PART_0003 (the test hook pauses it
# there), resumed after PART_0002, adds to the log
rm -rf "$work/res" && cp -r "$work/clean" "$work/res"
SPH_TEST_PAUSE_WRITE=PART_0003 "$sphsolve" -q -t 1 "$work/res" & pid=$!
k=0
while [ ! -e "$work/res/PART_0003.paused" ] && [ $k -lt 600 ]; do sleep 0.1; k=$((k + 1)); done
kill -9 $pid; wait $pid 2> /dev/null
rm -f "$work/res/PART_0003.paused"
"$sphsolve" -q -t 1 --resume "$work/res" || { echo "FAIL: resumed run"; fail=1; }
has "$work/res/sph.out" '^resumed at step [0-9]+, t = 0.0[0-9]* s, after PART_0002$' "sph.out: resumed"
[ "$(grep -c '^sphsolve ' "$work/res/sph.out")" -eq 2 ] || { echo "FAIL: sph.out: the resumed run's head is not appended"; fail=1; }
has "$work/res/sph.out" '^PART_0003  +t = ' "sph.out: resumed run's output line"

fresh
"$sphsolve" -v -t 1 "$work/run" > "$work/verbose" 2>&1 || { echo "FAIL: --verbose run"; fail=1; }
has "$work/verbose" '^    i_kernel +5 ' "verbose: INDAT values"
has "$work/verbose" '^    tmax +0.0700000003 |^    tmax +0.07 ' "verbose: INDAT tmax"
has "$work/verbose" '^  PART_0003$' "verbose: files written"
has "$work/verbose" '^  ENERGY$' "verbose: files written"

fresh
# a terminal: the bar is redrawn in place (at most twice a second, so
# slow it down with one thread and a longer run)
sed -i "31s/.*/$tty_tmax/" "$work/run/INDAT"
script -qec "'$sphsolve' -t 1 '$work/run'" /dev/null > "$work/tty" 2>&1 || { echo "FAIL: run on a terminal"; fail=1; }
has "$work/tty" $'\r\\[[#.]{30}\\] +[0-9.]+%  t = ' "terminal: progress bar"
has "$work/tty" 'steps/s' "terminal: steps/s"
has "$work/tty" 'ETA +[0-9]+ s' "terminal: ETA"
has "$work/tty" 'done: [0-9]+ steps' "terminal: summary"
grep -qE '^PART_0001  +t = ' "$work/tty" && { echo "FAIL: terminal: per-output lines beside the bar"; fail=1; }
[ $fail -eq 0 ] && echo "ok: options, progress lines, summary, --quiet, --verbose, terminal bar, sph.out"
exit $fail
