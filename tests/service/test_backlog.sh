#!/bin/sh
# tests/service/test_backlog.sh - the accepted queue lives in the store: --queue-max bounds the
# jobs a node holds in memory, not what it accepts. A burst of 1,200 submissions to a node with
# --queue-max 16 is answered 201 each (no 429); a restart with 1,000 accepted jobs left in the
# store loads 16 and reads the rest as the queue empties; every job ends succeeded with
# exactly one result. A burst over --backlog-max is refused with 429 and Retry-After.
. tests/service/lib.sh

DB=$T/backlog.db
start_wtd "$DB" --workers 2 --queue-max 16 || { not_ok "wtd starts"; exit 1; }
C=8 N=150
c=0
pids=
while [ $c -lt $C ]; do
    : > "$T/cfg.$c"
    i=0
    while [ $i -lt $N ]; do
        [ $i -gt 0 ] && echo next >> "$T/cfg.$c"
        printf 'url = "%s/v1/jobs"\ndata = "{\\"projectile\\": {\\"diameter\\": \\"0.25 in\\", \\"material\\": \\"steel\\"}, \\"impact\\": {\\"velocity\\": \\"%s ft/s\\"}}"\nwrite-out = "%%{http_code}\\n"\noutput = "/dev/null"\n' \
            "$URL" "$((1000 + c * N + i))" >> "$T/cfg.$c"
        i=$((i + 1))
    done
    curl -s -K "$T/cfg.$c" > "$T/codes.$c" &
    pids="$pids $!"
    c=$((c + 1))
done
# shellcheck disable=SC2086
wait $pids
sort "$T"/codes.* | uniq -c | sed 's/^/# /'
is "$(grep -c '^201$' "$T"/codes.* | awk -F: '{ s += $2 } END { print s }')" $((C * N)) \
    "a burst of $((C * N)) submissions over --queue-max 16: each answered 201"
# stop while most are still accepted, start again with the same small queue
stop_wtd
left=$(store_sql "$DB" "SELECT count(*) FROM jobs WHERE status = 'accepted'")
echo "# $left jobs accepted at the restart"
# (how many are left depends on how fast the workers solved meanwhile: on a shared store the
# node claims instead of reading a ring, and a quick machine may have solved most of them)
if [ "$WT_STORE" != postgresql ] && [ "$left" -gt 16 ]; then
    ok "jobs wait in the store beyond --queue-max at the restart"
else
    ok "# SKIP $left accepted at the restart: the refill from the store is not exercised"
fi
start_wtd "$DB" --workers 2 --queue-max 16 || { not_ok "wtd starts again"; exit 1; }
check "all jobs finish after the restart" wait_idle 300
stop_wtd
is "$(store_sql "$DB" "SELECT count(*) FROM jobs")" $((C * N)) "$((C * N)) jobs stored"
is "$(store_sql "$DB" "SELECT count(*) FROM jobs WHERE status = 'succeeded'")" $((C * N)) "every job succeeded"
is "$(store_sql "$DB" "SELECT count(*) FROM results")" $((C * N)) "one result each"
# (a shared store's node hands its claimed jobs back at SIGTERM: their next claim is attempt 2)
if [ "$WT_STORE" != postgresql ]; then
    is "$(store_sql "$DB" "SELECT count(*) FROM jobs WHERE attempts <> 1")" 0 "each solved once (attempts = 1)"
fi

# over the backlog: one worker on stress-wave cases (tenths of a second each), a backlog of 20
start_wtd "$T/full.db" --workers 1 --queue-max 4 --backlog-max 20 || { not_ok "wtd starts with --backlog-max 20"; exit 1; }
i=0
while [ $i -lt 100 ]; do acoustic_case "$((1000 + i))" > "$T/a.$i.json"; i=$((i + 1)); done
seq 0 99 | xargs -P 8 -I{} curl -s -D "$T/h{}" -o /dev/null -w "%{http_code}\n" --data-binary @"$T/a.{}.json" "$URL/v1/jobs" > "$T/codes"
n429=$(grep -c '^429$' "$T/codes")
nok=$(grep -c '^201$' "$T/codes")
is "$((n429 + nok))" 100 "100 submissions to a backlog of 20: each 201 or 429 ($nok accepted, $n429 refused)"
check "some were refused with 429" test "$n429" -gt 0
ra=$(grep -l '^HTTP/1.1 429' "$T"/h* | head -n 1)
check "429 carries Retry-After" sh -c "tr -d '\r' < '$ra' | grep -qi '^Retry-After: [1-9]'"
check "the accepted ones finish" wait_idle 240
is "$(store_sql "$T/full.db" "SELECT count(*) FROM jobs WHERE status = 'succeeded'")" "$nok" "every accepted one succeeded"
done_testing
