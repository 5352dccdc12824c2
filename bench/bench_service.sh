#!/bin/sh
# bench/bench_service.sh - throughput and latency of wtd with wrk on loopback, client and
# server on the same 2 cores; prints one markdown section (bench/run.sh collects it).
#   1. POST /v1/jobs of a small 1-D sphere case (distinct cases): accepted jobs/s and p99,
#      with synchronous=FULL (group commit) and, for the trade-off, synchronous=NORMAL;
#   2. GET /v1/jobs/ID with keep-alive: requests/s and p99;
#   3. end to end with 2 workers: 1-D sphere jobs completed per second (summary outputs, and
#      the default outputs with the 200-sample trajectory);
#   4. the latency of DELETE of a running job (until its worker starts the next job);
#   5. wtd's resident memory through 100,000 jobs.
# Each throughput is the median of REPS runs (default 3) of SECS seconds (default 5).
set -u
: "${WT_BIN:=bin}" "${REPS:=3}" "${SECS:=5}" "${CONNS:=64}" "${JOBS:=100000}"
command -v wrk > /dev/null || { echo "bench_service: wrk not installed (sh deploy/deps.sh ensure bench)" >&2; exit 1; }
T=$(mktemp -d /tmp/wt-bench-XXXXXX)
PID=
trap 'if [ -n "$PID" ]; then kill -9 "$PID" 2>/dev/null; fi; rm -rf "$T"' EXIT
echo 0 > "$T/salt"
# a new salt for every wrk run, kept in a file (the runs happen in subshells)
next_salt() { s=$(($(cat "$T/salt") + 1)); echo "$s" > "$T/salt"; echo "$s"; }

start() { # DB ARGS...
    db=$1; shift
    PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')
    URL=http://127.0.0.1:$PORT
    "$WT_BIN/wtd" --listen "127.0.0.1:$PORT" --db "$db" --queue-max 1000000 "$@" 2>> "$T/wtd.log" &
    PID=$!
    i=0
    until curl -fs -o /dev/null "$URL/healthz"; do i=$((i + 1)); [ $i -lt 200 ] || exit 1; sleep 0.05; done
}
stop() { kill -TERM "$PID"; wait "$PID"; PID=; }
rss_kib() { awk '/^VmRSS/ { print $2 }' "/proc/$PID/status"; }
busy() { curl -s "$URL/metrics" | awk '/^wtd_jobs\{status="(accepted|running)"\}/ { s += $2 } END { print s + 0 }'; }
succeeded() { curl -s "$URL/metrics" | awk '/^wtd_jobs\{status="succeeded"\}/ { print $2 }'; }
field() { sed -n "s/.*$1=\([^ ]*\).*/\1/p" "$2"; }
median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
now() { date +%s.%N; }

post_run() { # OUTPUTS -> one line "rate p99"
    salt=$(next_salt)
    wrk -t2 -c"$CONNS" -d"${SECS}s" --latency -s bench/wrk_post.lua "$URL" -- "$salt" "$1" > "$T/wrk.out" 2>&1
    r=$(grep RESULT "$T/wrk.out")
    echo "$r" > "$T/r"
    c=$(field created "$T/r") s=$(field seconds "$T/r") p=$(field p99_ms "$T/r") o=$(field other "$T/r")
    echo "$(awk -v c="$c" -v s="$s" 'BEGIN { printf "%.0f", c / s }') $p $o"
}

post_bench() { # SYNC -> median rate, median p99
    start "$T/post-$1.db" --workers 2 --sync "$1"
    : > "$T/rates"
    k=0
    while [ $k -lt "$REPS" ]; do post_run '["penetration"]' >> "$T/rates"; k=$((k + 1)); done
    rate=$(cut -d' ' -f1 "$T/rates" | median) p99=$(cut -d' ' -f2 "$T/rates" | median)
    others=$(awk '{ s += $3 } END { print s + 0 }' "$T/rates")
    tx=$(curl -s "$URL/metrics" | awk '/^wtd_store_transactions_total/ { t = $2 } /^wtd_store_writes_total/ { w = $2 } END { printf "%.0f", w / t }')
    stop
    echo "$rate $p99 $others $tx"
}

