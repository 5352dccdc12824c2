#!/bin/sh
# bench/bench_latency.sh - POST /v1/jobs latency while the workers solve and store what a user
# submits by default (no "outputs": summary, body and the 200-sample trajectory, ~47 KB a
# result), on the SQLite store and on a PostgreSQL started for the run, with the workers at
# the HTTP threads' priority (--worker-nice 0) and below it (--worker-nice 10).
# wrk on the same 2 cores: -t2 -c$CONNS for SECS s, REPS runs a variant; prints one markdown
# section with the median rate and p99 of each variant and their ratios.
set -u
: "${WT_BIN:=bin}" "${REPS:=3}" "${SECS:=5}" "${CONNS:=64}" "${STORES:=sqlite postgresql}" "${NICES:=0 10}"
command -v wrk > /dev/null || { echo "bench_latency: wrk not installed (sh deploy/deps.sh ensure bench)" >&2; exit 1; }
WT_STORE=postgresql
. tests/service/lib.sh # T, pg_start, store_of, start_wtd/stop_wtd
: > "$T/salt"
echo 0 > "$T/salt"
next_salt() { s=$(($(cat "$T/salt") + 1)); echo "$s" > "$T/salt"; echo "$s"; }
field() { sed -n "s/.*$1=\([^ ]*\).*/\1/p" "$2"; }
median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
succeeded() { curl -s "$URL/metrics" | awk '/^wtd_jobs\{status="succeeded"\}/ { print $2 + 0 }'; }

# variant STORE NICE -> "rate p99 solved_per_s"
variant() {
    db=$T/lat-$1-$2.db
    if [ "$1" = postgresql ]; then WT_STORE=postgresql; else WT_STORE=sqlite; fi
    start_wtd "$db" --workers 2 --worker-nice "$2" --queue-max 10000 || exit 1
    : > "$T/runs"
    k=0
    while [ $k -lt "$REPS" ]; do
        s0=$(succeeded)
        wrk -t2 -c"$CONNS" -d"${SECS}s" --latency -s bench/wrk_post.lua "$URL" -- "$(next_salt)" default > "$T/wrk.out" 2>&1
        s1=$(succeeded)
        grep RESULT "$T/wrk.out" > "$T/r"
        echo "$(awk -v c="$(field created "$T/r")" -v s="$(field seconds "$T/r")" 'BEGIN { printf "%.0f", c / s }') $(field p99_ms "$T/r") $(( (${s1:-0} - ${s0:-0}) / SECS ))" >> "$T/runs"
        k=$((k + 1))
    done
    stop_wtd
    echo "$(cut -d' ' -f1 "$T/runs" | median) $(cut -d' ' -f2 "$T/runs" | median) $(cut -d' ' -f3 "$T/runs" | median)"
}

for st in $STORES; do
    if [ "$st" = postgresql ]; then pg_start || { echo "bench_latency: PostgreSQL does not start" >&2; continue; }; fi
    for n in $NICES; do
        set -- $(variant "$st" "$n")
        echo "$st $n $1 $2 $3" >> "$T/table"
    done
done
echo "## POST latency while the workers solve default-output cases (bench/bench_latency.sh)"
echo
echo "wrk -t2 -c$CONNS, ${SECS} s a run, median of $REPS runs; 2 workers; 1-D sphere cases without \"outputs\";"
echo "$(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')), client and server on them."
echo
echo "| store | --worker-nice | POST accepted/s | POST p99 ms | jobs solved/s meanwhile |"
echo "|---|---|---|---|---|"
awk '{ printf "| %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5 }' "$T/table"
done_testing > /dev/null 2>&1 || true
