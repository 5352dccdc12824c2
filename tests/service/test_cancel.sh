#!/bin/sh
# tests/service/test_cancel.sh - DELETE of a running job stops its solve and frees the worker:
# one worker runs a stress-wave job that needs many seconds (an acoustic disk of 8000 x 1200
# modes), DELETE answers 200 'dismissed', and a small job submitted right after it (which can
# only run once the worker is free) succeeds within 2 s: a solve that ignored the flag would
# hold the worker for the rest of its many seconds. The same for a job dismissed in its
# first tenth of a second, before it is recorded 'running', and a time-limited job fails with
# "timeout". The bounds are generous for a noisy machine; bench/bench_cancel.c measures the
# latency itself.
. tests/service/lib.sh

# now_ms: milliseconds since the epoch (date +%s%N is GNU; fall back to seconds)
now_ms() { t=$(date +%s%3N); case $t in *N) echo $(( $(date +%s) * 1000 )) ;; *) echo "$t" ;; esac; }
long_case() { acoustic_case "$1" | sed 's/"modes": \[1200, 200\]/"modes": [8000, 1200]/'; }
# wait_running ID SECONDS: until GET shows the job running (the live state of the worker)
wait_running() {
    end=$(( $(date +%s) + $2 ))
    while [ "$(curl -s "$URL/v1/jobs/$1" | jq -r .status)" != running ]; do
        [ "$(date +%s)" -lt "$end" ] || return 1
        sleep 0.02
    done
}
# free_within ID MS: submits a small sphere job and waits until it succeeded, at most MS ms
# after the call; prints the milliseconds it took
free_within() {
    t0=$(now_ms)
    sid=$(sphere_case "$1" | curl -s --data-binary @- "$URL/v1/jobs" | jq -r .id)
    while :; do
        st=$(curl -s "$URL/v1/jobs/$sid" | jq -r .status)
        t=$(( $(now_ms) - t0 ))
        [ "$st" = succeeded ] && { echo "$t"; return 0; }
        [ "$t" -lt "$2" ] || { echo "$t:$st"; return 1; }
        sleep 0.01
    done
}

start_wtd "$T/cancel.db" --workers 1 || { not_ok "wtd starts with one worker"; exit 1; }
long_case 17 > "$T/long.json"
id=$(curl -s --data-binary @"$T/long.json" "$URL/v1/jobs" | jq -r .id)
check "the long job is running within 5 s" wait_running "$id" 5
sleep 0.5 # well inside its solve
code=$(http DELETE "/v1/jobs/$id")
is "$code:$(jq -r .status "$T/body")" "200:dismissed" "DELETE of the running job: 200 dismissed"
ms=$(free_within 1201 2000)
check "the worker is free again: a job submitted after the DELETE succeeded within 2 s ($ms ms)" \
    test "${ms%%:*}" -lt 2000 -a "${ms#*:}" = "$ms"
is "$(curl -s "$URL/v1/jobs/$id" | jq -r .status)" dismissed "the cancelled job stays dismissed"
code=$(http GET "/v1/jobs/$id/results")
is "$code:$(jq -r .error.code "$T/body")" "404:result-not-ready" "and has no result"
code=$(http GET /metrics)
is "$(awk '/^wtd_jobs_running / { print $2 }' "$T/body")" 0 "no job is being solved"

# dismissed before the 0.1 s --running-delay recorded it 'running'
long_case 18 > "$T/long2.json"
id2=$(curl -s --data-binary @"$T/long2.json" "$URL/v1/jobs" | jq -r .id)
code=$(http DELETE "/v1/jobs/$id2")
is "$code:$(jq -r .status "$T/body")" "200:dismissed" "DELETE of a job just submitted: 200 dismissed"
ms=$(free_within 1202 2000)
check "the worker is free again within 2 s ($ms ms)" test "${ms%%:*}" -lt 2000 -a "${ms#*:}" = "$ms"
is "$(curl -s "$URL/v1/jobs/$id2" | jq -r .status)" dismissed "it stays dismissed"
stop_wtd
is "$WTD_RC" 0 "wtd exits 0"

# the time limit cancels the same way: failed, error code timeout, worker free
start_wtd "$T/cancel.db" --workers 1 --job-timeout 0.5 || { not_ok "wtd starts with --job-timeout 0.5"; exit 1; }
long_case 19 > "$T/long3.json"
id3=$(curl -s --data-binary @"$T/long3.json" "$URL/v1/jobs" | jq -r .id)
is "$(wait_job "$id3" 5)" failed "a job over its time limit fails within 5 s"
code=$(http GET "/v1/jobs/$id3")
check "its message names the time limit" jq -e '.message | test("time limit")' "$T/body"
ms=$(free_within 1203 2000)
check "the worker is free again within 2 s ($ms ms)" test "${ms%%:*}" -lt 2000 -a "${ms#*:}" = "$ms"
done_testing