set -- $(post_bench full)
post_full=$1 post_full_p99=$2 post_full_other=$3 post_full_group=$4
set -- $(post_bench normal)
post_norm=$1 post_norm_p99=$2

# GET of one job
start "$T/get.db" --workers 2
sh clients/wtc --url "$URL" submit clients/examples/sphere-gelatin20.json > "$T/id"
id=$(cat "$T/id")
sh clients/wtc --url "$URL" wait "$id" > /dev/null
: > "$T/rates"
k=0
while [ $k -lt "$REPS" ]; do
    wrk -t2 -c"$CONNS" -d"${SECS}s" --latency -s bench/wrk_get.lua "$URL/v1/jobs/$id" > "$T/wrk.out" 2>&1
    grep RESULT "$T/wrk.out" > "$T/r"
    echo "$(awk -v n="$(field requests "$T/r")" -v s="$(field seconds "$T/r")" 'BEGIN { printf "%.0f", n / s }') $(field p99_ms "$T/r") $(field non2xx "$T/r")" >> "$T/rates"
    k=$((k + 1))
done
get_rate=$(cut -d' ' -f1 "$T/rates" | median) get_p99=$(cut -d' ' -f2 "$T/rates" | median)
get_bad=$(awk '{ s += $3 } END { print s + 0 }' "$T/rates")
stop

# end to end with 2 workers: submit for SECS seconds, then time until every job is done
e2e() { # OUTPUTS -> completed/s
    start "$T/e2e-$(cat "$T/salt").db" --workers 2
    t0=$(now)
    post_run "$1" > /dev/null
    i=0
    while [ "$(busy)" != 0 ] && [ $i -lt 6000 ]; do sleep 0.05; i=$((i + 1)); done
    t1=$(now)
    n=$(succeeded)
    stop
    awk -v n="$n" -v a="$t0" -v b="$t1" 'BEGIN { printf "%.0f %d %.1f", n / (b - a), n, b - a }'
}
set -- $(e2e '["penetration"]')
e2e_sum=$1 e2e_sum_n=$2 e2e_sum_t=$3
set -- $(e2e '["penetration", "body", "trajectory"]')
e2e_traj=$1 e2e_traj_n=$2 e2e_traj_t=$3

# memory through JOBS jobs (summary outputs), RSS sampled every 0.2 s
start "$T/mem.db" --workers 2
rss0=$(rss_kib)
max=$rss0
# submit in wrk bursts until JOBS jobs were accepted
total=0
while [ "$total" -lt "$JOBS" ]; do
    post_run '["penetration"]' > /dev/null
    total=$(curl -s "$URL/metrics" | awk '/^wtd_jobs\{status=/ { s += $2 } END { print s + 0 }')
    r=$(rss_kib); [ "$r" -gt "$max" ] && max=$r
done
i=0
while [ "$(busy)" != 0 ] && [ $i -lt 6000 ]; do
    r=$(rss_kib); [ "$r" -gt "$max" ] && max=$r
    sleep 0.2; i=$((i + 1))
done
mem_jobs=$(succeeded)
rss1=$(rss_kib)
stop

