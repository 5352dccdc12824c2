#!/bin/sh
# tests/service/test_outputs.sh - every section x format that schema/openapi.yaml advertises
# for GET /v1/jobs/ID/{output} (read from the route's pattern), fetched over HTTP from a real
# wtd for cases that have the section (with data or empty) and cases that do not: 200 with the
# format's media type and a body in that format, or 404 with the documented error code.
set -u
. tests/service/lib.sh

pattern=$(sed -n 's/.*pattern: "^(\(penetration[^)]*\))(\\\\.(\([^)]*\)))?\$".*/\1 \2/p' schema/openapi.yaml)
sections=$(echo "${pattern% *}" | tr '|' ' ')
formats=$(echo "${pattern#* }" | tr '|' ' ')
check "openapi.yaml advertises the sections and formats" [ -n "$sections" -a -n "$formats" ]
case " $formats " in *" biogears "*) ok "biogears is among the advertised formats" ;; *) not_ok "biogears advertised" ;; esac

# The formats the exporter defines for each section (solver/output/report.c).
defined() { # SECTION FORMAT
    case $2 in
    json|csv) return 0 ;;
    vtk) case $1 in trajectory|tract|strain) return 0 ;; esac ;;
    stl) [ "$1" = tract ] && return 0 ;;
    tar) case $1 in trajectory|tract) return 0 ;; esac ;;
    pulse|biogears) [ "$1" = bleeding ] && return 0 ;;
    esac
    return 1
}
media_of() {
    case $1 in
    json|pulse) echo application/json ;; csv) echo text/csv ;; vtk) echo application/octet-stream ;;
    stl) echo model/stl ;; biogears) echo application/xml ;; tar) echo application/x-tar ;;
    esac
}
# The body is in its format: a first line each format starts with.
looks_like() { # FORMAT FILE
    case $1 in
    json|pulse) jq -e . "$2" > /dev/null ;;
    csv) head -c 1 "$2" | grep -q '[#a-z]' ;;
    vtk) head -1 "$2" | grep -q '^# vtk DataFile Version' ;;
    stl) head -1 "$2" | grep -q '^solid ' ;;
    biogears) sed -n 2p "$2" | grep -q '^<\|^<!--' ;;
    tar) tar -tf "$2" | grep -q '\.pvd$' ;;
    esac
}

