#!/bin/sh
# tests/service/test_studies.sh - studies on wtd: POST /v1/studies (pointer-precise 422s,
# idempotent repost), the members expanded into jobs and run, GET /v1/studies/ID counts, the
# member table and analysis equal to `wt study` for the same document, GET /v1/jobs?study=ID,
# DELETE stopping a study, and kill -9 in the middle of a study: after a restart every member is
# done once and the analysis equals that of an uninterrupted run. On PostgreSQL (WT_STORE=
# postgresql) the studies have 4000 members (WT_STUDY_MEMBERS; 20000 on SQLite) and a second
# node on the same store, started while the first expands a study, must leave that study to it
# (the expansion lease): every member is still submitted once.
. tests/service/lib.sh
WT=$WT_BIN/wt
if [ "$WT_STORE" = postgresql ]; then N=${WT_STUDY_MEMBERS:-4000}; else N=${WT_STUDY_MEMBERS:-20000}; fi
# shared store: short leases, so that a node taking a study over does so within seconds
LEASE=
[ "$WT_STORE" != postgresql ] || LEASE="--node a --lease 2 --heartbeat 0.4 --sweep 0.3"

cat > "$T/s.json" <<'J'
{"base": {"projectile": {"diameter": "0.25 in", "mass": "1.04 g"}, "impact": {"velocity": "600 ft/s"},
          "target": {"layers": [{"material": "gelatin-20", "thickness": "2 in"}]}, "outputs": ["penetration"]},
 "variables": [{"path": "/impact/velocity", "distribution": {"kind": "uniform", "low": "300 ft/s", "high": "900 ft/s"}},
               {"path": "/target/layers/0/thickness", "distribution": {"kind": "normal", "mean": "2 in", "sd": "0.2 in"}}],
 "design": {"kind": "lhs", "samples": NMEMBERS, "seed": 4},
 "responses": ["/penetration/outcome", "/penetration/depth_m"],
 "analyses": [{"kind": "v50", "response": "/penetration/outcome"}, {"kind": "statistics", "response": "/penetration/depth_m"},
              {"kind": "probability", "response": "/penetration/outcome", "equals": "perforated"}]}
J
sed -i "s/NMEMBERS/$N/" "$T/s.json"
# wait_study ID SECONDS: until the study is done; prints its status
wait_study() {
    end=$(( $(date +%s) + $2 ))
    while :; do
        st=$(curl -s "$URL/v1/studies/$1" | jq -r .status)
        case $st in accepted|running) ;; *) echo "$st"; return 0 ;; esac
        [ "$(date +%s)" -lt "$end" ] || { echo "timeout:$st"; return 1; }
        sleep 0.1
    done
}
"$WT" study "$T/s.json" --table "$T/cli.csv" --workers 2 > "$T/cli.json" 2> /dev/null
cut -d, -f1,3- "$T/cli.csv" > "$T/cli.nojob.csv"

DB=$T/st.db
# shellcheck disable=SC2086
start_wtd "$DB" --workers 2 $LEASE || { not_ok "wtd starts"; exit 1; }
sed 's|/impact/velocity", "distribution"|/impact/velocty", "distribution"|' "$T/s.json" > "$T/bad.json"
code=$(http POST /v1/studies -H 'Content-Type: application/json' --data-binary @"$T/bad.json")
is "$code" 422 "a pointer naming no case field: 422"
is "$(jq -r .error.path "$T/body")" /variables/0/path "... the error names /variables/0/path"
code=$(http POST /v1/studies -H 'Content-Type: application/json' --data-binary '{"base": ')
is "$code" 400 "malformed JSON: 400"

