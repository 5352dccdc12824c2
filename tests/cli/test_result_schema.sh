#!/bin/sh
# tests/cli/test_result_schema.sh - schema/result.schema.json (JSON Schema 2020-12): the
# result of every example case and of the no-penetration, perforation and ricochet cases
# validates against it; each section has its one shape whatever the outcome; documents that
# break the contract are refused; the table of sections (`wt sections`) names every key of the
# schema with the unit of its description and no other (tests/lib/check_table_schema.py); the
# blood-loss example reads every result.
# Python: Debian's /usr/bin/python3 with python3-jsonschema (deploy/deps.sh test group).
set -u
. "$(dirname "$0")/lib.sh"

docs=
for c in clients/examples/*.json tests/cli/cases/*.json; do
    b=$(basename "$c" .json)
    if $wt run "$c" > "$tmp/$b.json" 2> "$tmp/$b.err"; then
        docs="$docs $b=$tmp/$b.json"
    else
        nok "wt run $c exits 0"; sed 's/^/# /' "$tmp/$b.err" | head -5
    fi
done
# shellcheck disable=SC2086
$py tests/lib/validate_json.py schema/result.schema.json $docs || true
v=$(sed -n 's/.*"schema_version": {"const": "\([^"]*\)".*/\1/p' schema/result.schema.json)
[ -n "$v" ] || v=$($py -c 'import json; print(json.load(open("schema/result.schema.json"))["properties"]["schema_version"]["const"])')
check "results carry the schema's version ($v)" "jq -e --arg v '$v' '.schema_version == \$v' $tmp/sphere-gelatin20.json > /dev/null"

# the outcomes
check "no-penetration case: outcome no_penetration" "jq -e '.penetration.outcome == \"no_penetration\"' $tmp/no-penetration.json > /dev/null"
check "perforation case: outcome perforated" "jq -e '.penetration.outcome == \"perforated\"' $tmp/perforation.json > /dev/null"
check "ricochet case: outcome ricochet" "jq -e '.penetration.outcome == \"ricochet\"' $tmp/ricochet.json > /dev/null"
# one shape whatever the outcome: the same keys in tract, strain and bleeding
for sec in tract strain bleeding; do
    a=$(jq -c ".$sec | keys" "$tmp/no-penetration.json") b=$(jq -c ".$sec | keys" "$tmp/lv-bleeding.json")
    check "$sec: the same keys without penetration as with it" "[ '$a' = '$b' ]"
done
check "no penetration: tract stations empty, length 0, reason no_penetration" \
    "jq -e '.tract | (.s_m | length) == 0 and (.r_permanent_m | length) == 0 and .length_m == 0 and .reason.code == \"no_penetration\"' $tmp/no-penetration.json > /dev/null"
check "no penetration: bleeding has its time series with zero flow and zero volume" \
    "jq -e '.bleeding | (.t_s | length) > 100 and (.flow_m3ps | all(. == 0)) and .volume_lost_m3 == 0 and .reason.code == \"no_penetration\"' $tmp/no-penetration.json > /dev/null"
check "no penetration: strain point queries null, beyond the tract" \
    "jq -e '.strain.points[0] | .beyond_tract and .max_principal == null' $tmp/no-penetration.json > /dev/null"
check "a bleeding wound: reason null, volume > 0" "jq -e '.bleeding.reason == null and .bleeding.volume_lost_m3 > 0' $tmp/lv-bleeding.json > /dev/null"
check "perforation: tract reaches the back face (perforated true, reason null)" \
    "jq -e '.tract.perforated and .tract.reason == null and (.tract.s_m | length) > 1' $tmp/perforation.json > /dev/null"
check "results with no warnings carry an empty warnings list" "jq -e '.warnings == []' $tmp/sphere-gelatin20.json > /dev/null"

