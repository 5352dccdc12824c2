# tests/cli/lib.sh - sourced by the CLI tests (POSIX sh + jq): where wt is ($wt, an absolute path,
# so that a test may cd), python3 ($py), a scratch folder ($tmp) removed at exit, and the TAP
# checks: ok NAME, nok NAME, check NAME SHELL-CONDITION. $n_checks counts the checks, $n_fail
# the failed ones.
: "${WT_BIN:=bin}"
wt=$(cd "$WT_BIN" && pwd)/wt
py=/usr/bin/python3
[ -x "$py" ] || py=python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n_checks=0
n_fail=0
ok() { n_checks=$((n_checks + 1)); echo "ok - $1"; }
nok() { n_checks=$((n_checks + 1)); n_fail=$((n_fail + 1)); echo "not ok - $1"; }
check() { if eval "$2"; then ok "$1"; else nok "$1"; fi; }
