#!/bin/sh
# clients/demo.sh - `make demo`: starts wtd on a free loopback port with a throw-away store,
# submits a case with wtc, waits for it, prints in plain words what was asked and what came
# back (the summary the server writes, the files it can serve), then stops wtd.
set -eu
: "${WT_BIN:=bin}"
dir=$(mktemp -d /tmp/wt-demo-XXXXXX)
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')
"$WT_BIN/wtd" --listen "127.0.0.1:$port" --db "$dir/wt.db" --workers 2 2> "$dir/wtd.log" &
pid=$!
trap 'kill "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; rm -rf "$dir"' EXIT INT TERM
export WT_URL="http://127.0.0.1:$port"
i=0
until curl -fs -o /dev/null "$WT_URL/healthz"; do
    i=$((i + 1)); [ $i -lt 100 ] || { cat "$dir/wtd.log" >&2; exit 1; }; sleep 0.05
done
case=clients/examples/lv-bleeding.json
cat <<TXT
1. Started the woundtract server (wtd) at $WT_URL, its job store in $dir.
2. Submitting $case: a 3 mm steel cylinder at 900 ft/s into the wall of a beating
   left ventricle; we ask for the penetration, the wound tract, the strain around it and
   the bleeding through it over 5 heart beats.
TXT
id=$(sh clients/wtc submit "$case")
echo "3. The server queued it as job $id and solved it: $(sh clients/wtc wait "$id")."
echo "4. Its summary (GET /v1/jobs/$id/summary; every number to 4 significant digits):"
curl -s "$WT_URL/v1/jobs/$id/summary" | sed 's/^/     /'
echo "5. The files it can serve for this job (GET /v1/jobs/$id lists them as links):"
curl -s "$WT_URL/v1/jobs/$id" | jq -r '.links[] | select(.rel == "alternate") | .href' |
    sed 's|.*/||' | paste -sd' ' | fold -s -w 88 | sed 's/^/     /'
echo "   e.g. bleeding.pulse is a Pulse scenario, tract.vtk and strain.vtk open in ParaView, tract.tar
     unpacks to cavity.pvd, the temporary cavity over time that ParaView plays, tract.csv opens in a spreadsheet."
echo "6. What produced it (GET /v1/jobs/$id/provenance): $(sh clients/wtc provenance "$id" | jq -r '"woundtract \(.solver.version), commit \(.solver.git_commit), \(.wall_s) s of solving"')"
kill -TERM "$pid"
wait "$pid" || true
trap 'rm -rf "$dir"' EXIT
echo "7. Stopped the server. The same solve without a server: bin/wt run --summary $case"
