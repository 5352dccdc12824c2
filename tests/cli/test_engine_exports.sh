#!/bin/sh
# tests/cli/test_engine_exports.sh - the Pulse and BioGears exports of the bleeding section are
# scenarios the engines run: checked against the engines' schemas and rules as transcribed in
# tests/lib/engine_replay.py (with the source file of each in the engine's repository), and the
# engines' stepping replayed: the volume they would deliver is bleeding.volume_lost_m3 within 5 %.
#
# The engines' schema files cannot be shipped with woundtract nor fetched by a test. When they
# are on the machine, the documents are also checked against them:
#   WT_PULSE_SCHEMA_DIR=.../pulse/src/schema   protoc (Debian protobuf-compiler) compiles
#       pulse/cdm/bind/*.proto and python3-protobuf parses the export as pulse.cdm.bind.ScenarioData
#   WT_BIOGEARS_XSD_DIR=.../core/share/xsd     xmllint (libxml2-utils) validates the export
#       against BioGearsDataModel.xsd
# otherwise those two checks are reported as skipped.
set -u
. "$(dirname "$0")/lib.sh"
run_checks() { "$@" > "$tmp/out" 2>&1; cat "$tmp/out"; grep -q '^not ok' "$tmp/out" && n_fail=$((n_fail + 1)); return 0; }

# the example, a case with its own patient files and interval, and one without penetration
cp clients/examples/lv-bleeding.json "$tmp/lv.json"
jq '.heart += {"export_interval": "50 ms", "pulse_patient_file": "Soldier.json", "biogears_patient_file": "Soldier.xml"}' \
    clients/examples/lv-bleeding.json > "$tmp/soldier.json"
cp tests/cli/cases/no-penetration.json "$tmp/none.json"
for c in lv soldier none; do
    $wt run "$tmp/$c.json" > "$tmp/$c.result" || nok "wt run $c"
    for f in pulse biogears; do
        $wt run --section bleeding --format $f "$tmp/$c.json" > "$tmp/$c.$f" || nok "wt run --format $f $c"
        echo "# $c.$f"
        run_checks $py tests/lib/engine_replay.py $f "$tmp/$c.$f" "$tmp/$c.result"
    done
done
p=$(jq -r '.PatientConfiguration.PatientFile' "$tmp/soldier.pulse")
[ "$p" = Soldier.json ] && ok "the Pulse patient file is set by the case (heart.pulse_patient_file)" || nok "pulse patient file from the case: $p"
n=$(jq '[.AnyAction[] | select(.AdvanceTime) | .AdvanceTime.Time.ScalarTime.Value] | map(select(. > 0.0599 and . < 0.0601)) | length' "$tmp/soldier.pulse")
m=$(jq '[.AnyAction[] | select(.AdvanceTime)] | length' "$tmp/soldier.pulse")
[ "$n" -ge $((m - 1)) ] && ok "export_interval 50 ms becomes advances of round(2.5) = 3 engine steps, 0.06 s ($n of $m; the last may be shorter)" ||
    nok "50 ms interval: $n of $m advances of 0.06 s"
[ "$(jq '[.AnyAction[] | .PatientAction.Hemorrhage.FlowRate.ScalarVolumePerTime.Value // empty] | max' "$tmp/none.pulse")" = 0 ] &&
    ok "no penetration: the Pulse scenario bleeds at 0 mL/s throughout" || nok "no penetration: zero rates"

# the engines' own schemas, when they are here
if [ -n "${WT_PULSE_SCHEMA_DIR:-}" ] && [ -f "$WT_PULSE_SCHEMA_DIR/pulse/cdm/bind/Scenario.proto" ] && command -v protoc > /dev/null; then
    mkdir -p "$tmp/py"
    (cd "$WT_PULSE_SCHEMA_DIR" && protoc -I . --python_out="$tmp/py" pulse/cdm/bind/*.proto) || nok "protoc compiles Pulse's .proto files"
    for c in lv soldier none; do
        if PYTHONPATH="$tmp/py" $py -c '
import sys
from google.protobuf import json_format
from pulse.cdm.bind import Scenario_pb2
m = Scenario_pb2.ScenarioData()
json_format.Parse(open(sys.argv[1]).read(), m)
assert m.WhichOneof("StartType") == "PatientConfiguration" and len(m.AnyAction) > 1
' "$tmp/$c.pulse" 2> "$tmp/perr"; then ok "$c.pulse parses as pulse.cdm.bind.ScenarioData (protoc + python3-protobuf)"
        else nok "$c.pulse parses as pulse.cdm.bind.ScenarioData: $(tail -1 "$tmp/perr")"; fi
    done
else
    ok "Pulse's ScenarioData parse # SKIP set WT_PULSE_SCHEMA_DIR to Pulse's src/schema"
fi
if [ -n "${WT_BIOGEARS_XSD_DIR:-}" ] && [ -f "$WT_BIOGEARS_XSD_DIR/BioGearsDataModel.xsd" ] && command -v xmllint > /dev/null; then
    for c in lv soldier none; do
        if xmllint --noout --schema "$WT_BIOGEARS_XSD_DIR/BioGearsDataModel.xsd" "$tmp/$c.biogears" 2> "$tmp/xerr"; then
            ok "$c.biogears validates against BioGears' BioGearsDataModel.xsd (xmllint)"
        else nok "$c.biogears validates against BioGearsDataModel.xsd: $(head -2 "$tmp/xerr")"; fi
    done
else
    ok "BioGears' XSD validation # SKIP set WT_BIOGEARS_XSD_DIR to BioGears' share/xsd"
fi
[ "$n_fail" -eq 0 ]
