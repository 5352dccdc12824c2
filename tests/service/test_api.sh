#!/bin/sh
# tests/service/test_api.sh - the HTTP contract of wtd against a real server on a loopback
# port: submit, poll, fetch every output and the provenance, list with pagination, the
# idempotent resubmission, the Idempotency-Key rules, and every error code of DESIGN.md
# (400 404 405 409 413 415 422 429 503 with Retry-After) with the error body format.
. tests/service/lib.sh

start_wtd "$T/api.db" --workers 2 || { not_ok "wtd starts"; exit 1; }
ok "wtd starts on 127.0.0.1:$PORT"

# ---- submit, poll, results ----
sphere_case 1170 > "$T/case.json"
code=$(http POST /v1/jobs -H 'Content-Type: application/json' --data-binary @"$T/case.json")
is "$code" 201 "POST /v1/jobs answers 201"
id=$(jq -r .id "$T/body")
is "$(header Location)" "/v1/jobs/$id" "Location names the job"
is "$(jq -r .status "$T/body")" accepted "a new job is accepted"
is "$(jq -r .jobID "$T/body")" "$id" "statusInfo carries jobID (OGC API - Processes)"
st=$(wait_job "$id")
is "$st" succeeded "the job succeeds"
code=$(http GET "/v1/jobs/$id")
is "$code" 200 "GET /v1/jobs/ID"
is "$(jq -r '.progress' "$T/body")" 100 "progress 100 when succeeded"
check "created <= started <= finished" jq -e '.created <= .started and .started <= .finished' "$T/body"
check "links name results and provenance" jq -e '[.links[].href] | index("/v1/jobs/'"$id"'/results") and index("/v1/jobs/'"$id"'/provenance")' "$T/body"

code=$(http GET "/v1/jobs/$id/results")
is "$code" 200 "GET results"
cp "$T/body" "$T/result.json"
depth=$(jq -r .penetration.depth_m "$T/result.json")
check "result has penetration.depth_m > 0 ($depth)" jq -e '.penetration.depth_m > 0' "$T/result.json"
if [ -x "$WT_BIN/wt" ]; then
    "$WT_BIN/wt" run "$T/case.json" > "$T/cli.json" 2>/dev/null
    # bin/wt prints 12 significant digits, the store keeps 17: equal keys, numbers to 1e-11
    check "the stored result is what bin/wt run prints (numbers to 1e-11)" jq -n -e --slurpfile a "$T/cli.json" --slurpfile b "$T/result.json" '
        [$a[0] | paths(scalars)] as $pa | [$b[0] | paths(scalars)] as $pb |
        ($pa == $pb) and all($pa[]; . as $p | ($a[0] | getpath($p)) as $x | ($b[0] | getpath($p)) as $y |
            if ($x | type) == "number" then (($x - $y) | fabs) <= 1e-11 * ($x | fabs) + 1e-300 else $x == $y end)' 
fi

# every section as .json, the same object as the key of the result
for sec in penetration body trajectory tract strain bleeding waves; do
    if jq -e "has(\"$sec\")" "$T/result.json" > /dev/null; then
        code=$(http GET "/v1/jobs/$id/$sec.json")
        jq -S ".$sec" "$T/result.json" > "$T/want"
        jq -S . "$T/body" > "$T/got" 2>/dev/null
        check "$sec.json ($code) equals key $sec of the result" cmp -s "$T/want" "$T/got"
        code=$(http GET "/v1/jobs/$id/$sec")
        is "$code" 200 "$sec without extension is JSON"
    else
        code=$(http GET "/v1/jobs/$id/$sec.json")
        is "$code:$(jq -r .error.code "$T/body")" "404:no-such-output" "$sec absent from this result: 404 no-such-output"
    fi
