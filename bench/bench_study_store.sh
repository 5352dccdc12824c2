#!/bin/sh
# bench/bench_study_store.sh - a study of MEMBERS (5000) 1-D sphere members on one wtd node with
# 2 workers, on the SQLite store and on a PostgreSQL started for the run: members done per
# second from the POST to the study's end, and wtd's largest resident memory meanwhile.
# Prints one markdown table.
set -u
: "${WT_BIN:=bin}" "${MEMBERS:=5000}" "${STORES:=sqlite postgresql}"
WT_STORE=postgresql
. tests/service/lib.sh
cat > "$T/s.json" <<J
{"base": {"projectile": {"diameter": "0.25 in", "mass": "1.04 g"}, "impact": {"velocity": "600 ft/s"},
          "target": {"layers": [{"material": "gelatin-20", "thickness": "2 in"}]}, "outputs": ["penetration"]},
 "variables": [{"path": "/impact/velocity", "distribution": {"kind": "uniform", "low": "300 ft/s", "high": "900 ft/s"}}],
 "design": {"kind": "lhs", "samples": $MEMBERS, "seed": 4},
 "responses": ["/penetration/outcome", "/penetration/depth_m"],
 "analyses": [{"kind": "v50", "response": "/penetration/outcome"}]}
J
echo "| store | members | members/s | wall s | largest RSS MiB |"
echo "|---|---|---|---|---|"
for st in $STORES; do
    WT_STORE=$st
    start_wtd "$T/study-$st.db" --workers 2 || exit 1
    t0=$(date +%s.%N)
    id=$(curl -s --data-binary @"$T/s.json" "$URL/v1/studies" | jq -r .id)
    rss=0
    end=$(( $(date +%s) + 1200 ))
    while :; do
        s=$(curl -s "$URL/v1/studies/$id" | jq -r .status)
        r=$(awk '/^VmRSS/ { print $2 }' "/proc/$WTD_PID/status")
        [ "${r:-0}" -le "$rss" ] || rss=$r
        case $s in accepted|running) ;; *) break ;; esac
        [ "$(date +%s)" -lt "$end" ] || break
        sleep 0.2
    done
    t1=$(date +%s.%N)
    done_n=$(curl -s "$URL/v1/studies/$id" | jq -r .members.succeeded)
    stop_wtd
    awk -v st="$st" -v n="$done_n" -v a="$t0" -v b="$t1" -v r="$rss" \
        'BEGIN { printf "| %s | %s | %.0f | %.1f | %.0f |\n", st, n, n / (b - a), b - a, r / 1024 }'
done
done_testing > /dev/null 2>&1 || true