code=$(http POST /v1/studies -H 'Content-Type: application/json' --data-binary @"$T/s.json")
is "$code" 201 "POST /v1/studies: 201"
is "$(header Location)" /v1/studies/1 "... Location: /v1/studies/1"
is "$(jq -r '.members.total' "$T/body")" "$N" "... $N members"
code=$(http POST /v1/studies -H 'Content-Type: application/json' --data-binary @"$T/s.json")
is "$code" 200 "the same study again: 200 (idempotent)"
is "$(jq -r .id "$T/body")" 1 "... naming study 1"
is "$(wait_study 1 120)" succeeded "the study succeeds"
is "$(curl -s "$URL/v1/studies/1" | jq -c '[.progress, .members.succeeded, .members.failed]')" "[100,$N,0]" \
   "GET /v1/studies/1: progress 100, $N succeeded"
curl -s "$URL/v1/studies/1/table.csv" > "$T/srv.csv"
cut -d, -f1,3- "$T/srv.csv" > "$T/srv.nojob.csv"
check "the member table equals wt study's (but for the job column)" cmp -s "$T/cli.nojob.csv" "$T/srv.nojob.csv"
check "each member has its own job" sh -c "cut -d, -f2 $T/srv.csv | sed 1d | sort -u | wc -l | grep -qx $N"
curl -s "$URL/v1/studies/1/analysis" > "$T/srv.json"
check "the analysis equals wt study's" sh -c "jq -S .analyses $T/srv.json > $T/a1 && jq -S .analyses $T/cli.json > $T/a2 && cmp -s $T/a1 $T/a2"
code=$(http GET "/v1/jobs?study=1&limit=3")
is "$code:$(jq '.jobs | length' "$T/body")" 200:3 "GET /v1/jobs?study=1 lists the members as jobs"
job=$(jq -r '.jobs[0].id' "$T/body")
check "a member's stored result is its responses" sh -c "curl -s $URL/v1/jobs/$job/results | jq -e '.member == 0 and (.responses | length) == 2' > /dev/null"
code=$(http GET /v1/studies/99)
is "$code" 404 "an unknown study: 404"
code=$(http PUT /v1/studies/1)
is "$code" 405 "PUT /v1/studies/1: 405"

# DELETE: a large study stops expanding and its members not done are dismissed
sed "s/\"samples\": $N, \"seed\": 4/\"samples\": 1000000, \"seed\": 8/" "$T/s.json" > "$T/big.json"
code=$(http POST /v1/studies -H 'Content-Type: application/json' --data-binary @"$T/big.json")
is "$code" 201 "a 1,000,000-member study is accepted"
rss=$(ps -o rss= -p "$WTD_PID")
case ${WT_BUILD:-} in
*asan*) # AddressSanitizer's shadow memory and its 256 MiB quarantine of freed blocks are resident too
    ok "... and expanded lazily # SKIP resident memory (${rss} KiB) is AddressSanitizer's as much as wtd's" ;;
*) check "... and expanded lazily: wtd's resident memory ${rss} KiB < 100 MiB" [ "$rss" -lt 102400 ] ;;
esac
sleep 1
code=$(http DELETE /v1/studies/2)
is "$code:$(jq -r .status "$T/body")" 200:dismissed "DELETE /v1/studies/2: dismissed"
i=0
while [ $i -lt 100 ] && [ "$(curl -s "$URL/v1/studies/2" | jq '.members.accepted + .members.running')" -gt 0 ]; do sleep 0.1; i=$((i + 1)); done
left=$(curl -s "$URL/v1/studies/2" | jq '.members.accepted + .members.running')
is "$left" 0 "... no member of it waits or runs any more"

# kill -9 in the middle of a study, restart: every member done once, the same analysis
sed 's/"seed": 4/"seed": 5/' "$T/s.json" > "$T/s5.json"
"$WT" study "$T/s5.json" > "$T/cli5.json" 2> /dev/null
code=$(http POST /v1/studies -H 'Content-Type: application/json' --data-binary @"$T/s5.json")
is "$code" 201 "a third study"
i=0
while [ $i -lt 200 ] && [ "$(curl -s "$URL/v1/studies/3" | jq .members.succeeded)" -lt $((N / 4)) ]; do sleep 0.05; i=$((i + 1)); done
kill -9 "$WTD_PID"
wait "$WTD_PID" 2>/dev/null
WTD_PID=
# shellcheck disable=SC2086
start_wtd "$DB" --workers 2 $LEASE || { not_ok "wtd restarts"; exit 1; }
is "$(wait_study 3 120)" succeeded "after kill -9 and a restart the study completes"
is "$(curl -s "$URL/v1/studies/3" | jq .members.succeeded)" "$N" "... every member succeeded"
curl -s "$URL/v1/studies/3/table.csv" > "$T/t3.csv"
check "... each member done once ($N rows, $N distinct jobs)" \
  sh -c "[ \$(sed 1d $T/t3.csv | wc -l) -eq $N ] && [ \$(cut -d, -f2 $T/t3.csv | sed 1d | sort -u | wc -l) -eq $N ]"