# warnings: inputs outside the calibrated or validated range, each with its code and pointer
printf '{"projectile": {"diameter": "1 km", "material": "steel"}, "impact": {"velocity": "300 m/s"}, "outputs": ["penetration"]}' > "$tmp/w-km.json"
printf '{"projectile": {"diameter": "0.25 in", "material": "steel"}, "impact": {"velocity": "2000 ft/s"}, "outputs": ["penetration"]}' > "$tmp/w-fast.json"
$wt run "$tmp/w-km.json" > "$tmp/w-km.out"; $wt run "$tmp/w-fast.json" > "$tmp/w-fast.out"
check "a 1 km sphere: diameter_ratio at /projectile/diameter and depth_beyond_target at /penetration/depth_m" \
    "jq -e '[.warnings[] | [.code, .path]] == [[\"diameter_ratio\", \"/projectile/diameter\"], [\"depth_beyond_target\", \"/penetration/depth_m\"]]' $tmp/w-km.out > /dev/null"
check "the depth warning gives the depth in m and in (20 in block)" \
    "jq -e '.warnings[1].message | test(\"^depth 2[.0-9e+]* m = [.0-9e+]* in is beyond the 20 in gelatin blocks\")' $tmp/w-km.out > /dev/null"
check "2000 ft/s: velocity_outside_calibration at /impact/velocity, both units in the message (185-1750 ft/s)" \
    "jq -e '.warnings == [.warnings[0]] and (.warnings[0] | .code == \"velocity_outside_calibration\" and .path == \"/impact/velocity\" and (.message | contains(\"609.6 m/s = 2000 ft/s\") and contains(\"185-1750 ft/s\")))' $tmp/w-fast.out > /dev/null"
check "a polypropylene sphere: density_ratio at /projectile/density" \
    "jq -e '[.warnings[].code] == [\"density_ratio\"] and .warnings[0].path == \"/projectile/density\"' $tmp/polypropylene-threshold.json > /dev/null"
$py tests/lib/validate_json.py schema/result.schema.json "result with warnings=$tmp/w-km.out" || true

# documents that break the contract are refused
jq 'del(.tract.s_m)' "$tmp/no-penetration.json" > "$tmp/x-no-s.json"
jq '.tract.reason = "none"' "$tmp/lv-bleeding.json" > "$tmp/x-reason.json"
jq '.penetration.outcome = "bounced"' "$tmp/sphere-gelatin20.json" > "$tmp/x-outcome.json"
jq '. + {"depth": 1}' "$tmp/sphere-gelatin20.json" > "$tmp/x-key.json"
jq 'del(.schema_version)' "$tmp/sphere-gelatin20.json" > "$tmp/x-version.json"
$py tests/lib/validate_json.py --expect-invalid schema/result.schema.json "tract without s_m=$tmp/x-no-s.json" \
    "reason not an object=$tmp/x-reason.json" "unknown outcome=$tmp/x-outcome.json" "unknown top-level key=$tmp/x-key.json" \
    "no schema_version=$tmp/x-version.json" || true

