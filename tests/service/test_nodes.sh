#!/bin/sh
# tests/service/test_nodes.sh - three wtd nodes on one PostgreSQL store (WT_STORE=postgresql;
# on SQLite there is nothing to share and the test only says so). Jobs are submitted to the
# three nodes in turn; meanwhile one node is killed with SIGKILL while it runs jobs, and one
# is paused with SIGSTOP while it runs one, past its lease, then resumed. Every acknowledged
# job must end 'succeeded' with exactly one result; the expired leases are swept back to
# 'accepted' and finished by the others; the paused node's late writes are refused (fenced)
# and counted in its /metrics. Then a DELETE sent to one node cancels the job running on
# another within a second (LISTEN/NOTIFY). Leases are short here (--lease 2 --heartbeat 0.4
# --sweep 0.3) so that the test takes seconds; WT_NODES_JOBS sets the job count (600;
# bench/bench_nodes.sh runs it with 20,000).
. tests/service/lib.sh

if [ "$WT_STORE" != postgresql ]; then
    echo "# several nodes need a shared store: run with WT_STORE=postgresql"
    rm -rf "$T"
    exit 0
fi
N=${WT_NODES_JOBS:-600}
now_ms() { date +%s%3N; }
pg_start || { not_ok "PostgreSQL starts"; exit 1; }
STORE=$(store_of "$T/nodes.db")
LEASE="--lease 2 --heartbeat 0.4 --sweep 0.3"

# start_node NAME WORKERS: a node on a free port; sets PORT_<NAME> and PID_<NAME>
start_node() {
    p=$(free_port)
    # shellcheck disable=SC2086
    "$WTD" --listen "127.0.0.1:$p" --store "$STORE" --node "$1" --workers "$2" $LEASE --grace 5 \
        2>> "$T/node-$1.log" &
    eval "PORT_$1=$p PID_$1=$!"
    i=0
    while [ $i -lt 200 ]; do
        curl -fs -o /dev/null "http://127.0.0.1:$p/healthz" && return 0
        sleep 0.05
        i=$((i + 1))
    done
    return 1
}
node_url() { eval "echo http://127.0.0.1:\$PORT_$1"; }
node_pid() { eval "echo \$PID_$1"; }
metric() { curl -s "$(node_url "$1")/metrics" | awk -v m="$2" '$1 == m { print $2 }'; }
stop_node() { # NAME: SIGTERM, waited for (at most 30 s); its exit status
    pid=$(node_pid "$1")
    kill -TERM "$pid" 2>/dev/null
    i=0
    while kill -0 "$pid" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
    kill -9 "$pid" 2>/dev/null
    wait "$pid"
}
cleanup_nodes() { for n in a b c d e f; do pid=$(node_pid $n); [ -z "$pid" ] || kill -9 "$pid" 2>/dev/null; done; }
trap 'cleanup_nodes; pg_stop; rm -rf "$T"' EXIT

start_node a 1 && start_node b 1 && start_node c 1 || { not_ok "the nodes start"; exit 1; }
ok "nodes a, b, c listen on $PORT_a, $PORT_b, $PORT_c"

# N jobs: stress-wave cases (tenths of a second) every 20th of the first 600, every 200th
# after, 1-D spheres (300-800 ft/s, distinct speeds) otherwise; node i%3
: > "$T/urls"
ua=$(node_url a) ub=$(node_url b) uc=$(node_url c)
i=0
while [ $i -lt "$N" ]; do
    case $((i % 3)) in 0) u=$ua ;; 1) u=$ub ;; *) u=$uc ;; esac
    if [ $((i % 20)) -eq 0 ] && { [ $i -lt 600 ] || [ $((i % 200)) -eq 0 ]; }; then acoustic_case $((5000 + i)) > "$T/case.$i"
    else sphere_case "$((300 + i / 40)).$((i % 40 / 10))$((i % 10))" > "$T/case.$i"; fi
    echo "$i $u" >> "$T/urls"
    i=$((i + 1))