curl -s "$URL/v1/studies/3/analysis" > "$T/srv5.json"
check "... the analysis equals that of an uninterrupted run" \
  sh -c "jq -S .analyses $T/srv5.json > $T/b1 && jq -S .analyses $T/cli5.json > $T/b2 && cmp -s $T/b1 $T/b2"

# the clients: wtc study and wtclient.py's study calls, on an example study
ex=clients/examples/studies/sphere-velocity-grid.json
WT_URL=$URL sh clients/wtc study run "$ex" --table "$T/wtc.csv" > "$T/wtc.json"
is "$?" 0 "wtc study run: exit 0"
check "... prints the analysis" jq -e '.members.succeeded == 13 and (.analyses | length) == 2' "$T/wtc.json"
check "... and writes the member table" sh -c "[ \$(wc -l < $T/wtc.csv) -eq 14 ]"
sid=$(WT_URL=$URL sh clients/wtc study submit "$ex")
is "$sid" 4 "wtc study submit of the same study names it again"
WT_URL=$URL sh clients/wtc study status abc 2> /dev/null
is "$?" 2 "wtc study status abc: usage, exit 2"
WT_URL=$URL sh clients/wtc study submit "$T/bad.json" 2> /dev/null
is "$?" 3 "wtc study submit of an invalid study: exit 3"
python3 - "$URL" "$ex" > "$T/py.out" 2>&1 <<'PY'
import json, sys
sys.path.insert(0, "clients/python")
from wtclient import Client, WtError
c = Client(sys.argv[1])
doc = c.submit_study(open(sys.argv[2]).read())
assert doc["created"] is False and doc["id"] == "4", doc
done = c.wait_study(doc["id"], timeout=60)
assert done["status"] == "succeeded", done
rows = c.study_table(doc["id"]).splitlines()
assert len(rows) == 14 and rows[0].startswith("member,job,status,/impact/velocity"), rows[0]
an = c.study_analysis(doc["id"])
assert an["analyses"][0]["kind"] == "statistics", an
members = list(c.study_members(doc["id"], page=5))
assert len(members) == 13, len(members)
assert any(s["id"] == "4" for s in c.studies())
try:
    c.submit_study({"base": {}, "variables": [], "design": {"kind": "grid"}, "responses": []})
    raise SystemExit("an invalid study was accepted")
except WtError as e:
    assert e.status == 422 and e.path, e
print("python client ok")
PY
check "wtclient.py: submit_study, wait_study, study_table, study_analysis, study_members, studies, errors" grep -qx "python client ok" "$T/py.out"
# Idempotency-Key: the same key and document name the same study, another document is refused;
# and v50 over outcomes that separate is a result (no fit, the bracket), not an error
cat > "$T/sep.json" <<'J'
{"base": {"projectile": {"diameter": "0.25 in", "mass": "1.04 g"}, "impact": {"velocity": "600 ft/s"},
          "target": {"layers": [{"material": "gelatin-20", "thickness": "2 in"}]}, "outputs": ["penetration"]},
 "variables": [{"path": "/impact/velocity", "range": ["100 ft/s", "1500 ft/s"], "count": 8}],
 "design": {"kind": "grid"}, "responses": ["/penetration/outcome"],
 "analyses": [{"kind": "v50", "response": "/penetration/outcome"}]}