# the cases: every example, and its resolved form, follows schema/case.schema.json; an angle without its unit does not
cases=
for c in clients/examples/*.json tests/cli/cases/*.json; do
    b=$(basename "$c" .json)
    $wt validate "$c" > "$tmp/$b.resolved" 2> /dev/null
    cases="$cases case-$b=$c resolved-$b=$tmp/$b.resolved"
done
# shellcheck disable=SC2086
$py tests/lib/validate_json.py schema/case.schema.json $cases || true
jq '.impact.yaw = 2' clients/examples/wedge-gelatin20.json > "$tmp/x-yaw.json"
jq '.impact.velocity = "150"' clients/examples/wedge-gelatin20.json > "$tmp/x-vel.json"
$py tests/lib/validate_json.py --expect-invalid schema/case.schema.json "case with a bare-number yaw=$tmp/x-yaw.json" || true
$wt run "$tmp/x-yaw.json" > /dev/null 2> "$tmp/x-yaw.err"
check "wt run refuses the bare-number yaw (exit 2, code unit, at /impact/yaw, suggesting \"2 deg\")" \
    "[ $? -eq 2 ] && jq -e '.error | .code == \"unit\" and .path == \"/impact/yaw\" and (.message | contains(\"\\\"2 deg\\\"\"))' $tmp/x-yaw.err > /dev/null"
$wt run "$tmp/x-vel.json" > /dev/null 2> "$tmp/x-vel.err"
check "wt run refuses a unit-less velocity string (exit 2, at /impact/velocity)" \
    "[ $? -eq 2 ] && jq -e '.error | .code == \"unit\" and .path == \"/impact/velocity\"' $tmp/x-vel.err > /dev/null"

# one description of the result: the table of sections (`wt sections`, every key with its unit,
# nested keys as paths) and the schema name the same keys with the same units
$wt sections > "$tmp/table.json"
if $py tests/lib/check_table_schema.py "$tmp/table.json" schema/result.schema.json > "$tmp/tab.out" 2>&1; then
    ok "the table of sections and the schema agree: $(tail -1 "$tmp/tab.out")"
else
    nok "the table of sections and the schema agree"; sed 's/^/# /' "$tmp/tab.out" | head -20
fi
check "the table names nested keys (penetration threshold/static_limit_mps in m/s, waves stations/*/u_m in m)" \
    "jq -e '(.[] | select(.name == \"penetration\") | .keys[] | select(.key == \"threshold/static_limit_mps\") | .unit == \"m/s\")
            and (.[] | select(.name == \"waves\") | .keys[] | select(.key == \"stations/*/u_m\") | .unit == \"m\")' $tmp/table.json > /dev/null"
jq '(.[] | select(.name == "body") | .keys[] | select(.key == "mass_kg") | .unit) = "g"' "$tmp/table.json" > "$tmp/tab-unit.json"
jq '[.[] | .keys |= map(select(.key != "threshold/sigma_c_pa"))]' "$tmp/table.json" > "$tmp/tab-missing.json"
jq '(.properties.body.properties.colour) = {"type": "string", "description": "paint"}' schema/result.schema.json > "$tmp/schema-extra.json"
$py tests/lib/check_table_schema.py "$tmp/tab-unit.json" schema/result.schema.json > "$tmp/t1.out"
check "a table unit the schema does not give is refused (body.mass_kg in g)" "[ $? -eq 1 ] && grep -q 'body.mass_kg: unit' $tmp/t1.out"
$py tests/lib/check_table_schema.py "$tmp/tab-missing.json" schema/result.schema.json > "$tmp/t2.out"
check "a schema key the table lacks is refused (penetration threshold/sigma_c_pa)" \
    "[ $? -eq 1 ] && grep -q 'penetration.threshold/sigma_c_pa: in the schema, not in the table' $tmp/t2.out"
$py tests/lib/check_table_schema.py "$tmp/table.json" "$tmp/schema-extra.json" > "$tmp/t3.out"
check "a schema key without a table row is refused (body.colour)" "[ $? -eq 1 ] && grep -q 'body.colour: in the schema, not in the table' $tmp/t3.out"

# the blood-loss example reads every result with a tract
for b in lv-bleeding sphere-gelatin10-tract no-penetration perforation ricochet; do
    if $py clients/python/bloodloss_example.py --result "$tmp/$b.json" > "$tmp/$b.bl" 2>&1; then
        ok "blood-loss example runs on $b: $(head -1 "$tmp/$b.bl" | cut -c1-100)"
    else
        nok "blood-loss example runs on $b"; sed 's/^/# /' "$tmp/$b.bl"
    fi
done
check "blood-loss example: integrated volume equals the solver's (lv-bleeding)" \
    "grep -Eq 'volume lost ([0-9.]+) mL \(solver: \1 mL\)' $tmp/lv-bleeding.bl"
check "blood-loss example: no penetration is reported with its reason" "grep -q 'no wound tract (no_penetration' $tmp/no-penetration.bl"
$py clients/python/bloodloss_example.py --result "$tmp/sphere-gelatin20.json" > /dev/null 2> "$tmp/nt.err"
check "blood-loss example: a result without a tract exits 3 and says so" "[ $? -eq 3 ] && grep -q 'no tract section' $tmp/nt.err"
[ "$n_fail" -eq 0 ]