start_wtd "$T/wt.db" --workers 2 || { not_ok "wtd starts"; done_testing; exit 1; }
cases="lv-bleeding=clients/examples/lv-bleeding.json sphere-gelatin20=clients/examples/sphere-gelatin20.json
no-penetration=tests/cli/cases/no-penetration.json waves-plane-strain=clients/examples/waves-plane-strain.json
gelatin10-tract=clients/examples/sphere-gelatin10-tract.json tract-animation=tests/cli/cases/tract-animation.json"
ids=
for nc in $cases; do
    name=${nc%%=*} file=${nc#*=}
    code=$(http POST /v1/jobs -H 'Content-Type: application/json' --data-binary "@$file")
    id=$(jq -r .id "$T/body")
    [ "$code" = 201 ] || [ "$code" = 200 ] || not_ok "submit $name # $code"
    ids="$ids $name=$id"
done
for ni in $ids; do
    name=${ni%%=*} id=${ni#*=}
    is "$(wait_job "$id" 120)" succeeded "$name job succeeds"
    curl -s "$URL/v1/jobs/$id/results" > "$T/$name.result"
done

n_req=0 n_200=0 n_404=0
for ni in $ids; do
    name=${ni%%=*} id=${ni#*=}
    for sec in $sections; do
        has=$(jq -r --arg s "$sec" 'has($s)' "$T/$name.result")
        # empty: the section has a station or time axis with no entries
        empty=$(jq -r --arg s "$sec" '.[$s] | if type == "object" then ((.s_m // .t_s) | if . == null then false else length == 0 end) else false end' "$T/$name.result")
        for f in $formats; do
            n_req=$((n_req + 1))
            code=$(http GET "/v1/jobs/$id/$sec.$f")
            got=$(jq -r '.error.code // empty' "$T/body" 2>/dev/null)
            if [ "$has" != true ]; then want=no-such-output
            elif ! defined "$sec" "$f"; then want=format-unsupported
            elif [ "$empty" = true ] && [ "$f" != json ] && [ "$f" != pulse ] && [ "$f" != biogears ]; then want=no-data
            # the projectile's surface over time needs the body section's surface
            elif [ "$sec.$f" = trajectory.tar ] && ! jq -e '.body.surface | type == "object"' "$T/$name.result" > /dev/null; then
                want=no-data
            else want=200
            fi
            if [ "$want" = 200 ]; then
                media=$(header Content-Type)
                if [ "$code" = 200 ] && [ "${media%%;*}" = "$(media_of "$f")" ] && looks_like "$f" "$T/body"; then
                    n_200=$((n_200 + 1))
                    echo "/v1/jobs/$id/$sec.$f $(media_of "$f")" >> "$T/$name.served"
                else
                    not_ok "$name $sec.$f: 200 $(media_of "$f") # got $code $media $(head -c 200 "$T/body")"
                fi
            elif [ "$code" = 404 ] && [ "$got" = "$want" ]; then
                n_404=$((n_404 + 1))
            else
                not_ok "$name $sec.$f: 404 $want # got $code $got"
            fi
        done
    done
done
ok "$n_req section x format requests over 6 cases: $n_200 answered 200 in their format, $n_404 a documented 404"
is "$((n_200 + n_404))" "$n_req" "every advertised section x format answers 200 or a documented 404"

# the job's links: every section and format it has, no other
for ni in $ids; do
    name=${ni%%=*} id=${ni#*=}
    curl -s "$URL/v1/jobs/$id" | jq -r '.links[] | select(.rel == "alternate") | "\(.href) \(.type)"' | sort > "$T/$name.links"
    sort "$T/$name.served" > "$T/$name.want" 2> /dev/null || : > "$T/$name.want"
    check "$name: the job's links list every section and format that answers 200 ($(wc -l < "$T/$name.want")), no other" \
        cmp -s "$T/$name.links" "$T/$name.want"
done

# the summary over HTTP is the CLI's
id=$(echo "$ids" | tr ' ' '\n' | sed -n 's/^lv-bleeding=//p')
code=$(http GET "/v1/jobs/$id/summary?units=imperial")
"$WT_BIN/wt" run --summary --units imperial clients/examples/lv-bleeding.json > "$T/cli.summary"
is "$code $(header Content-Type | cut -d';' -f1)" "200 text/plain" "GET summary?units=imperial: 200 text/plain"
check "  ... the text of wt run --summary --units imperial" cmp -s "$T/body" "$T/cli.summary"
check "the summary gives the volume lost in fl oz to 4 significant digits" grep -Eq 'volume lost +0\.[0-9]{4} fl oz' "$T/body"
code=$(http GET "/v1/jobs/$id/summary")
check "GET summary defaults to SI" grep -q 'units: SI' "$T/body"
code=$(http GET "/v1/jobs/$id/summary?units=metric")
is "$code $(jq -r .error.code "$T/body")" "400 invalid-parameter" "GET summary?units=metric: 400 invalid-parameter"
check "the job links its summary" sh -c "curl -s '$URL/v1/jobs/$id' | jq -e '.links | any(.href == \"/v1/jobs/$id/summary\")' > /dev/null"

# the bleeding exports over HTTP are the CLI's
id=$(echo "$ids" | tr ' ' '\n' | sed -n 's/^lv-bleeding=//p')
curl -s "$URL/v1/jobs/$id/bleeding.biogears" > "$T/http.biogears"
"$WT_BIN/wt" run --section bleeding --format biogears clients/examples/lv-bleeding.json > "$T/cli.biogears"
check "bleeding.biogears over HTTP is the CLI's export" cmp -s "$T/http.biogears" "$T/cli.biogears"
curl -s "$URL/v1/jobs/$id/bleeding.pulse" | jq -S . > "$T/http.pulse"
"$WT_BIN/wt" run --section bleeding --format pulse clients/examples/lv-bleeding.json | jq -S . > "$T/cli.pulse"
check "bleeding.pulse over HTTP is the CLI's export" cmp -s "$T/http.pulse" "$T/cli.pulse"
# the VTK exports over HTTP are the CLI's, numbers and all
id=$(echo "$ids" | tr ' ' '\n' | sed -n 's/^tract-animation=//p')
for o in tract.vtk strain.vtk tract.tar trajectory.tar; do
    curl -s "$URL/v1/jobs/$id/$o" > "$T/http.$o"
    "$WT_BIN/wt" run --section "${o%.*}" --format "${o#*.}" tests/cli/cases/tract-animation.json > "$T/cli.$o"
    check "$o over HTTP is the CLI's export" cmp -s "$T/http.$o" "$T/cli.$o"
done
# the numbers as printed (not as jq reprints them): the same text from both
curl -s "$URL/v1/jobs/$id/tract.json" | grep -oE -- '-?[0-9][0-9.e+-]*' > "$T/http.s"
"$WT_BIN/wt" run --section tract tests/cli/cases/tract-animation.json | grep -oE -- '-?[0-9][0-9.e+-]*' > "$T/cli.s"
check "tract.json: the server prints every number as bin/wt does ($(wc -l < "$T/cli.s") numbers)" cmp -s "$T/http.s" "$T/cli.s"
# names outside the pattern
code=$(http GET "/v1/jobs/$id/tract.xyz")
is "$code $(jq -r .error.code "$T/body")" "404 format-unsupported" "an unknown format: 404 format-unsupported"
code=$(http GET "/v1/jobs/$id/tract.abcdefghijklmnopq")
is "$code $(jq -r .error.code "$T/body")" "404 not-found" "a format name longer than any: 404 not-found"
code=$(http GET "/v1/jobs/$id/bleeding.BIOGEARS")
is "$code $(jq -r .error.code "$T/body")" "404 not-found" "an upper-case format: 404 not-found"
done_testing
