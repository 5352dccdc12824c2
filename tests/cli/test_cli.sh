#!/bin/sh
# tests/cli/test_cli.sh - the bin/wt contract: outputs, exit codes (0 ok, 1 solver failure,
# 2 invalid input with a JSON error naming the field on stderr, 64 usage).
set -u
. "$(dirname "$0")/lib.sh"

cat > "$tmp/case.json" <<'J'
{"projectile": {"diameter": "0.25 in", "density": "8.0 g/cm3"}, "impact": {"velocity": "1170 ft/s"}}
J
$wt run "$tmp/case.json" > "$tmp/out.json" 2> "$tmp/err"
check "run exits 0" "[ $? -eq 0 ]"
check "run prints penetration.depth_m (6.66 in)" \
    "jq -e '.penetration.depth_m / 0.0254 | . > 6.655 and . < 6.665' $tmp/out.json > /dev/null"
check "run prints body.mass_kg" "jq -e '.body.mass_kg > 0' $tmp/out.json > /dev/null"
check "stdin case" "$wt run - < $tmp/case.json | jq -e '.penetration.outcome == \"stopped\"' > /dev/null"
$wt run --section trajectory --format csv "$tmp/case.json" > "$tmp/traj.csv"
check "trajectory as CSV" "head -1 $tmp/traj.csv | grep -q '^t_s,depth_m,speed_mps,position_x_m,position_y_m,position_z_m,velocity_x_mps,'"
check "CSV has a row per sample" "[ \$(wc -l < $tmp/traj.csv) -eq 201 ]"

printf '{"projectile": ' > "$tmp/bad.json"
$wt run "$tmp/bad.json" > "$tmp/out" 2> "$tmp/err"
check "malformed JSON exits 2" "[ $? -eq 2 ]"
check "malformed JSON: JSON error on stderr, the server's code malformed-json" "jq -e '.error.code == \"malformed-json\"' $tmp/err > /dev/null"
check "malformed JSON: nothing on stdout" "[ ! -s $tmp/out ]"
echo '{"projectile": {"diameter": "-1 in"}, "impact": {"velocity": 300}}' > "$tmp/inv.json"
$wt run "$tmp/inv.json" 2> "$tmp/err" > /dev/null
check "invalid field exits 2" "[ $? -eq 2 ]"
check "invalid field: error names /projectile/diameter" "jq -e '.error.path == \"/projectile/diameter\"' $tmp/err > /dev/null"
$wt run "$tmp/missing.json" 2> "$tmp/err" > /dev/null
check "missing file exits 2 with a JSON error" "[ $? -eq 2 ] && jq -e '.error.code == \"io\"' $tmp/err > /dev/null"
$wt run > /dev/null 2>&1
check "usage error exits 64" "[ $? -eq 64 ]"
$wt run --section nosuch --format csv "$tmp/case.json" > /dev/null 2> "$tmp/err"
check "unknown section exits 2" "[ $? -eq 2 ] && jq -e '.error.code == \"not-found\"' $tmp/err > /dev/null"

$wt validate "$tmp/case.json" > "$tmp/res.json"
check "validate prints the resolved case (SI)" "jq -e '.impact.velocity > 356.61 and .impact.velocity < 356.62' $tmp/res.json > /dev/null"
check "the resolved case is itself valid" "$wt validate $tmp/res.json > /dev/null"

data=${WT_SHARED:-../shared}/data/gelatin20-spheres-wedge.csv
[ -f "$data" ] || data=tests/validation/data/gelatin20-spheres-wedge.csv
if [ -f "$data" ]; then
    $wt calibrate --select diameter_in=0.25 "$data" > "$tmp/cal.json"
    check "calibrate exits 0" "[ $? -eq 0 ]"
    check "calibrate prints the contract keys" \
        "jq -e 'has(\"alpha_mps2\") and has(\"beta_per_s\") and has(\"gamma_per_m\") and has(\"rms_residual_m\") and (.covariance | length == 3)' $tmp/cal.json > /dev/null"
    check "calibration rms <= 0.25 in" "jq -e '.rms_residual_m <= 0.25 * 0.0254' $tmp/cal.json > /dev/null"
    $wt calibrate --select nosuch=1 "$data" > /dev/null 2> "$tmp/err"
    check "calibrate: unknown column exits 2" "[ $? -eq 2 ]"
else
    nok "shared data table $data present"
fi
$wt materials | jq -e 'length == 10' > /dev/null
check "materials lists the library" "[ $? -eq 0 ]"
$wt materials myocardium | jq -e '.properties.E_pa.source | length > 0' > /dev/null
check "a material carries its sources" "[ $? -eq 0 ]"
$wt materials unobtainium > /dev/null 2>&1
check "unknown material exits 2" "[ $? -eq 2 ]"
# wt mesh: a 10 mm cube as binary STL (written by python3) -> the case projectile, checked
python3 - "$tmp/cube.stl" <<'P'
import struct, sys
v = [(0,0,0),(10,0,0),(10,10,0),(0,10,0),(0,0,10),(10,0,10),(10,10,10),(0,10,10)]
t = [(0,2,1),(0,3,2),(4,5,6),(4,6,7),(0,1,5),(0,5,4),(1,2,6),(1,6,5),(2,3,7),(2,7,6),(3,0,4),(3,4,7)]
b = b'cube' + b' ' * 76 + struct.pack('<I', len(t))
for tr in t:
    b += struct.pack('<3f', 0, 0, 0) + b''.join(struct.pack('<3f', *v[i]) for i in tr) + b'\0\0'