J
code=$(http POST /v1/studies -H 'Content-Type: application/json' -H 'Idempotency-Key: sep-1' --data-binary @"$T/sep.json")
is "$code" 201 "POST with an Idempotency-Key: 201"
sep=$(jq -r .id "$T/body")
code=$(http POST /v1/studies -H 'Content-Type: application/json' -H 'Idempotency-Key: sep-1' --data-binary @"$T/sep.json")
is "$code:$(jq -r .id "$T/body")" "200:$sep" "the same key and document: 200, the same study"
sed 's/"count": 8/"count": 9/' "$T/sep.json" > "$T/sep9.json"
code=$(http POST /v1/studies -H 'Content-Type: application/json' -H 'Idempotency-Key: sep-1' --data-binary @"$T/sep9.json")
is "$code:$(jq -r .error.code "$T/body")" 422:idempotency-key-reused "the same key with another document: 422 idempotency-key-reused"
python3 - "$URL" "$T/sep.json" "$T/sep9.json" "$sep" > "$T/pykey.out" 2>&1 <<'PY'
import sys
sys.path.insert(0, "clients/python")
from wtclient import Client, WtError
c = Client(sys.argv[1])
doc = c.submit_study(open(sys.argv[2]).read(), idempotency_key="sep-1")
assert doc["created"] is False and doc["id"] == sys.argv[4], doc
try:
    c.submit_study(open(sys.argv[3]).read(), idempotency_key="sep-1")
    raise SystemExit("a reused key was accepted")
except WtError as e:
    assert e.status == 422, e
print("python key ok")
PY
check "wtclient.py submit_study(idempotency_key=): the key's study again; 422 for another document" grep -qx "python key ok" "$T/pykey.out"
is "$(wait_study "$sep" 60)" succeeded "the separated grid's study succeeds"
curl -s "$URL/v1/studies/$sep/analysis" > "$T/sep.out"
check "... its v50 is fit none, complete separation, with the bracket, the variable and the event" \
  jq -e '.analyses[0] | .fit == "none" and .separation == "complete" and (.bracket_mps | length) == 2 and .variable == "/impact/velocity" and .perforated == ["perforated"]' "$T/sep.out"
# a second node on the shared store, started while the first expands a study, leaves the
# study's expansion to the holder of its lease: every member is submitted once
if [ "$WT_STORE" = postgresql ]; then
    sed 's/"seed": 4/"seed": 6/' "$T/s.json" > "$T/s6.json"
    code=$(http POST /v1/studies -H 'Content-Type: application/json' --data-binary @"$T/s6.json")
    is "$code" 201 "two nodes: a study posted to node a"
    sid=$(jq -r .id "$T/body")
    pb=$(free_port)
    # shellcheck disable=SC2086
    "$WTD" --listen "127.0.0.1:$pb" --db "$(store_of "$DB")" --node b --workers 1 --lease 2 --heartbeat 0.4 --sweep 0.3 \
        2>> "$T/wtd-b.log" &
    PIDB=$!
    i=0
    until curl -fs -o /dev/null "http://127.0.0.1:$pb/healthz" || [ $i -ge 200 ]; do sleep 0.05; i=$((i + 1)); done
    is "$(wait_study "$sid" 300)" succeeded "... node b started meanwhile; the study completes"
    curl -s "$URL/v1/studies/$sid/table.csv" > "$T/t6.csv"
    check "... each member once ($N rows, members 0..$((N - 1)), $N distinct jobs)" \
      sh -c "[ \$(sed 1d $T/t6.csv | cut -d, -f1 | sort -un | wc -l) -eq $N ] && [ \$(sed 1d $T/t6.csv | wc -l) -eq $N ] && [ \$(cut -d, -f2 $T/t6.csv | sed 1d | sort -u | wc -l) -eq $N ]"
    check "... no member submitted twice (no refused submission in either node's log)" \
      sh -c "! grep -q 'not submitted' $T/wtd.log $T/wtd-b.log"
    kill -TERM "$PIDB"
    wait "$PIDB"
fi
done_testing
