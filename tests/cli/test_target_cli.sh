#!/bin/sh
# tests/cli/test_target_cli.sh - bin/wt's voxel file references: a header file and a raw data
# file relative to the case file are read in (the library, and so the server, takes inline
# grids only); errors name the field.
set -u
. "$(dirname "$0")/lib.sh"

mkdir -p "$tmp/cases/grids"
# 4 x 1 x 1 cells: myocardium, myocardium, blood, air
printf '\001\001\002\000' > "$tmp/cases/grids/lv.raw"
cat > "$tmp/cases/grids/lv.json" <<'J'
{"dimensions": [4, 1, 1], "spacing": ["1 mm", "2 mm", "2 mm"],
 "materials": [{"value": 1, "material": "myocardium"}, {"value": 2, "material": "blood"}],
 "data_file": "lv.raw"}
J
cat > "$tmp/cases/header.json" <<'J'
{"projectile": {"diameter": "1 mm"}, "impact": {"velocity": "100 m/s"}, "target": {"voxels": "grids/lv.json"},
 "outputs": ["penetration"]}
J
$wt validate "$tmp/cases/header.json" > "$tmp/res.json" 2> "$tmp/err"
check "header file + data file: validate exits 0" "[ $? -eq 0 ]"
check "the resolved case holds the grid inline (base64)" "jq -e '.target.voxels.data == \"AQECAA==\" and (.target.voxels | has(\"data_file\") | not)' $tmp/res.json > /dev/null"
check "the resolved case validates from anywhere" "(cd / && $wt validate $tmp/res.json > /dev/null)"
(cd / && $wt run "$tmp/cases/header.json") > "$tmp/out.json"
check "run from another directory: paths relative to the case file" "jq -e '.penetration.layers | map(.region) == [\"voxels/1\", \"voxels/2\"]' $tmp/out.json > /dev/null"
cat > "$tmp/cases/raw.json" <<'J'
{"projectile": {"diameter": "1 mm"}, "impact": {"velocity": "100 m/s"},
 "target": {"voxels": {"dimensions": [4, 1, 1], "spacing": ["1 mm", "2 mm", "2 mm"],
            "materials": [{"value": 1, "material": "myocardium"}, {"value": 2, "material": "blood"}],
            "data_file": "grids/lv.raw"}}}
J
check "data_file relative to the case file" "$wt validate $tmp/cases/raw.json | jq -e '.target.voxels.data == \"AQECAA==\"' > /dev/null"
sed 's/grids\/lv.raw/grids\/none.raw/' "$tmp/cases/raw.json" > "$tmp/cases/missing.json"
$wt validate "$tmp/cases/missing.json" > /dev/null 2> "$tmp/err"
check "missing data file: exit 2, io error at /target/voxels/data_file" \
    "[ $? -eq 2 ] && jq -e '.error.code == \"io\" and .error.path == \"/target/voxels/data_file\"' $tmp/err > /dev/null"
printf '\001\001\002' > "$tmp/cases/grids/short.raw"
sed 's/grids\/lv.raw/grids\/short.raw/' "$tmp/cases/raw.json" > "$tmp/cases/short.json"
$wt validate "$tmp/cases/short.json" > /dev/null 2> "$tmp/err"
check "short data file: exit 2 at /target/voxels/data" \
    "[ $? -eq 2 ] && jq -e '.error.path == \"/target/voxels/data\"' $tmp/err > /dev/null"
$wt validate - < "$tmp/cases/header.json" > /dev/null 2> "$tmp/err"
check "from stdin, paths are relative to the working directory (missing here: exit 2)" "[ $? -eq 2 ] && jq -e '.error.path == \"/target/voxels\"' $tmp/err > /dev/null"
(cd "$tmp/cases" && $wt validate - < header.json > /dev/null)
check "from stdin in the case's directory: found" "[ $? -eq 0 ]"
for f in lv-cylinder-3mm lv-wedge-7mm gelatin-water-inclusion; do
    jq '.model = {"dof": 1} | .projectile = {"diameter": "3 mm"}' "clients/examples/$f.json" > "$tmp/$f.json"
    check "example $f: its target validates with a sphere" "$wt validate $tmp/$f.json > /dev/null"
done