done
# exports made from the stored result
code=$(http GET "/v1/jobs/$id/trajectory.csv")
is "$code" 200 "trajectory.csv"
rows=$(($(grep -c . "$T/body") - 1))
is "$rows" "$(jq '.trajectory.t_s | length' "$T/result.json")" "trajectory.csv has one row per trajectory sample"
is "$(header Content-Type | cut -d';' -f1)" text/csv "trajectory.csv is text/csv"
code=$(http GET "/v1/jobs/$id/trajectory.csv")
is "$code" 200 "trajectory.csv again (from the artifact cache)"
is "$(($(grep -c . "$T/body") - 1))" "$rows" "the cached export is the same"
code=$(http GET "/v1/jobs/$id/penetration.stl")
is "$code:$(jq -r .error.code "$T/body")" "404:format-unsupported" "a format a section does not have: 404"

# provenance
code=$(http GET "/v1/jobs/$id/provenance")
is "$code" 200 "GET provenance"
for k in solver.version solver.git_commit solver.build_flags libraries.gsl libraries.sqlite libraries.libmicrohttpd \
         libraries.jansson case_sha256 resolved_case started finished wall_s cpu_s host counters tolerances; do
    check "provenance has $k" jq -e ".$k != null" "$T/body"
done
check "provenance case_sha256 is 64 hex digits" jq -e '.case_sha256 | test("^[0-9a-f]{64}$")' "$T/body"
check "resolved case is SI (velocity a number)" jq -e '.resolved_case.impact.velocity | type == "number"' "$T/body"
# the methods and models that ran, from the result and from the resolved case
check "provenance: the 1-D job ran the closed form (methods.penetration)" \
    jq -e '.methods.penetration == {"method": "closed_form", "model": "1dof"}' "$T/body"
check "provenance: model.method and area_law as resolved" \
    jq -e '.tolerances.model.method == "closed_form" and (.tolerances.model.area_law | type) == "string" and .tolerances.model == .resolved_case.model' "$T/body"
check "provenance: the library entries used (steel, gelatin-20 with their properties)" \
    jq -e '.used.materials.steel.properties != null and .used.materials["gelatin-20"].properties != null' "$T/body"
code=$(http POST /v1/jobs --data-binary @clients/examples/sphere-surface-6dof.json)
id6=$(jq -r .id "$T/body")
is "$(wait_job "$id6")" succeeded "a 6-DOF surface job succeeds"
code=$(http GET "/v1/jobs/$id6/provenance")
check "provenance of the 6-DOF job: methods.penetration is surface, 6dof" \
    jq -e '.methods.penetration == {"method": "surface", "model": "6dof"}' "$T/body"
check "provenance of the 6-DOF job: area_law, surface elements and v_eps as resolved, ODE counters" \
    jq -e '.tolerances.model.method == "surface" and .tolerances.model.area_law == .resolved_case.model.area_law and .tolerances.model.surface_elements > 0 and .tolerances.model.v_eps > 0 and .counters.ode_steps > 0 and .counters.rhs_evals >= .counters.ode_steps' "$T/body"
check "provenance of the 6-DOF job: solver version, libraries and case hash" \
    jq -e '(.solver.version | length) > 0 and (.libraries.gsl | length) > 0 and (.case_sha256 | test("^[0-9a-f]{64}$")) and (.job_hash | test("^[0-9a-f]{64}$"))' "$T/body"

# ---- idempotency ----
code=$(http POST /v1/jobs --data-binary @"$T/case.json")
is "$code" 200 "the same case again: 200 with the existing job"
is "$(jq -r .id "$T/body")" "$id" "same job id"
sphere_case 1170.0 | sed 's/"0.25 in"/"6.35 mm"/' > "$T/case2.json"
code=$(http POST /v1/jobs --data-binary @"$T/case2.json")
is "$code:$(jq -r .id "$T/body")" "200:$id" "the same case in other units resolves to the same job"
sphere_case 1100 > "$T/c1100.json"
code=$(http POST /v1/jobs -H 'Idempotency-Key: k-1' --data-binary @"$T/c1100.json")
is "$code" 201 "new case with an Idempotency-Key: 201"
kid=$(jq -r .id "$T/body")
code=$(http POST /v1/jobs -H 'Idempotency-Key: k-1' --data-binary @"$T/c1100.json")
is "$code:$(jq -r .id "$T/body")" "200:$kid" "same key, same body: the same job"
code=$(http POST /v1/jobs -H 'Idempotency-Key: k-1' --data-binary @"$T/case.json")
is "$code:$(jq -r .error.code "$T/body")" "422:idempotency-key-reused" "same key, another body: 422"
# a request with the key still in progress (its body arriving slowly): 409
pad=$(head -c 6000 /dev/zero | tr '\0' ' ')
printf '%s%s' "$(sphere_case 1050)" "$pad" > "$T/slow.json"
curl -s -o "$T/slow.out" -w '%{http_code}' --limit-rate 3000 -H 'Idempotency-Key: k-slow' \
    --data-binary @"$T/slow.json" "$URL/v1/jobs" > "$T/slow.code" &