done
# submit_all: CLIENTS curl processes (WT_NODES_CLIENTS, 1), each a keep-alive stream of its
# share of the submissions (the i-th to node i % 3)
CLIENTS=${WT_NODES_CLIENTS:-1}
submit_all() {
    k=0
    while [ $k -lt "$CLIENTS" ]; do : > "$T/cfg.$k"; k=$((k + 1)); done
    while read -r k u; do
        f=$T/cfg.$((k % CLIENTS))
        [ ! -s "$f" ] || echo next >> "$f"
        printf 'url = "%s/v1/jobs"\ndata-binary = "@%s/case.%s"\noutput = "%s/out.%s"\nwrite-out = "%%{http_code}\\n"\nmax-time = 20\n' \
            "$u" "$T" "$k" "$T" "$k" >> "$f"
    done < "$T/urls"
    pids=
    k=0
    while [ $k -lt "$CLIENTS" ]; do
        curl -s -K "$T/cfg.$k" > "$T/codes.$k" &
        pids="$pids $!"
        k=$((k + 1))
    done
    # shellcheck disable=SC2086
    wait $pids
    cat "$T"/codes.* > "$T/codes"
}
submit_all &
sub=$!

# wait_busy NAME SECONDS: until the node runs a job
wait_busy() {
    end=$(( $(date +%s) + $2 ))
    while [ "$(metric "$1" wtd_jobs_running)" != 1 ]; do
        [ "$(date +%s)" -lt "$end" ] || return 1
        sleep 0.02
    done
}
check "node c runs a job" wait_busy c 60
kill -9 "$PID_c"
wait "$PID_c" 2>/dev/null
PID_c=
ok "node c killed with SIGKILL while it ran a job"
# wait_wave NAME SECONDS: until the node runs a stress-wave job (tenths of a second: the pause
# below catches it running)
wait_wave() {
    end=$(( $(date +%s) + $2 ))
    while [ "$(pg_sql wt_nodes_db "SELECT count(*) FROM jobs j JOIN job_cases c ON c.job_id = j.id
               WHERE j.status = 'running' AND j.lease_owner = '$1' AND c.case_json LIKE '%waves%'")" != 1 ]; do
        [ "$(date +%s)" -lt "$end" ] || return 1
        sleep 0.01
    done
}
check "node b runs a stress-wave job" wait_wave b 60
kill -STOP "$PID_b"
sleep 4 # twice the lease: the sweeper hands b's job to a
kill -CONT "$PID_b"
ok "node b paused with SIGSTOP for 4 s (lease 2 s) and resumed"
wait $sub

acked=$(grep -c '^20[01]$' "$T/codes")
# the submissions sent to the killed node failed; every other one is acknowledged
is "$(grep -vc '^20[01]$' "$T/codes")" "$(grep -c '^000$' "$T/codes")" "every submission is acknowledged or was sent to the dead node"
# the ids answered (a 201 or 200 body opens with its id)
find "$T" -name 'out.*' -exec grep -ho '^{"id":"[0-9]*"' {} + | tr -dc '0-9\n' | sort -un > "$T/acked"
echo "# $acked of $N submissions acknowledged"
lim=$((180 + N / 20))
end=$(( $(date +%s) + lim ))
while :; do
    open=$(pg_sql wt_nodes_db "SELECT count(*) FROM jobs WHERE status IN ('accepted', 'running')")
    [ "$open" = 0 ] && break
    [ "$(date +%s)" -lt "$end" ] || break
    sleep 0.2
done
is "$open" 0 "every job left accepted and running (within $lim s)"
pg_sql wt_nodes_db "SELECT id FROM jobs WHERE status = 'succeeded' ORDER BY id" > "$T/succeeded"
check "every acknowledged job succeeded" sh -c "comm -23 '$T/acked' '$T/succeeded' | wc -l | grep -qx 0"
is "$(pg_sql wt_nodes_db "SELECT count(*) FROM jobs WHERE status <> 'succeeded'")" 0 "no job failed or was dismissed"
is "$(pg_sql wt_nodes_db "SELECT count(*) FROM jobs j LEFT JOIN results r ON r.job_id = j.id WHERE r.job_id IS NULL")" 0 \
    "every job has its result"
is "$(pg_sql wt_nodes_db "SELECT count(*) FROM results")" "$(pg_sql wt_nodes_db "SELECT count(*) FROM jobs")" \
    "exactly one result per job"
