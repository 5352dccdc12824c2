#!/bin/sh
# bench/bench_study.sh - studies: members/s of `wt study --workers 2` for 1-D, 6-DOF and tract
# studies beside a shell loop over `wt run` of the same members (jq edits the base case, as a
# user would without studies), the pool's overhead against its members' summed solve times,
# and a 100,000-member 1-D study on one wtd with 2 workers (members/s, resident memory), a
# 1,000,000-member study accepted and expanded lazily (and its member table streamed), and a
# 1,000-member 6-DOF study on wtd against `wt study` and its members' summed solve times.
# Prints one markdown section.
set -u
: "${WT_BIN:=bin}" "${REPS:=3}" "${LOOP:=200}" "${SERVICE_MEMBERS:=100000}" "${SIXDOF_MEMBERS:=1000}"
T=$(mktemp -d /tmp/wt-bench-study-XXXXXX)
PID=
trap 'if [ -n "$PID" ]; then kill -9 "$PID" 2>/dev/null; fi; rm -rf "$T"' EXIT
now() { date +%s.%N; }
median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

# study NAME BASE_JSON VARIABLE_JSON SAMPLES RESPONSES
study() {
    printf '{"base": %s, "variables": [%s], "design": {"kind": "lhs", "samples": %s, "seed": 11}, "responses": %s}\n' \
        "$2" "$3" "$4" "$5" > "$T/$1.json"
}
sphere='{"projectile": {"diameter": "0.25 in", "mass": "1.04 g"}, "impact": {"velocity": "1000 ft/s"}, "target": {"layers": [{"material": "gelatin-20", "thickness": "20 in"}]}, "outputs": ["penetration"]}'
wedge=$(jq -c '.base' clients/examples/studies/wedge-yaw.json)
tract=$(jq -c '.' clients/examples/sphere-gelatin10-tract.json)
study oned "$sphere" '{"path": "/impact/velocity", "distribution": {"kind": "uniform", "low": "300 ft/s", "high": "1800 ft/s"}}' 20000 '["/penetration/depth_m"]'
study sixdof "$wedge" '{"path": "/impact/yaw", "distribution": {"kind": "uniform", "low": "0 deg", "high": "10 deg"}}' 100 '["/penetration/depth_m", "/penetration/final_axis/0"]'
study tract "$tract" '{"path": "/impact/velocity", "distribution": {"kind": "uniform", "low": "1000 ft/s", "high": "1800 ft/s"}}' 10 '[{"path": "/tract/r_permanent_m", "reduce": "max"}]'

# run_study NAME -> "members_per_s wall_s solve_s" (median of REPS runs by members/s)
run_study() {
    : > "$T/rates"
    r=0
    while [ $r -lt "$REPS" ]; do
        "$WT_BIN/wt" study "$T/$1.json" --workers 2 --table "$T/$1.csv" > /dev/null 2> "$T/$1.err"
        line=$(tail -n 1 "$T/$1.err")
        n=$(echo "$line" | sed -n 's/.* \([0-9]*\)\/[0-9]* members.*/\1/p')
        wall=$(echo "$line" | sed -n 's/.*, \([0-9.]*\) s wall.*/\1/p')
        solve=$(echo "$line" | sed -n "s/.*solve time \([0-9.]*\) s summed.*/\1/p")
        echo "$(awk -v n="$n" -v w="$wall" 'BEGIN { printf "%.1f", n / w }') $wall $solve" >> "$T/rates"
        r=$((r + 1))
    done
    sort -n "$T/rates" | awk '{ a[NR] = $0 } END { print a[int((NR + 1) / 2)] }'
}
# shell_loop NAME POINTER COUNT -> members/s of `wt run` over the first COUNT members' inputs
shell_loop() {
    path=$(echo "$2" | sed 's|^/||; s|/|.|g; s|\.\([0-9][0-9]*\)|[\1]|g')
    sed 1d "$T/$1.csv" | head -n "$3" | cut -d, -f4 > "$T/$1.inputs"
    t0=$(now)
    while read -r x; do
        jq -c ".$path = $x" "$T/$1.json" | jq -c .base | "$WT_BIN/wt" run - > /dev/null
    done < "$T/$1.inputs"
    t1=$(now)
    awk -v n="$3" -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", n / (b - a) }'
}

echo "## Studies (bench/bench_study.sh)"
echo
echo "\`wt study --workers 2\` (median of $REPS runs) against a shell loop running \`jq\` + \`wt run\` for each of the"
echo "same members (the first members of the study's table). Overhead: wall time x 2 workers over the members' summed"
echo "solve times (1.0 = none; the target for the 6-DOF study is at most 1.2)."
echo
echo "| study | members | wt study (members/s) | shell loop (members/s) | ratio | wall x workers / summed solve |"
echo "|---|---|---|---|---|---|"
for s in oned:20000:/impact/velocity:$LOOP sixdof:100:/impact/yaw:20 tract:10:/impact/velocity:4; do
    name=${s%%:*} rest=${s#*:}; n=${rest%%:*} rest=${rest#*:}; ptr=${rest%%:*} loopn=${rest#*:}
    set -- $(run_study "$name")
    rate=$1 wall=$2 solve=$3
    loop=$(shell_loop "$name" "$ptr" "$loopn")
    ratio=$(awk -v a="$rate" -v b="$loop" 'BEGIN { printf "%.1f", a / b }')
    eff=$(awk -v w="$wall" -v s="$solve" 'BEGIN { if (s > 0) printf "%.2f", 2 * w / s; else print "-" }')
    label=$(case $name in oned) echo "1-D sphere (velocity)" ;; sixdof) echo "6-DOF wedge (yaw)" ;; tract) echo "sphere + tract and strain (velocity)" ;; esac)
    echo "| $label | $n | $rate | $loop ($loopn members) | ${ratio}x | $eff |"