slow=$!
sleep 0.5
code=$(http POST /v1/jobs -H 'Idempotency-Key: k-slow' --data-binary @"$T/slow.json")
is "$code:$(jq -r .error.code "$T/body")" "409:idempotency-key-in-use" "same key while the first request is in progress: 409"
wait $slow
is "$(cat "$T/slow.code")" 201 "the slow first request is accepted"

# ---- list ----
for v in 900 910 920; do sphere_case $v | curl -s -o /dev/null --data-binary @- "$URL/v1/jobs"; done
code=$(http GET '/v1/jobs?limit=2')
is "$code" 200 "GET /v1/jobs"
is "$(jq '.jobs | length' "$T/body")" 2 "a page of 2"
next=$(jq -r '.links[] | select(.rel == "next") | .href' "$T/body")
check "a next link ($next)" test -n "$next"
code=$(http GET "$next")
first2=$(jq -r '.jobs[0].id' "$T/body")
check "the next page starts after the first" test "$first2" -gt 2
wait_idle 30
code=$(http GET '/v1/jobs?status=succeeded&limit=1000')
check "status filter: every job listed succeeded" jq -e '(.jobs | length) >= 6 and all(.jobs[]; .status == "succeeded")' "$T/body"
code=$(http GET '/v1/jobs?limit=100000')
is "$code:$(jq -r .error.path "$T/body")" "400:/query/limit" "limit over the maximum page: 400"
code=$(http GET '/v1/jobs?status=done')
is "$code" 400 "unknown status: 400"

# ---- materials and calibrations ----
code=$(http GET /v1/materials)
is "$code" 200 "GET /v1/materials"
check "the library lists gelatin-20 and steel" jq -e '[.materials[].name] | index("gelatin-20") and index("steel")' "$T/body"
code=$(http GET /v1/materials/gelatin-20)
is "$code:$(jq -r .name "$T/body")" "200:gelatin-20" "GET /v1/materials/gelatin-20"
check "an entry carries its density in SI" jq -e '[.. | numbers] | length > 0' "$T/body"
code=$(http GET /v1/materials/gelatin-2O)
is "$code" 404 "unknown material: 404"
check "with a did-you-mean" grep -q "did you mean 'gelatin-20'" "$T/body"
data=${WT_SHARED:-../shared}/data/gelatin20-spheres-wedge.csv
if [ -f "$data" ] && [ -x "$WT_BIN/wt" ]; then
    "$WT_BIN/wt" calibrate "$data" > "$T/cal.cli"
    code=$(http POST /v1/calibrations -H 'Content-Type: text/csv' --data-binary @"$data")
    is "$code" 200 "POST /v1/calibrations (text/csv)"
    for k in alpha_mps2 beta_per_s gamma_per_m rms_residual_m; do
        check "calibration $k equals wt calibrate's (1e-9)" jq -n -e --slurpfile a "$T/cal.cli" --slurpfile b "$T/body" \
            "((\$a[0].$k - \$b[0].$k) | fabs) <= 1e-9 * (\$a[0].$k | fabs) + 1e-12"
    done
    jq -n --rawfile c "$data" '{csv: $c}' > "$T/cal.json"
    code=$(http POST /v1/calibrations --data-binary @"$T/cal.json")
    check "POST /v1/calibrations as JSON gives the same alpha ($code)" jq -n -e --slurpfile a "$T/cal.cli" --slurpfile b "$T/body" \
        '(($a[0].alpha_mps2 - $b[0].alpha_mps2) | fabs) <= 1e-9 * ($a[0].alpha_mps2 | fabs)'
