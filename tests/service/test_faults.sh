#!/bin/sh
# tests/service/test_faults.sh - the service under faults, on the store the suite runs on:
# - PostgreSQL (WT_STORE=postgresql) restarted under submissions: while it is away wtd answers
#   503 with Retry-After, then it reconnects by itself, and every job acknowledged before,
#   during or after the restart ends 'succeeded'.
# - SQLite on a filesystem that fills up (a 4 MB tmpfs made for the test; skipped where mount is
#   not allowed): submissions get 503 store-full with Retry-After, reads still answer, the
#   store stays consistent (integrity_check), writes succeed again once space returns, and
#   the jobs whose results could not be written meanwhile are solved again.
# - Slow clients (slowloris: connections that send a header line now and then, and idle ones):
#   the idle ones are cut off at --conn-timeout, the trickling ones at --header-timeout (a
#   total deadline for a request's headers), and other clients are served meanwhile.
. tests/service/lib.sh

now_ms() { date +%s%3N; }
# post_code N: the status of submitting sphere case N (Retry-After of a 503 in $T/ra)
post_code() {
    c=$(http POST /v1/jobs --max-time 10 --data-binary "$(sphere_case "$1")")
    [ "$c" != 503 ] || header Retry-After > "$T/ra"
    echo "$c"
}

if [ "$WT_STORE" = postgresql ]; then
    start_wtd "$T/faults.db" --workers 2 || { not_ok "wtd starts"; exit 1; }
    : > "$T/ids"
    for v in $(seq 500 519); do [ "$(post_code "$v")" = 201 ] && jq -r .id "$T/body" >> "$T/ids"; done
    is "$(wc -l < "$T/ids" | tr -d ' ')" 20 "20 jobs acknowledged before the restart"
    pg_stop
    c=$(post_code 520)
    is "$c" 503 "with PostgreSQL away a submission gets 503"
    check "with Retry-After ($(cat "$T/ra" 2>/dev/null))" test -s "$T/ra"
    is "$(jq -r .error.code "$T/body")" store-unavailable "the error names the store"
    is "$(http GET /v1/jobs/1)" 503 "a read gets 503 too"
    is "$(http GET /healthz)" 200 "/healthz still answers (the process is alive)"
    pg_run || not_ok "PostgreSQL restarts"
    # the first use of each pooled connection after the restart finds it lost and reconnects
    t0=$(now_ms)
    while [ "$(post_code 521)" != 201 ] && [ $(( $(now_ms) - t0 )) -lt 15000 ]; do sleep 0.1; done
    dt=$(( $(now_ms) - t0 ))
    check "after the restart submissions are acknowledged again within 15 s ($dt ms)" test "$dt" -lt 15000
    jq -r .id "$T/body" >> "$T/ids"
    for v in $(seq 522 531); do [ "$(post_code "$v")" = 201 ] && jq -r .id "$T/body" >> "$T/ids"; done
    check "all jobs finish" wait_idle 60
    bad=0
    for id in $(cat "$T/ids"); do
        [ "$(curl -s "$URL/v1/jobs/$id" | jq -r .status)" = succeeded ] || bad=$((bad + 1))
    done
    is "$bad" 0 "every acknowledged job ($(wc -l < "$T/ids" | tr -d ' ')) succeeded: nothing lost"
    check "the reconnects are counted in /metrics" sh -c "curl -s '$URL/metrics' | grep -q '^wtd_store_reconnects_total [1-9]'"
    stop_wtd
    is "$WTD_RC" 0 "wtd exits 0"
else
    mkdir -p "$T/small"
    if mount -t tmpfs -o size=4m tmpfs "$T/small" 2>/dev/null; then
        start_wtd "$T/small/full.db" --workers 1 || { not_ok "wtd starts"; umount "$T/small"; exit 1; }
        for v in $(seq 600 604); do post_code "$v" > /dev/null; done
        check "jobs finish before the disk fills" wait_idle 30
        dd if=/dev/zero of="$T/small/fill" bs=64k 2>/dev/null
        # the WAL keeps the room it had: submissions fill it, then one is refused
        acked=5 v=605
        while c=$(post_code "$v") && [ "$c" = 201 ] && [ $v -lt 1000 ]; do acked=$((acked + 1)) v=$((v + 1)); done
        echo "# $((acked - 5)) more submissions fitted into the WAL"
        is "$c" 503 "with the disk full a submission gets 503"
        is "$(jq -r .error.code "$T/body")" store-full "the error says the store is full"
        check "with Retry-After" test -s "$T/ra"
        is "$(http GET /v1/jobs/1)" 200 "reads still answer"
        rm -f "$T/small/fill"
        is "$(post_code 1999)" 201 "once space returns a new submission is acknowledged again"
        check "and solved" wait_idle 30
        is "$(http GET /readyz)" 200 "/readyz is ready again"
        stop_wtd
        is "$WTD_RC" 0 "wtd exits 0"
        is "$(sqlite3 "$T/small/full.db" "PRAGMA integrity_check")" ok "the store is consistent"
        is "$(sqlite3 "$T/small/full.db" "SELECT count(*) FROM jobs WHERE status = 'succeeded'")" $((acked + 1)) \
            "the $((acked + 1)) acknowledged jobs succeeded, the refused one is not there"
        umount "$T/small"
    else
        echo "# no tmpfs mount allowed here: the disk-full test is skipped"
    fi
fi

# slowloris: 40 connections trickling header lines, 40 idle ones, a normal client meanwhile
start_wtd "$T/slow.db" --workers 1 --conn-timeout 2 --header-timeout 3 || { not_ok "wtd starts"; exit 1; }
python3 - "$PORT" > "$T/slow.out" 2>&1 <<'EOF' &
import socket, sys, time
port = int(sys.argv[1])
trickle, idle = [], []
for i in range(40):
    s = socket.create_connection(("127.0.0.1", port)); s.sendall(b"GET /healthz HTTP/1.1\r\n"); trickle.append(s)
    s = socket.create_connection(("127.0.0.1", port)); s.sendall(b"GET /healthz HTTP/1.1\r\n"); idle.append(s)
def closed(s):
    s.settimeout(0.01)
    try:
        return s.recv(1) == b""
    except socket.timeout:
        return False
    except OSError:
        return True
end = time.time() + 6
while time.time() < end:
    for s in trickle:
        try: s.sendall(b"X-Slow: 1\r\n")
        except OSError: pass
    time.sleep(1)
print("idle_closed", sum(closed(s) for s in idle))
print("trickle_closed", sum(closed(s) for s in trickle))
EOF
slow=$!
sleep 1
worst=0
for i in $(seq 1 10); do
    t0=$(now_ms)
    curl -s -o /dev/null --max-time 5 "$URL/healthz"
    dt=$(( $(now_ms) - t0 ))
    [ "$dt" -le "$worst" ] || worst=$dt
    sleep 0.2
done
check "other clients are served while 80 slow connections are open (slowest of 10: $worst ms)" test "$worst" -lt 1000
wait $slow
is "$(awk '/^idle_closed/ { print $2 }' "$T/slow.out")" 40 "the 40 idle connections are cut off at --conn-timeout 2"
is "$(awk '/^trickle_closed/ { print $2 }' "$T/slow.out")" 40 "the 40 trickling connections are cut off at --header-timeout 3"
done_testing
