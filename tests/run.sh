#!/bin/sh
# tests/run.sh - runs the whole suite and ends with "N passed, N failed".
#
# Every test program prints TAP lines ("ok - ..." / "not ok - ..."); a program that exits
# non-zero without printing a "not ok" line counts as one failure of its own (a crash).
# WT_BUILD is the build directory (build/rel or build/asan), WT_BIN the one holding wt/wtd.
#
#   sh tests/run.sh         every tier (make test, what CI runs)
#   sh tests/run.sh unit    the unit tests and the fuzz corpus replays alone (make check)
set -u
tier=${1:-all}
: "${WT_BUILD:=build/rel}" "${WT_BIN:=bin}"
export WT_BUILD WT_BIN
log_dir=$WT_BUILD/test-logs
mkdir -p "$log_dir"
passed=0 failed=0

run_one() { # name command...
    name=$1; shift
    log=$log_dir/$name.log
    start=$(date +%s)
    "$@" > "$log" 2>&1
    rc=$?
    p=$(grep -c '^ok ' "$log")
    f=$(grep -c '^not ok ' "$log")
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        f=1
        echo "not ok - $name exited $rc without a failing check" >> "$log"
    fi
    passed=$((passed + p)) failed=$((failed + f))
    printf '%-32s %4d passed %3d failed  %3ss\n' "$name" "$p" "$f" "$(( $(date +%s) - start ))"
    [ "$f" -eq 0 ] || grep -E '^not ok |ERROR|runtime error' "$log" | head -n 20 | sed 's/^/    /'
}

for t in "$WT_BUILD"/tests/test_*; do
    [ -x "$t" ] || continue
    run_one "$(basename "$t")" "$t"
done
# The validation checks, the CLI scripts, the service tests (real wtd on loopback) and the
# browser tests of the viewer (chromium on that wtd).
run_slow_tiers() {
    for v in "$WT_BUILD"/val/val_*; do
        [ -x "$v" ] || continue
        run_one "$(basename "$v")" "$v" --check
    done
    for s in tests/cli/test_*.sh tests/service/test_*.sh tests/browser/test_*.sh; do
        [ -f "$s" ] || continue
        run_one "$(basename "$s" .sh)" sh "$s"
    done
    # the service tests once more on the PostgreSQL store (each test starts a cluster of its own)
    if command -v pg_config > /dev/null && [ -x "$(pg_config --bindir)/postgres" ]; then
        for s in tests/service/test_*.sh; do
            run_one "pg_$(basename "$s" .sh)" env WT_STORE=postgresql sh "$s"
        done
    else
        echo "not ok - no PostgreSQL server to run the service tests on (sh deploy/deps.sh ensure)"
        failed=$((failed + 1))
    fi
}

# each fuzz target on its corpus (tests/fuzz/corpus/NAME; libFuzzer itself runs in make fuzz)
for t in "$WT_BUILD"/tests/fuzz_*; do
    [ -x "$t" ] || continue
    name=${t##*/fuzz_}
    run_one "fuzz_$name" "$t" "tests/fuzz/corpus/$name"
done
[ "$tier" = unit ] || run_slow_tiers
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
