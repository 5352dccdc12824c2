#!/bin/sh
# tests/fuzz/run.sh SECONDS NAME... - runs each libFuzzer target (built by make fuzz under
# $FUZZ_BUILD/fuzz) for SECONDS, one after the other, and prints one line per target: runs,
# executions per second, coverage, new inputs and crashes. Exits 1 when a target crashed.
#
# The target reads its corpus in the repository (tests/fuzz/corpus/NAME) and a working corpus
# (build/fuzz/corpus/NAME) that keeps what it found for the next run; crashes, leaks and slow
# inputs go to build/fuzz/artifacts/NAME-*. To keep a finding as a regression input, copy it to
# tests/fuzz/corpus/NAME/ (the replay in make test and make asan then runs it).
# FUZZ_ARGS adds libFuzzer flags (e.g. "-jobs=2", "-only_ascii=1").
set -u
seconds=$1
shift
: "${FUZZ_BUILD:=build/fuzz}" "${FUZZ_ARGS:=}"
status=0
for name in "$@"; do
    bin=$FUZZ_BUILD/fuzz/fuzz_$name
    work=$FUZZ_BUILD/corpus/$name
    art=$FUZZ_BUILD/artifacts
    log=$FUZZ_BUILD/fuzz-$name.log
    mkdir -p "$work" "$art"
    dict=tests/fuzz/$name.dict
    [ -f "$dict" ] && dictarg=-dict=$dict || dictarg=
    # shellcheck disable=SC2086
    "$bin" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 -max_len=65536 -print_final_stats=1 \
        -artifact_prefix="$art/$name-" $dictarg $FUZZ_ARGS "$work" "tests/fuzz/corpus/$name" > "$log" 2>&1
    rc=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
    cov=$(grep -Eo 'cov: [0-9]+' "$log" | tail -n 1)
    found=$(find "$work" -type f | wc -l)
    if [ "$rc" -ne 0 ]; then
        status=1
        printf 'fuzz %-12s FAILED (exit %d) after %s runs: see %s\n' "$name" "$rc" "${runs:-?}" "$log"
        grep -E '^==[0-9]+==ERROR|runtime error|fuzz property broken|^artifact_prefix|Test unit written' "$log" | head -n 8 | sed 's/^/    /'
    else
        printf 'fuzz %-12s %10s runs %7s/s  %-10s %5d inputs in %s\n' "$name" "${runs:-?}" "${speed:-?}" "$cov" "$found" "$work"
    fi
done
exit $status
