#!/bin/sh
# tests/cli/test_sections.sh - every example's result against the table of sections (`wt
# sections`, solver/output/sections.c): each top-level member is a section of the table, each
# key of a section is one of the table's keys for it, and a key with a unit (nested keys too,
# named by their path) ends in that unit's suffix; `wt run --section` refuses a section or a format the table does not have.
set -u
. "$(dirname "$0")/lib.sh"

$wt sections > "$tmp/table.json"
check "wt sections prints the table" "jq -e 'length == 9 and all(.[]; (.keys | length) > 0)' $tmp/table.json > /dev/null"
check "outputs come first, as a case names them" \
    "jq -e '[.[] | select(.output) | .name] == [\"penetration\", \"body\", \"trajectory\", \"tract\", \"strain\", \"bleeding\", \"waves\"]' $tmp/table.json > /dev/null"

# The suffix every unit of the table gives its keys (docs/architecture.md).
cat > "$tmp/suffix.json" <<'J'
{"m": "_m", "m/s": "_mps", "s": "_s", "rad": "_rad", "J": "_j", "kg": "_kg", "m3": "_m3", "m2": "_m2",
 "kg/m3": "_kgpm3", "kg m2": "_kgm2", "N": "_n", "N m": "_nm", "rad/s": "_radps", "Pa": "_pa",
 "m3/s": "_m3ps", "m3/(Pa s)": "_m3ppas", "Pa s": "_pas", "Hz": "_hz", "m/s2": "_mps2", "1/s": "_per_s",
 "1/m": "_per_m", "J/m": "_jpm", "J/m2": "_jpm2"}
J
check "every unit of the table has its suffix and every key ends in it" \
    "jq -e --slurpfile sx $tmp/suffix.json '[.[].keys[] | select(.unit != null and .unit != \"1\")]
       | all(.[]; (\$sx[0][.unit]) as \$x | \$x != null and (.key | endswith(\$x)))' $tmp/table.json > /dev/null"

# Members of a result not in the table: "section.key" per line (key_point_<i>_m matches
# key_point_*_m). schema_version and warnings describe the document, not a section
# (schema/result.schema.json).
cat > "$tmp/unknown.jq" <<'J'
($t[0] | map({(.name): [.keys[].key]}) | add) as $tab
| del(.schema_version, .warnings) | to_entries[]
| if ($tab[.key] == null) then .key
  else .key as $s | (.value | keys_unsorted[])
       | select(. as $k | $tab[$s] | map(if test("\\*") then ("^" + sub("\\*"; "[0-9]+") + "$") as $re | ($k | test($re)) else . == $k end) | any | not)
       | "\($s).\(.)"
  end
J
for f in clients/examples/*.json; do
    name=$(basename "$f" .json)
    if ! $wt run "$f" > "$tmp/r.json" 2> "$tmp/err"; then
        nok "$name runs"
        continue
    fi
    jq -r --slurpfile t "$tmp/table.json" -f "$tmp/unknown.jq" "$tmp/r.json" > "$tmp/unknown" 2>> "$tmp/err"
    check "$name: every section and key is in the table$(tr '\n' ' ' < "$tmp/unknown" | sed 's/^./ (not: &/; s/ $/)/')" \
        "[ ! -s $tmp/unknown ] && [ \$(jq 'keys | length' $tmp/r.json) -gt 0 ]"
done

cat > "$tmp/case.json" <<'J'
{"projectile": {"diameter": "0.25 in", "density": "8.0 g/cm3"}, "impact": {"velocity": "1170 ft/s"}}
J
$wt run --section penetration --format stl "$tmp/case.json" > /dev/null 2> "$tmp/err"
check "a format the table does not give the section: exit 2, unsupported" \
    "[ $? -eq 2 ] && jq -e '.error.code == \"unsupported\"' $tmp/err > /dev/null"
$wt run --section retardation "$tmp/case.json" > "$tmp/ret.json" 2> "$tmp/err"
check "a section that is not an output still exports (retardation)" "[ $? -eq 0 ] && jq -e '.reference_mass_kg > 0' $tmp/ret.json > /dev/null"
