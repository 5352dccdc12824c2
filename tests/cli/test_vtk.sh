#!/bin/sh
# tests/cli/test_vtk.sh - every VTK output of bin/wt opened with VTK's own readers (Debian's
# python3-vtk9, deploy/deps.sh test group; tests/lib/vtk_check.py says how the .pvd is read
# without ParaView): tract.vtk, strain.vtk and trajectory.vtk with vtkPolyDataReader, the
# frames of tract.tar and trajectory.tar with vtkXMLPolyDataReader, their point counts, array
# names and ranges against the result, and the .pvd's times. The tar archive on stdout holds
# the files that --dir writes, byte for byte; a case without what a format needs is refused.
set -u
: "${WT_BIN:=bin}"
wt=$WT_BIN/wt
py=/usr/bin/python3
[ -x "$py" ] || py=python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n_fail=0
ok() { echo "ok - $1"; }
nok() { echo "not ok - $1"; n_fail=$((n_fail + 1)); }
check() { if eval "$2"; then ok "$1"; else nok "$1"; fi; }

case=tests/cli/cases/tract-animation.json
check "the case solves" "$wt run $case > $tmp/result.json"
for s in tract strain trajectory; do
    check "wt run --section $s --format vtk" "$wt run --section $s --format vtk $case > $tmp/$s.vtk"
done
for s in tract trajectory; do
    check "wt run --section $s --format tar --dir DIR" "$wt run --section $s --format tar --dir $tmp/$s.d $case"
    check "wt run --section $s --format tar: an archive on stdout" "$wt run --section $s --format tar $case > $tmp/$s.tar"
    mkdir -p "$tmp/$s.x"
    check "  ... that tar(1) extracts" "tar -xf $tmp/$s.tar -C $tmp/$s.x"
    check "  ... into the files --dir wrote, byte for byte ($(ls "$tmp/$s.d" | wc -l) files)" "diff -r $tmp/$s.d $tmp/$s.x"
done
check "the cavity archive holds cavity.pvd and its frames" "test -f $tmp/tract.d/cavity.pvd && test -f $tmp/tract.d/cavity_0000.vtp"
check "the projectile archive holds projectile.pvd and its frames" \
    "test -f $tmp/trajectory.d/projectile.pvd && test -f $tmp/trajectory.d/projectile_0000.vtp"

if "$py" -c 'import vtkmodules.vtkIOXML' 2> /dev/null; then
    "$py" tests/lib/vtk_check.py "$tmp/result.json" "$tmp/tract.vtk" "$tmp/strain.vtk" "$tmp/trajectory.vtk" \
        "$tmp/tract.d" "$tmp/trajectory.d" > "$tmp/out" 2>&1
    cat "$tmp/out"
    grep -q '^not ok' "$tmp/out" && n_fail=$((n_fail + 1))
    grep -q '^ok' "$tmp/out" || nok "tests/lib/vtk_check.py ran"
else
    nok "python3-vtk9 is installed (sh deploy/deps.sh ensure test)"
fi

# what a format needs
jq '.outputs = ["penetration", "trajectory"]' "$case" > "$tmp/nobody.json"
"$wt" run --section trajectory --format tar "$tmp/nobody.json" > /dev/null 2> "$tmp/err"
check "trajectory.tar without the body section: exit 2, no-data naming the body section" \
    "[ \$? = 2 ] && jq -e '.error.code == \"no-data\" and (.error.message | test(\"body\"))' $tmp/err > /dev/null"
"$wt" run --section tract --format tar tests/cli/cases/no-penetration.json > /dev/null 2> "$tmp/err"
check "tract.tar without penetration: exit 2, no-data" "[ \$? = 2 ] && jq -e '.error.code == \"no-data\"' $tmp/err > /dev/null"
"$wt" run --section penetration --format tar "$case" > /dev/null 2> "$tmp/err"
check "penetration.tar: exit 2, unsupported" "[ \$? = 2 ] && jq -e '.error.code == \"unsupported\"' $tmp/err > /dev/null"
"$wt" run --section tract --format vtk --dir "$tmp/x" "$case" > /dev/null 2>&1
check "--dir with a one-file format: usage, exit 64" "[ \$? = 64 ]"

[ "$n_fail" = 0 ]