# DELETE of a running job: one worker solving a long stress-wave job (an acoustic disk of
# 8000 x 1200 modes, ~17 s), DELETE once it runs, then a small job; the time from sending the
# DELETE to the small job's recorded start is the cancel latency plus one submission. REPS*2 runs.
now_ms() { date +%s%3N; }
start "$T/cancel.db" --workers 1 --running-delay 0
: > "$T/cancel"
k=0
while [ $k -lt $((REPS * 2)) ]; do
    k=$((k + 1))
    printf '{"waves": {"model": "acoustic", "r_inner": "6.35 mm", "r_outer": "25.4 mm", "length": "12.7 mm", "outer": "fixed", "material": {"E": "3.1e9 dyn/cm2", "density": "0.93 g/cm3", "poisson": 0.48}, "load": {"kind": "pressure", "amplitude": "%s Pa", "history": [["0 us", 0], ["2 us", 1], ["6 us", 1], ["8 us", 0]]}, "stations": [{"r": "0 mm", "z": "6.35 mm"}], "duration": "20 us", "samples": 81, "modes": [8000, 1200]}, "outputs": ["waves"]}' "$k" > "$T/long.json"
    lid=$(curl -s --data-binary @"$T/long.json" "$URL/v1/jobs" | sed 's/.*"id":"\{0,1\}\([0-9]*\).*/\1/')
    i=0
    until curl -s "$URL/v1/jobs/$lid" | grep -q '"status":"running"'; do i=$((i + 1)); [ $i -lt 500 ] || break; sleep 0.01; done
    sleep 0.3
    t0=$(now_ms)
    curl -s -o /dev/null -X DELETE "$URL/v1/jobs/$lid"
    sid=$(printf '{"projectile": {"diameter": "0.25 in", "material": "steel"}, "impact": {"velocity": "%s ft/s"}}' $((1300 + k)) |
        curl -s --data-binary @- "$URL/v1/jobs" | sed 's/.*"id":"\{0,1\}\([0-9]*\).*/\1/')
    i=0
    until curl -s "$URL/v1/jobs/$sid" | grep -q '"status":"succeeded"'; do i=$((i + 1)); [ $i -lt 2000 ] || break; sleep 0.005; done
    started=$(curl -s "$URL/v1/jobs/$sid" | sed -n 's/.*"started":"\([^"]*\)".*/\1/p')
    t1=$(date -d "$started" +%s%3N)
    echo $((t1 - t0)) >> "$T/cancel"
done
stop
cancel_med=$(median < "$T/cancel") cancel_max=$(sort -n "$T/cancel" | tail -n 1)

verdict() { awk -v a="$1" -v b="$2" -v dir="$3" 'BEGIN { ok = dir == "ge" ? a >= b : a < b; print ok ? "met" : "**missed**" }'; }
cat << EOF
## HTTP service (bench/bench_service.sh)

wrk 4.1 on loopback, 2 threads, $CONNS keep-alive connections, ${SECS} s per run, median of
$REPS runs; wtd with 2 HTTP threads and 2 workers on the same 2 cores as wrk. Submissions are
distinct small 1-D sphere cases (0.25 in steel sphere into 20% gelatin, outputs penetration
only); the workers solve them while the submissions come in.

| what | measured | target | |
|---|---|---|---|
| POST /v1/jobs, synchronous=FULL (group commit) | $post_full accepted jobs/s, p99 $post_full_p99 ms | >= 5000 jobs/s, p99 < 20 ms | $(verdict "$post_full" 5000 ge), $(verdict "$post_full_p99" 20 lt) |
| POST /v1/jobs, synchronous=NORMAL (the trade-off) | $post_norm accepted jobs/s, p99 $post_norm_p99 ms | - | |
| GET /v1/jobs/ID, keep-alive | $get_rate requests/s, p99 $get_p99 ms | >= 30000 req/s, p99 < 20 ms | $(verdict "$get_rate" 30000 ge), $(verdict "$get_p99" 20 lt) |
| end to end, 2 workers, summary outputs | $e2e_sum jobs completed/s ($e2e_sum_n jobs in $e2e_sum_t s) | >= 1000 jobs/s | $(verdict "$e2e_sum" 1000 ge) |
| end to end, 2 workers, + body and 200-sample trajectory | $e2e_traj jobs completed/s ($e2e_traj_n jobs in $e2e_traj_t s) | - | |
| DELETE of a running job to its worker starting the next job | median $cancel_med ms, largest $cancel_max ms ($((REPS * 2)) runs) | < 100 ms | $(verdict "$cancel_max" 100 lt) |
| wtd resident memory through $mem_jobs jobs | $((rss0 / 1024)) MiB at start, at most $((max / 1024)) MiB, $((rss1 / 1024)) MiB at the end | < 64 MiB | $(verdict "$max" 65536 lt) |

Answers other than 201 during the FULL runs: $post_full_other; mean write operations per
group commit in the FULL runs: $post_full_group. Non-2xx answers to the GETs: $get_bad.
End to end counts from the first submission to the last job finished (the submissions run
for ${SECS} s, faster than the workers finish, so the rate is the workers' with HTTP competing).
EOF
