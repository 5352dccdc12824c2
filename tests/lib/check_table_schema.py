#!/usr/bin/python3
"""check_table_schema.py TABLE.json SCHEMA.json - the table of result sections (`wt sections`,
solver/output/sections.c) against schema/result.schema.json: every key the table names for a
section (nested keys as paths "threshold/static_limit_mps", "*" for the elements of an array,
"key_point_*_m" for a numbered family) is a key of that section in the schema, every key of
the schema is in the table, and a key's unit in the table is the unit its schema description
ends with (", m/s", or ", m/s (note)"; the table writes "m3" for the schema's "m^3" and "1" for "dimensionless";
no unit in the table, none in the description). One line per mismatch; exit 1 when any."""
import json
import re
import sys

UNIT_RE = re.compile(r", ([^,]+?)(?: \([^()]*\))?$")


def schema_unit(table_unit):
    if table_unit == "1":
        return "dimensionless"
    return re.sub(r"([A-Za-z])(\d)", r"\1^\2", table_unit)


def main():
    table = json.load(open(sys.argv[1]))
    schema = json.load(open(sys.argv[2]))
    defs = schema.get("$defs", {})
    units = {schema_unit(k["unit"]) for s in table for k in s["keys"] if k.get("unit")}

    def resolve(node):
        while isinstance(node, dict) and "$ref" in node:
            target = dict(defs[node["$ref"].split("/")[-1]])
            if "description" in node:
                target["description"] = node["description"]
            node = target
        return node

    def walk(node, path, out, depth=0):
        node = resolve(node)
        if depth > 12 or not isinstance(node, dict):
            return
        for alt in ("oneOf", "anyOf", "allOf"):
            for a in node.get(alt, []):
                walk(a, path, out, depth + 1)
        members = list(node.get("properties", {}).items())
        for pat, v in node.get("patternProperties", {}).items():
            members.append((re.sub(r"^\^|\$$", "", pat).replace("[0-9]+", "*"), v))
        for k, v in members:
            p = path + [k]
            out.setdefault("/".join(p), resolve(v).get("description") or "")
            walk(v, p, out, depth + 1)
        if isinstance(node.get("items"), dict):
            walk(node["items"], path + ["*"], out, depth + 1)

    bad = 0
    for sec in table:
        name = sec["name"]
        keys = {}
        walk(schema["properties"].get(name, {}), [], keys)
        if not keys:
            print(f"{name}: no such section in the schema")
            bad += 1
            continue
        named = {}
        for k in sec["keys"]:
            named[k["key"]] = k.get("unit")
        for key, unit in named.items():
            if key not in keys:
                print(f"{name}.{key}: in the table, not in the schema")
                bad += 1
                continue
            m = UNIT_RE.search(keys[key])
            desc_unit = m.group(1) if m and m.group(1) in units | {"dimensionless"} else None
            want = schema_unit(unit) if unit else None
            if desc_unit != want:
                print(f"{name}.{key}: unit {unit!r} in the table, the schema's description says {desc_unit!r}")
                bad += 1
        for key in keys:
            if key not in named:
                print(f"{name}.{key}: in the schema, not in the table")
                bad += 1
    print(f"{sum(len(s['keys']) for s in table)} keys of {len(table)} sections checked, {bad} mismatches")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
