#!/bin/sh
# mk/symbols.sh - checks the names a library exports against the public API.
#
#   mk/symbols.sh wt  LIB.a   every global symbol is wt__* (internal to the solver) or a wt_*
#                             name that include/wt/*.h declares (the public API);
#   mk/symbols.sh wtd LIB.a   every global symbol starts with wtd_ (the server's own).
# Prints one line per stray symbol and exits 1 when there is any. Run when a library is built.
set -u
cd "$(dirname "$0")/.."
kind=$1 lib=$2

symbols=$(mktemp) api=$(mktemp)
trap 'rm -f "$symbols" "$api"' EXIT
# Names that open with two underscores are the implementation's, never the project's: the
# sanitizers' (__odr_asan.NAME from gcc -fsanitize=address, __asan_*, __sancov_*) are left out.
nm -g --defined-only "$lib" | awk 'NF == 3 && $3 !~ /^__/ { print $3 }' | sort -u > "$symbols"

case $kind in
wt)
    cat include/wt/*.h | grep -o '\bwt_[A-Za-z0-9_]*' | sort -u > "$api"
    stray=$(grep -v '^wt__' "$symbols" | comm -23 - "$api")
    why="neither wt__ (internal) nor declared in include/wt" ;;
wtd)
    stray=$(grep -v '^wtd_' "$symbols")
    why="does not start with wtd_" ;;
*)
    echo "usage: mk/symbols.sh wt|wtd LIB.a" >&2; exit 2 ;;
esac

[ -z "$stray" ] && exit 0
for s in $stray; do echo "symbols: $lib exports $s: $why"; done
exit 1
