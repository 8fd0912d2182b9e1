#!/usr/bin/env bash
# binary_input.sh SPHGEN: a file that is not a Case file (every byte value,
# an executable, bytes >= 0x80, YAML whose strings and keys hold control
# characters by escapes) is refused with exit 2 and a message that names the
# file and line and quotes the input made printable (formats/sph_quote.h):
# no raw control bytes, valid UTF-8, at most 40 characters quoted. Nothing
# is written.
set -u
sphgen=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/expect.sh"
cd "$work" || exit 1

# the inputs, made here: no binary file is committed
printf "$(printf '\\%03o' $(seq 0 255))" > all.bin
head -c 4096 "$sphgen" > exe.bin
{ printf '0\n'; tail -c +129 all.bin; } > high.bin
{ printf '0\n5\n1\n'; head -c 2000 /dev/zero | tr '\0' 'A'; printf '\n'; } > long.txt
# YAML: its escapes give any character inside a quoted string or key
printf 'options:\n  start: new\n  kernel: "\\x01\\e[31m\\u202e\\x7f"\n' > esc_value.yaml
printf '"\\e]0;title\\x07": 1\n' > esc_key.yaml
printf 'options: !<%%01%%1bx> 1\n' > esc_tag.yaml
printf 'options:\n  start: new\n  kernel: %s\n' "$(head -c 300 /dev/zero | tr '\0' 'k')" > long.yaml
cp all.bin all.yaml

# check NAME LINE: the message of the last run
check() {
    local name=$1 line=$2
    grep -q "$name:$line:" err || { echo "FAIL: $name: the message does not name $name:$line:"; cat -v err; fail=1; }
    if LC_ALL=C grep -qP '[\x00-\x09\x0b-\x1f\x7f]|\xc2[\x80-\x9f]|\xe2\x80[\xaa-\xae]' err; then
        echo "FAIL: $name: raw control characters in the message:"; cat -v err; fail=1
    fi
    iconv -f UTF-8 -t UTF-8 err > /dev/null 2>&1 || { echo "FAIL: $name: the message is not valid UTF-8"; cat -v err; fail=1; }
    [ "$(wc -l < err)" -eq 1 ] || { echo "FAIL: $name: expected one line on stderr"; cat -v err; fail=1; }
    [ "$(wc -c < err)" -lt 400 ] || { echo "FAIL: $name: the message is $(wc -c < err) bytes long"; fail=1; }
}
# quoted NAME TEXT: the message holds exactly this quotation
quoted() {
    grep -qF -- "$2" err || { echo "FAIL: $1: expected $2 in the message"; cat -v err; fail=1; }
}

for f in all.bin exe.bin high.bin long.txt; do
    expect 2 "$sphgen" -q -o "$work/out-$f" "$f"
    check "$f" '[0-9]*'
    [ -z "$(ls -A "$work/out-$f" 2>/dev/null)" ] || { echo "FAIL: $f: files were written"; fail=1; }
done
expect 2 "$sphgen" -q -o "$work/o" all.bin
quoted all.bin "all.bin:1: start option (i_restartRun): expected an integer, got '\\x00\\x01\\x02\\x03\\x04\\x05\\x06\\x07\\x08'"
expect 2 "$sphgen" -q -o "$work/o" exe.bin
quoted exe.bin "got '\\x7fELF"
expect 2 "$sphgen" -q -o "$work/o" high.bin
check high.bin 2
quoted high.bin "got '\\x80\\x81\\x82"
expect 2 "$sphgen" -q -o "$work/o" long.txt
check long.txt 4
quoted long.txt "got 'AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA...'"

# standard input, as the legacy reads a Case file
mkdir stdin && cd stdin || exit 1
"$sphgen" < ../exe.bin > out 2> ../err
rc=$?
cd .. || exit 1
[ $rc -eq 2 ] || { echo "FAIL: sphgen < exe.bin exited $rc, want 2"; fail=1; }
check '<stdin>' 1
[ "$(ls stdin)" = out ] || { echo "FAIL: sphgen < exe.bin wrote files: $(ls stdin)"; fail=1; }

# YAML
for f in esc_value.yaml:3 esc_key.yaml:1 esc_tag.yaml:1 long.yaml:3 all.yaml:1; do
    expect 2 "$sphgen" -q -o "$work/out-${f%:*}" "${f%:*}"
    check "${f%:*}" "${f#*:}"
done
expect 2 "$sphgen" -q -o "$work/o" esc_value.yaml
quoted esc_value.yaml "got the string '\\x01\\x1b[31m\\u202e\\x7f'"
expect 2 "$sphgen" -q -o "$work/o" esc_key.yaml
quoted esc_key.yaml "\\x1b]0;title\\x07: expected a top-level key"
quoted esc_key.yaml "got '\\x1b]0;title\\x07'"
expect 2 "$sphgen" -q -o "$work/o" esc_tag.yaml
quoted esc_tag.yaml "got the tag '\\x01\\x1bx'"
expect 2 "$sphgen" -q -o "$work/o" long.yaml
quoted long.yaml "got 'kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...'"

[ $fail -eq 0 ] && echo ok
exit $fail
