#!/bin/sh
# deploy/cluster.sh - a PostgreSQL job store and wtd nodes on one machine, without compose or
# systemd: for trying a cluster out, and for the benchmarks. Everything lives in DIR.
#
#   sh deploy/cluster.sh start [DIR [NODES]]   initdb (once) and start PostgreSQL on 127.0.0.1
#                                              and NODES nodes (3) on ports 8081...
#   sh deploy/cluster.sh scale DIR N           start or drain nodes until N run
#   sh deploy/cluster.sh drain DIR NAME        SIGTERM one node (drains, hands its leases back)
#   sh deploy/cluster.sh status DIR            the nodes, their ports and /metrics job counts
#   sh deploy/cluster.sh stop DIR              drain every node, then stop PostgreSQL
#
# WTD (bin/wtd) is the binary, WTD_ARGS extra options for every node, PGPORT the database's
# port (5544). initdb refuses root: as root, the cluster belongs to the postgres user.
set -eu
cmd=${1:-}
DIR=${2:-var/cluster}
: "${WTD:=bin/wtd}" "${PGPORT:=5544}" "${WTD_ARGS:=}"
PG_BIN=$(pg_config --bindir)
as_pg() { if [ "$(id -u)" -eq 0 ]; then setpriv --reuid=postgres --regid=postgres --init-groups "$@"; else "$@"; fi; }
store() { echo "postgresql://postgres@127.0.0.1:$PGPORT/wtd"; }
node_names() { ls "$DIR/nodes" 2>/dev/null | sed -n "s/\\.port$//p" | sort; }
alive() { [ -f "$DIR/nodes/$1.pid" ] && kill -0 "$(cat "$DIR/nodes/$1.pid")" 2>/dev/null; }

pg_up() {
    mkdir -p "$DIR/nodes"
    DIR=$(cd "$DIR" && pwd)
    if [ ! -d "$DIR/pg/data" ]; then
        mkdir -p "$DIR/pg"
        [ "$(id -u)" -ne 0 ] || chown postgres:postgres "$DIR/pg"
        as_pg "$PG_BIN/initdb" -D "$DIR/pg/data" -U postgres -A trust > "$DIR/pg/initdb.log"
    fi
    if ! "$PG_BIN/pg_isready" -q -h 127.0.0.1 -p "$PGPORT"; then
        as_pg "$PG_BIN/postgres" -D "$DIR/pg/data" -k "$DIR/pg" -p "$PGPORT" -c listen_addresses=127.0.0.1 \
            >> "$DIR/pg/postgres.log" 2>&1 &
        echo $! > "$DIR/pg/pid"
        i=0
        until "$PG_BIN/pg_isready" -q -h 127.0.0.1 -p "$PGPORT"; do i=$((i + 1)); [ $i -lt 100 ] || exit 1; sleep 0.1; done
    fi
    psql -X -q -h 127.0.0.1 -p "$PGPORT" -U postgres -At -c "SELECT 1 FROM pg_database WHERE datname = 'wtd'" postgres |
        grep -q 1 || psql -X -q -h 127.0.0.1 -p "$PGPORT" -U postgres -c "CREATE DATABASE wtd" postgres
}

node_up() { # NAME PORT
    # shellcheck disable=SC2086
    "$WTD" --listen "127.0.0.1:$2" --store "$(store)" --node "$1" $WTD_ARGS >> "$DIR/nodes/$1.log" 2>&1 &
    echo $! > "$DIR/nodes/$1.pid"
    echo "$2" > "$DIR/nodes/$1.port"
    i=0
    until curl -fs -o /dev/null "http://127.0.0.1:$2/healthz"; do i=$((i + 1)); [ $i -lt 100 ] || return 1; sleep 0.1; done
    echo "node $1: http://127.0.0.1:$2"
}

drain() { # NAME
    alive "$1" || { rm -f "$DIR/nodes/$1.pid"; return 0; }
    pid=$(cat "$DIR/nodes/$1.pid")
    kill -TERM "$pid"
    while kill -0 "$pid" 2>/dev/null; do sleep 0.1; done
    rm -f "$DIR/nodes/$1.pid"
    echo "node $1 drained"
}

scale() { # N
    n=0
    for name in $(node_names); do if alive "$name"; then n=$((n + 1)); else rm -f "$DIR/nodes/$name.pid"; fi; done
    k=1
    while [ "$n" -lt "$1" ]; do
        name=n$k
        if ! alive "$name"; then node_up "$name" $((8080 + k)); n=$((n + 1)); fi
        k=$((k + 1))
    done
    for name in $(node_names | sort -r); do
        [ "$n" -gt "$1" ] || break
        drain "$name"
        n=$((n - 1))
    done
}

case $cmd in
start) pg_up; scale "${3:-3}" ;;
scale) pg_up; scale "${3:?N}" ;;
drain) drain "${3:?NAME}" ;;
status)
    for name in $(node_names); do
        port=$(cat "$DIR/nodes/$name.port")
        if alive "$name"; then
            echo "$name :$port $(curl -s "http://127.0.0.1:$port/metrics" | awk '/^wtd_jobs\{/ { printf "%s ", $0 }')"
        else echo "$name :$port stopped"; fi
    done ;;
stop)
    for name in $(node_names); do drain "$name"; done
    if [ -f "$DIR/pg/pid" ]; then kill -INT "$(cat "$DIR/pg/pid")" 2>/dev/null || true; rm -f "$DIR/pg/pid"; fi ;;
*) sed -n '2,16p' "$0"; exit 2 ;;
esac