done
echo

# the service
PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')
URL=http://127.0.0.1:$PORT
"$WT_BIN/wtd" --listen "127.0.0.1:$PORT" --db "$T/s.db" --workers 2 2>> "$T/wtd.log" &
PID=$!
i=0
until curl -fs -o /dev/null "$URL/healthz"; do i=$((i + 1)); [ $i -lt 200 ] || exit 1; sleep 0.05; done
rss() { awk '/^VmRSS/ { print $2 }' "/proc/$PID/status"; }
rss0=$(rss)
jq ".design.samples = $SERVICE_MEMBERS" "$T/oned.json" > "$T/svc.json"
t0=$(now)
curl -s -X POST -H 'Content-Type: application/json' --data-binary @"$T/svc.json" "$URL/v1/studies" > /dev/null
peak=0
while :; do
    st=$(curl -s "$URL/v1/studies/1" | jq -r .status)
    r=$(rss); [ "$r" -gt "$peak" ] && peak=$r
    case $st in accepted|running) sleep 0.2 ;; *) break ;; esac
done
t1=$(now)
rate=$(awk -v n="$SERVICE_MEMBERS" -v a="$t0" -v b="$t1" 'BEGIN { printf "%.0f", n / (b - a) }')
secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
curl -s "$URL/v1/studies/1/table.csv" | cut -d, -f1,3- > "$T/svc.csv"
"$WT_BIN/wt" study "$T/svc.json" --workers 2 --table "$T/cli.csv" > /dev/null 2>&1
same=$(cut -d, -f1,3- "$T/cli.csv" | cmp -s - "$T/svc.csv" && echo "identical" || echo "DIFFERENT")
jq ".design.samples = 1000000 | .design.seed = 12" "$T/oned.json" > "$T/big.json"
curl -s -X POST -H 'Content-Type: application/json' --data-binary @"$T/big.json" "$URL/v1/studies" > "$T/big.out"
sleep 3
rbig=$(rss)
done_big=$(curl -s "$URL/v1/studies/2" | jq '.members.succeeded')
curl -s -X DELETE "$URL/v1/studies/2" > /dev/null
# streaming the member table of the dismissed million-member study: resident memory after it
curl -s "$URL/v1/studies/2/table.csv" | wc -l > "$T/big.rows"
rtab=$(rss)
# the 1,000-member 6-DOF wedge study: on wtd (POST to done) against `wt study` of the same document
jq ".design.samples = $SIXDOF_MEMBERS" "$T/sixdof.json" > "$T/six.json"
"$WT_BIN/wt" study "$T/six.json" --workers 2 > /dev/null 2> "$T/six.err"
six_line=$(tail -n 1 "$T/six.err")
six_cli=$(echo "$six_line" | sed -n 's/.*, \([0-9.]*\) s wall.*/\1/p')
six_solve=$(echo "$six_line" | sed -n "s/.*solve time \([0-9.]*\) s summed.*/\1/p")
t0=$(now)
sid=$(curl -s -X POST -H 'Content-Type: application/json' --data-binary @"$T/six.json" "$URL/v1/studies" | jq -r .id)
while :; do
    st=$(curl -s "$URL/v1/studies/$sid" | jq -r .status)
    case $st in accepted|running) sleep 0.2 ;; *) break ;; esac
done
t1=$(now)
six_srv=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
six_ratio=$(awk -v a="$six_srv" -v b="$six_cli" 'BEGIN { printf "%.2f", a / b }')
six_eff=$(awk -v a="$six_srv" -v s="$six_solve" 'BEGIN { printf "%.2f", 2 * a / s }')
kill -TERM "$PID"; wait "$PID"; PID=
met() { awk -v a="$1" -v b="$2" -v op="$3" 'BEGIN { if ((op == ">=" && a >= b) || (op == "<" && a < b)) print "met"; else print "not met" }'; }
echo "| service (wtd, 2 workers, synchronous=FULL) | measured | target | |"
echo "|---|---|---|---|"
echo "| $SERVICE_MEMBERS-member 1-D study, POST to the last member done | $rate members/s ($secs s) | >= 10000 members/s | $(met "$rate" 10000 ">=") |"
echo "| wtd resident memory through it | $((rss0 / 1024)) MiB at start, at most $((peak / 1024)) MiB | < 100 MiB | $(met "$peak" 102400 "<") |"
echo "| its member table against \`wt study\` of the same document (job column aside) | $same | identical | $([ "$same" = identical ] && echo met || echo "not met") |"
echo "| 1,000,000-member study: accepted, 3 s later | $done_big members done, $((rbig / 1024)) MiB resident | expanded lazily | $(met "$rbig" 102400 "<") |"
echo "| its member table streamed ($(cat "$T/big.rows") lines) | $((rtab / 1024)) MiB resident after | < 100 MiB | $(met "$rtab" 102400 "<") |"
echo "| $SIXDOF_MEMBERS-member 6-DOF wedge study, POST to done, against \`wt study --workers 2\` | $six_srv s against $six_cli s (${six_ratio}x) | - | |"
echo "| ... against its members' summed solve time / 2 workers ($six_solve s / 2) | ${six_eff}x | <= 1.2x | $(awk -v e="$six_eff" 'BEGIN { print (e <= 1.2 ? "met" : "not met") }') |"
echo
echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores (the machine is shared)."