expired=$(( $(metric a wtd_store_leases_expired_total) + $(metric b wtd_store_leases_expired_total) ))
released=$(( $(metric a wtd_store_leases_released_total) + $(metric b wtd_store_leases_released_total) ))
check "the sweeper returned the paused node's expired lease ($expired)" test "$expired" -ge 1
check "and the dead node's leases ($expired expired, $released of a node gone)" test $((expired + released)) -ge 2
reclaimed=$(pg_sql wt_nodes_db "SELECT count(*) FROM jobs WHERE attempts >= 2")
check "the jobs of the dead and the paused node ran again elsewhere ($reclaimed)" test "$reclaimed" -ge 2
fenced=$(metric b wtd_store_fenced_total)
check "the paused node's late writes were refused and counted in /metrics ($fenced)" test "${fenced:-0}" -ge 1
check "and logged" grep -q "refused" "$T/node-b.log"

# a DELETE on node a cancels the job node b runs, within a second (NOTIFY wtd_cancel)
stop_node a
start_node d 1 || not_ok "node d starts"
long=$(acoustic_case 9999 | sed 's/"modes": \[1200, 200\]/"modes": [8000, 1200]/')
id=$(echo "$long" | curl -s --data-binary @- "$(node_url b)/v1/jobs" | jq -r .id)
end=$(( $(date +%s) + 30 ))
while [ "$(pg_sql wt_nodes_db "SELECT status FROM jobs WHERE id = $id")" != running ] && [ "$(date +%s)" -lt "$end" ]; do
    sleep 0.02
done
owner=$(pg_sql wt_nodes_db "SELECT lease_owner FROM jobs WHERE id = $id")
other=d
[ "$owner" = d ] && other=b
check "the long job runs (on node $owner)" test -n "$owner"
t0=$(now_ms)
code=$(curl -s -o /dev/null -w '%{http_code}' -X DELETE "$(node_url $other)/v1/jobs/$id")
is "$code" 200 "DELETE sent to node $other answers 200"
while [ "$(metric "$owner" wtd_jobs_running)" != 0 ] && [ $(( $(now_ms) - t0 )) -lt 5000 ]; do sleep 0.01; done
dt=$(( $(now_ms) - t0 ))
check "node $owner stopped the job within 1 s ($dt ms)" test "$dt" -lt 1000
is "$(pg_sql wt_nodes_db "SELECT status FROM jobs WHERE id = $id")" dismissed "the job stays dismissed"

# a node killed and restarted under a new name: its session is gone, so its lease goes back
# at the next sweep, long before the lease (60 s here) would expire
for n in b d; do
    stop_node $n
    is "$?" 0 "node $n exits 0 on SIGTERM"
done
LEASE="--lease 60 --heartbeat 0.5 --sweep 0.3"
start_node e 1 || not_ok "node e starts"
id=$(echo "$long" | sed 's/"amplitude": "[^"]*"/"amplitude": "777 Pa"/' | curl -s --data-binary @- "$(node_url e)/v1/jobs" | jq -r .id)
end=$(( $(date +%s) + 30 ))
while [ "$(pg_sql wt_nodes_db "SELECT lease_owner FROM jobs WHERE id = $id")" != e ] && [ "$(date +%s)" -lt "$end" ]; do
    sleep 0.02
done
is "$(pg_sql wt_nodes_db "SELECT status || ' ' || lease_owner FROM jobs WHERE id = $id")" "running e" "node e (lease 60 s) runs the long job"
kill -9 "$PID_e"
wait "$PID_e" 2>/dev/null
PID_e=
start_node f 1 || not_ok "node f (the same machine under a new name) starts"
end=$(( $(date +%s) + 30 ))
while [ "$(pg_sql wt_nodes_db "SELECT coalesce(lease_owner, '-') FROM jobs WHERE id = $id")" = e ] && [ "$(date +%s)" -lt "$end" ]; do
    sleep 0.1
done
check "the killed node's lease is returned without waiting for its expiry" \
    test "$(pg_sql wt_nodes_db "SELECT coalesce(lease_owner, '-') FROM jobs WHERE id = $id")" != e
check "counted as a lease of a node gone" test "$(metric f wtd_store_leases_released_total)" -ge 1
check "and logged" grep -q "leases of nodes gone returned" "$T/node-f.log"
curl -s -o /dev/null -X DELETE "$(node_url f)/v1/jobs/$id"

stop_node f
is "$?" 0 "node f exits 0 on SIGTERM"
is "$(pg_sql wt_nodes_db "SELECT count(*) FROM jobs WHERE status = 'running'")" 0 "no lease is left held"
if grep -q 'runtime error\|ERROR: AddressSanitizer' "$T"/node-*.log; then not_ok "the sanitizers found nothing"; fi
pg_stop
rm -rf "$T"
[ "$n_fail" -eq 0 ]
