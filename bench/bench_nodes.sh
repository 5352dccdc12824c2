#!/bin/sh
# bench/bench_nodes.sh - the long run of tests/service/test_nodes.sh: three wtd nodes on one
# PostgreSQL, JOBS (20,000) submissions spread over them, one node killed with SIGKILL and one
# paused past its lease during the run; every acknowledged job must end succeeded with exactly
# one result. Too long for CI (minutes), so it is a benchmark: prints the TAP lines, the
# wall time and one markdown line.
set -u
: "${JOBS:=20000}" "${CLIENTS:=8}"
t0=$(date +%s)
WT_STORE=postgresql WT_NODES_JOBS=$JOBS WT_NODES_CLIENTS=$CLIENTS sh tests/service/test_nodes.sh > /tmp/bench_nodes.$$ 2>&1
rc=$?
dt=$(( $(date +%s) - t0 ))
cat /tmp/bench_nodes.$$
p=$(grep -c '^ok ' /tmp/bench_nodes.$$) f=$(grep -c '^not ok ' /tmp/bench_nodes.$$)
acked=$(sed -n 's/^# \([0-9]*\) of .* submissions acknowledged/\1/p' /tmp/bench_nodes.$$)
rm -f /tmp/bench_nodes.$$
echo
echo "| 3 nodes, $JOBS submissions from $CLIENTS clients, kill -9 + SIGSTOP | $acked acknowledged, $p checks passed, $f failed (exit $rc) | $dt s wall |"
[ "$rc" -eq 0 ] && [ "$f" -eq 0 ]
