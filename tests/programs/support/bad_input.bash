# Sourced by the program tests (tests/programs/*.sh): a check that a program refuses bad input as it should.
# Needs WORK (a scratch folder) and a fail function from the sourcing script.

# expect_bad_input PROGRAM NAME PATTERN ARGS... : PROGRAM ARGS exits 2 within 60 s (and 3 GB of memory) with
# exactly one line on stderr, matching the extended regular expression PATTERN.
expect_bad_input() {
    local program=$1 name=$2 pattern=$3
    shift 3
    (ulimit -v 3000000; timeout 60 "$program" "$@") >"$WORK/$name.out" 2>"$WORK/$name.err"
    local code=$?
    [ "$code" -eq 2 ] || fail "$name: exit $code, expected 2: $(head -c 800 "$WORK/$name.err")"
    [ "$(wc -l <"$WORK/$name.err")" -eq 1 ] || fail "$name: expected one line on stderr: $(head -c 800 "$WORK/$name.err")"
    grep -Eq -- "$pattern" "$WORK/$name.err" || fail "$name: no '$pattern' in: $(cat "$WORK/$name.err")"
}