else
    ok "# SKIP no seed data table at $data"
fi
code=$(http POST /v1/calibrations -H 'Content-Type: text/csv' --data-binary 'velocity_fps,depth_in
1000,5')
is "$code" 422 "a calibration table of one point: 422"
code=$(http POST /v1/calibrations -H 'Content-Type: text/plain' --data-binary 'x')
is "$code" 415 "a calibration in text/plain: 415"
code=$(http POST /v1/calibrations --data-binary '{"csv": 5}')
is "$code:$(jq -r .error.path "$T/body")" "422:/csv" "a calibration document without csv text: 422 at /csv"

# ---- DELETE ----
code=$(http DELETE "/v1/jobs/$id")
is "$code:$(jq -r .error.code "$T/body")" "409:job-finished" "DELETE of a succeeded job: 409, the result is kept"

# ---- error codes ----
code=$(http POST /v1/jobs --data-binary '{"projectile": ')
is "$code:$(jq -r .error.code "$T/body")" "400:malformed-json" "malformed JSON: 400"
code=$(http POST /v1/jobs --data-binary '{"impact": {"velocity": "1 ft/s"}, "impact": {"velocity": "2 ft/s"}}')
is "$code" 400 "duplicate key: 400"
sphere_case "-5" > "$T/neg.json"
code=$(http POST /v1/jobs --data-binary @"$T/neg.json")
is "$code" 422 "invalid case: 422"
is "$(jq -r .error.path "$T/body")" "/impact/velocity" "422 names the field by its JSON pointer"
check "422 body has code and message" jq -e '.error.code != null and (.error.message | length) > 0' "$T/body"
code=$(http GET /v1/jobs/99999)
is "$code:$(jq -r .error.code "$T/body")" "404:not-found" "unknown job: 404"
code=$(http GET /v1/nothing)
is "$code" 404 "unknown route: 404"
code=$(http GET /v1/jobs/abc)
is "$code" 404 "a job id that is not a number: 404"
code=$(http PUT /v1/jobs)
is "$code" 405 "PUT /v1/jobs: 405"
is "$(header Allow)" "GET, HEAD, POST" "405 lists the allowed methods"
code=$(http POST /v1/jobs -H 'Content-Type: text/plain' --data-binary @"$T/case.json")
is "$code:$(jq -r .error.code "$T/body")" "415:unsupported-media-type" "text/plain body: 415"
code=$(http POST /v1/jobs -H 'Content-Encoding: gzip' --data-binary @"$T/case.json")
is "$code" 415 "gzip body: 415"
head -c 1100000 /dev/zero | tr '\0' ' ' > "$T/big"
code=$(http POST /v1/jobs -H 'Content-Type: application/json' --data-binary @"$T/big")
is "$code:$(jq -r .error.code "$T/body")" "413:payload-too-large" "a body over 1 MiB: 413 from Content-Length"
code=$(http POST /v1/jobs -H 'Transfer-Encoding: chunked' -H 'Content-Type: application/json' --data-binary @"$T/big")
is "$code" 413 "a chunked body over 1 MiB: 413"
# DELETE: 40 stress-wave jobs (tenths of a second apiece) submitted at once to one worker,
# then each dismissed; the ones still
# queued or running become 'dismissed' and never get a result, the others answer 409
stop_wtd
start_wtd "$T/del.db" --workers 1 || not_ok "wtd starts with one worker"
for a in $(seq 3000 3039); do acoustic_case "$a" > "$T/ac.$a"; done
seq 3000 3039 | xargs -P 16 -I{} curl -s --data-binary @"$T/ac.{}" "$URL/v1/jobs" | jq -r .id > "$T/del.ids"
for j in $(sort -n "$T/del.ids"); do
    curl -s -o "$T/del.$j" -w '%{http_code}\n' -X DELETE "$URL/v1/jobs/$j"
done > "$T/del.codes"
nd=$(grep -c '^200$' "$T/del.codes")
nf=$(grep -c '^409$' "$T/del.codes")
is "$((nd + nf))" 40 "40 DELETEs each answered 200 (dismissed: $nd) or 409 (already finished: $nf)"
check "at least one job was still queued or running and got dismissed" test "$nd" -gt 0
wait_idle 30
bad=0
for j in $(sort -n "$T/del.ids"); do
    if grep -q '"dismissed"' "$T/del.$j"; then
        st=$(curl -s "$URL/v1/jobs/$j" | jq -r .status)
        rc=$(curl -s -o /dev/null -w '%{http_code}' "$URL/v1/jobs/$j/results")
        [ "$st:$rc" = "dismissed:404" ] || bad=$((bad + 1))
    fi
done
is "$bad" 0 "every dismissed job stays dismissed and has no result"
jd=$(grep -l '"dismissed"' "$T"/del.[0-9]* | head -n 1)
if [ -n "$jd" ]; then
    code=$(http GET "/v1/jobs/$(jq -r .id "$jd")/results")
    is "$code:$(jq -r .error.code "$T/body")" "404:result-not-ready" "results of a dismissed job: 404 result-not-ready"
fi
code=$(http GET /readyz)
is "$code:$(jq -r .status "$T/body")" "200:ready" "/readyz: store writable, workers alive"
code=$(http GET /metrics)
is "$code" 200 "/metrics"
for m in 'wtd_jobs{status="succeeded"}' wtd_queue_length wtd_job_duration_seconds_bucket 'wtd_http_responses_total{code="201"}' \
         wtd_store_transactions_total; do
    check "/metrics has $m" grep -qF "$m" "$T/body"
done
stop_wtd

# ---- 429 and 503 with Retry-After: one worker, a backlog of one place ----
start_wtd "$T/q.db" --workers 1 --queue-max 1 --backlog-max 1 || not_ok "wtd starts with --backlog-max 1"
i=0
while [ $i -lt 64 ]; do echo "$i"; i=$((i + 1)); done |
    xargs -P 32 -I{} sh -c 'v=$((2000 + {})); printf "{\"projectile\": {\"diameter\": \"0.25 in\", \"material\": \"steel\"}, \"impact\": {\"velocity\": \"%s ft/s\"}}" $v |
        curl -s -D "'"$T"'/h{}" -o /dev/null -w "%{http_code}\n" --data-binary @- "'"$URL"'/v1/jobs"' > "$T/codes"
n429=$(grep -c '^429$' "$T/codes")
nok=$(grep -c '^201$' "$T/codes")
is "$((n429 + nok))" 64 "64 submissions to a one-place backlog: each 201 or 429 ($nok accepted, $n429 refused)"
check "some were refused with 429" test "$n429" -gt 0
ra=$(grep -l '429' "$T"/h* | head -n 1)
check "429 carries Retry-After" sh -c "grep -qi '^Retry-After: [1-9]' '$ra'"
stop_wtd
# 503: the store cannot be written (the database file made read-only under the server)
start_wtd "$T/ro.db" --workers 1 || not_ok "wtd starts"
chmod 444 "$T/ro.db" "$T/ro.db-wal" 2>/dev/null
if [ "$(id -u)" -eq 0 ]; then
    # root writes read-only files: fill the file system quota instead is not portable, so
    # revoke writing with the immutable bit when the file system has it
    chattr +i "$T/ro.db-wal" 2>/dev/null || true
fi
code=$(http POST /v1/jobs --data-binary @"$T/c1100.json")
if [ "$code" = 503 ]; then
    ok "store not writable: POST gets 503"
    check "503 carries Retry-After" test -n "$(header Retry-After)"
    code=$(http GET /readyz)
    is "$code" 503 "/readyz 503 while the store cannot be written"
else
    ok "# SKIP store could not be made unwritable here (got $code)"
fi
chattr -i "$T/ro.db-wal" 2>/dev/null || true
chmod 644 "$T/ro.db" "$T/ro.db-wal" 2>/dev/null
stop_wtd
done_testing
