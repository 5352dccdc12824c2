#!/bin/sh
# tests/cli/test_study_cli.sh - bin/wt study: the member table and analysis, the same table
# bit for bit whatever the worker count, --resume after a kill completing each member once,
# and the errors of an invalid study (exit 2, JSON error naming the field).
set -u
. "$(dirname "$0")/lib.sh"

cat > "$tmp/s.json" <<'J'
{"base": {"projectile": {"diameter": "0.25 in", "mass": "1.04 g"}, "impact": {"velocity": "600 ft/s"},
          "target": {"layers": [{"material": "gelatin-20", "thickness": "2 in"}]}, "outputs": ["penetration"]},
 "variables": [{"path": "/impact/velocity", "distribution": {"kind": "uniform", "low": "300 ft/s", "high": "900 ft/s"}},
               {"path": "/target/layers/0/thickness", "distribution": {"kind": "normal", "mean": "2 in", "sd": "0.2 in"}}],
 "design": {"kind": "lhs", "samples": 30000, "seed": 4},
 "responses": ["/penetration/outcome", "/penetration/depth_m"],
 "analyses": [{"kind": "v50", "response": "/penetration/outcome"}, {"kind": "statistics", "response": "/penetration/depth_m"}]}
J
"$wt" study "$tmp/s.json" --table "$tmp/t2.csv" --workers 2 > "$tmp/a2.json" 2> "$tmp/err"
check "wt study exits 0" "[ $? -eq 0 ]"
check "the table has a header and one row a member" "[ \$(wc -l < $tmp/t2.csv) -eq 30001 ]"
check "the header names member, job, status, inputs, responses" \
  "head -1 $tmp/t2.csv | grep -qx 'member,job,status,/impact/velocity,/target/layers/0/thickness,/penetration/outcome,/penetration/depth_m'"
check "rows are in member order" "cut -d, -f1 $tmp/t2.csv | sed 1d | awk '\$1 != NR - 1 { bad = 1 } END { exit bad }'"
check "the analysis has V50 in m/s and 30000 succeeded members" \
  "jq -e '.analyses[0].v50_mps > 140 and .analyses[0].v50_mps < 170 and .members.succeeded == 30000' $tmp/a2.json > /dev/null"
check "progress went to stderr" "grep -q '30000/30000 members' $tmp/err"
"$wt" study "$tmp/s.json" --table "$tmp/t1.csv" --workers 1 > "$tmp/a1.json" 2> /dev/null
check "one worker: the same table bit for bit" "cmp -s $tmp/t1.csv $tmp/t2.csv"
check "one worker: the same analysis" "cmp -s $tmp/a1.json $tmp/a2.json"

# kill -9 part-way, then resume: every member once, the same table as an uninterrupted run
"$wt" study "$tmp/s.json" --table "$tmp/t3.csv" --workers 2 > /dev/null 2>&1 &
pid=$!
i=0
while [ $i -lt 100 ] && [ "$(cat "$tmp/t3.csv" 2>/dev/null | wc -l)" -lt 3000 ]; do sleep 0.02; i=$((i + 1)); done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
rows=$(wc -l < "$tmp/t3.csv")
check "the killed run left a partial table ($rows lines)" "[ $rows -gt 1 ] && [ $rows -lt 30001 ]"
"$wt" study "$tmp/s.json" --table "$tmp/t3.csv" --workers 2 --resume > "$tmp/a3.json" 2> /dev/null
check "--resume completes the table: the same as an uninterrupted run" "cmp -s $tmp/t2.csv $tmp/t3.csv"
check "--resume: the same analysis" "cmp -s $tmp/a2.json $tmp/a3.json"