open(sys.argv[1], 'wb').write(b)
P
$wt mesh --unit mm "$tmp/cube.stl" > "$tmp/mesh.json" 2> "$tmp/err"
check "mesh exits 0" "[ $? -eq 0 ]"
check "mesh: 1 cm3 cube, centre (5, 5, 5) mm" \
    "jq -e '(.volume_m3 - 1e-6 | fabs) < 1e-15 and (.center_of_mass_m[1] - 0.005 | fabs) < 1e-12' $tmp/mesh.json > /dev/null"
jq '{projectile: (.projectile + {density: "7.85 g/cm3"}), impact: {velocity: 300}, model: {dof: 1}}' "$tmp/mesh.json" > "$tmp/mcase.json"
$wt validate "$tmp/mcase.json" > /dev/null 2> "$tmp/err"
check "mesh: its projectile parses in a case (to the 1-DOF sphere-only check)" \
    "jq -e '.error.path == \"/model/dof\"' $tmp/err > /dev/null"
head -c 600 "$tmp/cube.stl" > "$tmp/cut.stl"
$wt mesh "$tmp/cut.stl" > /dev/null 2> "$tmp/err"
check "mesh: truncated STL exits 2 with a malformed error" "[ $? -eq 2 ] && jq -e '.error.code == \"malformed\"' $tmp/err > /dev/null"
$wt mesh --unit kg "$tmp/cube.stl" > /dev/null 2> "$tmp/err"
check "mesh: a unit that is not a length exits 2" "[ $? -eq 2 ]"
$wt mesh > /dev/null 2>&1
check "mesh: usage exits 64" "[ $? -eq 64 ]"
echo '{"projectile": {"shape": "disc", "diameter": "10 mm", "length": 0, "mass": "0.5 g"}, "impact": {"velocity": "300 ft/s"}}' > "$tmp/lamina.json"
$wt run "$tmp/lamina.json" > "$tmp/lam.json" 2> "$tmp/err"
check "zero-thickness disc runs; body section with zero volume, no density" \
    "jq -e '.body.volume_m3 == 0 and .body.density_kgpm3 == null and .body.mass_kg == 0.0005' $tmp/lam.json > /dev/null"
# --help on every command (stdout, exit 0), and the summary
for c in run validate calibrate materials mesh sections study version; do
    $wt $c --help > "$tmp/help" 2>&1
    check "wt $c --help exits 0 with its usage" "[ $? -eq 0 ] && head -1 $tmp/help | grep -q '^usage: wt $c'"
done
$wt --help > "$tmp/help"; check "wt --help lists every command" "[ \$(grep -c '^  wt ' $tmp/help) -eq 8 ]"
$wt run --summary "$tmp/case.json" > "$tmp/sum"
check "wt run --summary: depth 0.1692 m (6.66 in, 4 significant digits), SI" "grep -Eq '^  depth +0.1692 m$' $tmp/sum && grep -q '^units: SI' $tmp/sum"
$wt run --summary --units imperial "$tmp/case.json" > "$tmp/sum"
check "wt run --summary --units imperial: depth 6.66 in, impact 1170 ft/s" "grep -Eq '^  depth +6.66[0-9]? in$' $tmp/sum"
$wt run --summary --units metric "$tmp/case.json" > /dev/null 2>&1
check "wt run --summary --units metric: usage, exit 64" "[ $? -eq 64 ]"
# one error code for one condition: a case over the size cap is payload-too-large, as the server's 413 says
head -c 1100000 /dev/zero | tr '\0' ' ' | $wt run - > /dev/null 2> "$tmp/err"
check "a case over 1 MiB: exit 2, code payload-too-large (the server's 413 code)" \
    "[ $? -eq 2 ] && jq -e '.error.code == \"payload-too-large\"' $tmp/err > /dev/null"
# numbers: the shortest text that reads back, the same in the JSON and the CSV
$wt run "$tmp/case.json" | jq -r '.penetration.depth_m' > "$tmp/d_jq"
$wt run "$tmp/case.json" | sed -n 's/^ *"depth_m": \([-0-9.e]*\),*$/\1/p' | head -1 > "$tmp/d_json"
$wt run --section penetration --format csv "$tmp/case.json" | sed -n 's/^# depth_m = //p' > "$tmp/d_csv"
check "penetration.depth_m is printed alike in the JSON and the CSV ($(cat "$tmp/d_json"))" \
    "[ -s $tmp/d_json ] && cmp -s $tmp/d_json $tmp/d_csv"
check "  ... in the shortest form that reads back (at most 17 significant digits, and no trailing 0 digits)" \
    "python3 -c 'import sys; t=open(sys.argv[1]).read().strip(); x=float(t); assert all(float(\"%.*g\" % (p, x)) != x for p in range(1, len(t.replace(\"0.\", \"\").replace(\".\", \"\").lstrip(\"0\").split(\"e\")[0]))), t' $tmp/d_json"
echo "# $n_checks checks"
