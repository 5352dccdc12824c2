#!/bin/sh
# deploy/deps.sh - the Debian 12 packages woundtract needs, checked and (as root) installed.
#
#   sh deploy/deps.sh ensure [GROUP...]   install what is missing (root) or say what is (others)
#   sh deploy/deps.sh list [GROUP...]     print the package names
#
# Groups: build (compiler and libraries), test (what the test suite calls), browser (the
# viewer's JavaScript libraries, served by wtd from their Debian paths, and the browser and
# node that its tests drive; the tests' npm packages come from tests/browser/package-lock.json),
# bench (load generator), lint (cppcheck), fuzz (clang and its libFuzzer runtime, make fuzz).
# `ensure` with no group means build + test (make test adds browser).
set -eu

build_pkgs="gcc libc6-dev make pkg-config git ca-certificates libgsl-dev libjansson-dev libmicrohttpd-dev libsqlite3-dev libpq-dev nettle-dev libplplot-dev"
# postgresql: the server binaries (under `pg_config --bindir`) that the service tests run as
# their own throw-away cluster; util-linux: setpriv, to run initdb as the postgres user;
# python3-vtk9: VTK's own readers, which tests/cli/test_vtk.sh opens every VTK export with.
test_pkgs="curl jq python3 python3-jsonschema python3-protobuf python3-vtk9 protobuf-compiler libxml2-utils sqlite3 procps postgresql util-linux"
bench_pkgs="wrk"
lint_pkgs="cppcheck"
# libFuzzer (libclang_rt.fuzzer) comes with clang's runtime package
fuzz_pkgs="clang-14 libclang-rt-14-dev"
browser_pkgs="libjs-three libjs-chart.js chromium nodejs npm"

want() {
    groups="$*"
    [ -n "$groups" ] || groups="build test"
    for g in $groups; do
        case $g in
        build) echo $build_pkgs ;;
        test) echo $test_pkgs ;;
        browser) echo $browser_pkgs ;;
        bench) echo $build_pkgs $test_pkgs $bench_pkgs ;;
        lint) echo $lint_pkgs ;;
        fuzz) echo $fuzz_pkgs ;;
        all) echo $build_pkgs $test_pkgs $browser_pkgs $bench_pkgs $lint_pkgs $fuzz_pkgs ;;
        *) echo "deps.sh: unknown group '$g'" >&2; exit 2 ;;
        esac
    done
}

missing() {
    for p in $(want "$@"); do
        # a nodejs that bundles npm (NodeSource's) satisfies npm without Debian's package
        if [ "$p" = npm ] && command -v npm >/dev/null 2>&1; then continue; fi
        dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed$' || echo "$p"
    done | sort -u
}

# The tests start PostgreSQL clusters of their own on free ports: the Debian package's default
# cluster (main, port 5432) is not created by a later install, and one that exists is stopped
# and kept from starting at boot, so that nothing depends on it (root only; idempotent).
default_cluster_off() {
    [ "$(id -u)" -eq 0 ] || return 0
    mkdir -p /etc/postgresql-common/createcluster.d
    echo 'create_main_cluster = false' > /etc/postgresql-common/createcluster.d/woundtract.conf
    for conf in /etc/postgresql/*/main/start.conf; do
        [ -f "$conf" ] || continue
        echo disabled > "$conf"
        ver=$(basename "$(dirname "$(dirname "$conf")")")
        pg_ctlcluster "$ver" main stop > /dev/null 2>&1 || true
    done
}

cmd=${1:-ensure}
[ $# -gt 0 ] && shift
case $cmd in
list) want "$@" | tr ' ' '\n' | sort -u ;;
ensure)
    need=$(missing "$@" | tr '\n' ' ')
    default_cluster_off
    [ -z "${need% }" ] && exit 0
    if [ "$(id -u)" -ne 0 ]; then
        echo "woundtract needs these Debian packages: $need" >&2
        echo "install them with: sudo apt-get install --no-install-recommends $need" >&2
        exit 1
    fi
    echo "deps.sh: installing $need" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >&2
    # shellcheck disable=SC2086
    apt-get install -y -q --no-install-recommends $need >&2
    default_cluster_off
    ;;
*) echo "usage: deps.sh ensure|list [build|test|browser|bench|lint|fuzz|all]..." >&2; exit 2 ;;
esac