# v50 on outcomes that separate completely: no fit, the bracket and the reason, not an error
cat > "$tmp/sep.json" <<'J'
{"base": {"projectile": {"diameter": "0.25 in", "mass": "1.04 g"}, "impact": {"velocity": "600 ft/s"},
          "target": {"layers": [{"material": "gelatin-20", "thickness": "2 in"}]}, "outputs": ["penetration"]},
 "variables": [{"path": "/impact/velocity", "range": ["100 ft/s", "1500 ft/s"], "count": 8}],
 "design": {"kind": "grid"},
 "responses": ["/penetration/outcome"],
 "analyses": [{"kind": "v50", "response": "/penetration/outcome"}]}
J
"$wt" study "$tmp/sep.json" --table "$tmp/sep.csv" > "$tmp/sep.out" 2> /dev/null
check "separated grid: exit 0" "[ $? -eq 0 ]"
check "separated grid: fit none, separation complete, no error" \
  "jq -e '.analyses[0] | .fit == \"none\" and .separation == \"complete\" and (has(\"error\") | not) and .v50_mps == null and (.reason | test(\"separate completely\"))' $tmp/sep.out > /dev/null"
lo=$(awk -F, '$5 != "perforated" && NR > 1 { v = $4 } END { print v }' "$tmp/sep.csv")
hi=$(awk -F, '$5 == "perforated" && !h { h = $4 } END { print h }' "$tmp/sep.csv")
check "separated grid: the bracket is [highest non-perforating $lo, lowest perforating $hi] m/s" \
  "jq -e --argjson lo $lo --argjson hi $hi '.analyses[0].bracket_mps == [\$lo, \$hi] and .analyses[0].n_perforated == 5' $tmp/sep.out > /dev/null"
check "v50 entries name the variable and what perforated means" \
  "jq -e '.analyses[0] | .variable == \"/impact/velocity\" and .response == \"/penetration/outcome\" and .perforated == [\"perforated\"]' $tmp/sep.out > /dev/null"
py=/usr/bin/python3; [ -x "$py" ] || py=python3
check "the analyses validate against schema/analysis.schema.json" \
  "$py tests/lib/validate_json.py schema/analysis.schema.json s=$tmp/sep.out a=$tmp/a2.json > /dev/null"

# --resume runs the failed members again (and the missing ones), not the succeeded ones
awk -F, 'BEGIN { OFS = "," } NR == 3 { $3 = "failed"; $5 = "" } NR == 6 { $5 = "stale" } NR <= 7 { print }' "$tmp/sep.csv" > "$tmp/res.csv"
"$wt" study "$tmp/sep.json" --table "$tmp/res.csv" --resume > /dev/null 2> "$tmp/res.err"
check "--resume: the failed member 1 and the missing 6, 7 run again: 3 members" "grep -q '3/3 members' $tmp/res.err"
check "--resume: member 1 succeeded now, member 4's kept row untouched" \
  "[ \"\$(sed -n 3p $tmp/res.csv | cut -d, -f3)\" = succeeded ] && [ \"\$(sed -n 6p $tmp/res.csv | cut -d, -f5)\" = stale ]"

sed 's/"seed": 4/"seed": 5/' "$tmp/s.json" > "$tmp/s5.json"
"$wt" study "$tmp/s5.json" --table "$tmp/t2.csv" --resume > /dev/null 2> "$tmp/err5"
check "--resume with another seed's table: exit 2" "[ $? -eq 2 ]"
check "... saying the inputs are not this study's" "grep -q 'not this study' $tmp/err5"

sed 's|/impact/velocity", "distribution"|/impact/velocty", "distribution"|' "$tmp/s.json" > "$tmp/bad.json"
"$wt" study "$tmp/bad.json" > /dev/null 2> "$tmp/errb"
check "a pointer naming no case field: exit 2" "[ $? -eq 2 ]"
check "... the error names /variables/0/path" "jq -e '.error.path == \"/variables/0/path\"' $tmp/errb > /dev/null"
"$wt" study > /dev/null 2>&1
check "no study: usage, exit 64" "[ $? -eq 64 ]"
