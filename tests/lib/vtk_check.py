#!/usr/bin/python3
# tests/lib/vtk_check.py - opens woundtract's VTK exports with VTK's own readers (Debian's
# python3-vtk9) and checks them against the result document they came from; one TAP line a
# check on stdout.
#
#   vtk_check.py RESULT.json TRACT.vtk STRAIN.vtk TRAJECTORY.vtk CAVITY_DIR PROJECTILE_DIR
#
# Legacy files: vtkPolyDataReader, which reads the active SCALARS and every FIELD array (the
# tract and strain files); the trajectory's path, one SCALARS or VECTORS block a series, is read
# with ReadAllScalars and ReadAllVectors on. Time series: ParaView opens a .pvd with vtkPVDReader, which is
# ParaView's, not VTK's (plain VTK 9.1's vtkXMLCollectionReader is not wrapped for Python):
# here the .pvd's XML is read as ParaView reads it (VTKFile type="Collection", one DataSet a
# time step with its timestep and file), each .vtp with vtkXMLPolyDataReader, and the times
# must increase, match each file's TimeValue and span the result's time line.
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import vtkmodules.vtkIOLegacy as legacy
import vtkmodules.vtkIOXML as xml

n_fail = 0
n = 0


def check(cond, name):
    global n_fail, n
    n += 1
    print(("ok - " if cond else "not ok - ") + name)
    if not cond:
        n_fail += 1


def close(a, b, tol):
    return abs(a - b) <= tol * max(1.0, abs(b))


def read_legacy(path, all_attributes=False):
    r = legacy.vtkPolyDataReader()
    r.SetFileName(path)
    if all_attributes:  # the trajectory's path has one SCALARS / VECTORS block a series
        r.ReadAllScalarsOn()
        r.ReadAllVectorsOn()
    r.Update()
    return r, r.GetOutput()


def arrays(pd):
    return {pd.GetArrayName(i): pd.GetArray(i) for i in range(pd.GetNumberOfArrays())}


def srange(a):
    lo, hi = a.GetRange(-1) if a.GetNumberOfComponents() > 1 else a.GetRange()
    return lo, hi


def finite_series(xs):
    """A series as the VTK holds it: null (no value) is 0 there, with strain_valid 0."""
    return [x if x is not None else 0.0 for x in xs]


res = json.load(open(sys.argv[1]))
tract, strain, traj, body = res["tract"], res["strain"], res["trajectory"], res["body"]
ns = len(tract["s_m"])
RING = 24

# ---- tract.vtk ----
r, o = read_legacy(sys.argv[2])
check(r.IsFilePolyData() == 1, "tract.vtk: vtkPolyDataReader reads POLYDATA")
check(o.GetNumberOfPoints() == ns * RING + ns, "tract.vtk: %d points = %d stations x (24 + 1)" % (o.GetNumberOfPoints(), ns))
check(o.GetNumberOfPolys() == 2 * RING * (ns - 1) + 2 * RING, "tract.vtk: %d triangles (tube and end fans)" % o.GetNumberOfPolys())
check(o.GetNumberOfLines() == 1, "tract.vtk: the centre line is one polyline")
pd = arrays(o.GetPointData())
want = ["r_permanent_m", "s_m", "r_temporary_max_m", "r_damage_m", "r_initial_m", "material", "wall_radial",
        "wall_circumferential", "wall_axial", "wall_max_principal", "wall_max_principal_over_time", "strain_valid", "normals"]
check(all(k in pd for k in want), "tract.vtk: point data %s (got %s)" % (", ".join(want), ", ".join(sorted(pd))))
check(o.GetPointData().GetScalars() is not None and o.GetPointData().GetScalars().GetName() == "r_permanent_m",
      "tract.vtk: r_permanent_m is the active scalars")
for key, sec, src in [("r_permanent_m", tract, "r_permanent_m"), ("r_temporary_max_m", tract, "r_temporary_max_m"),
                      ("r_damage_m", tract, "r_damage_m"), ("s_m", tract, "s_m"), ("wall_radial", strain, "wall_radial"),
                      ("wall_circumferential", strain, "wall_circumferential"), ("wall_axial", strain, "wall_axial"),
                      ("wall_max_principal", strain, "wall_max_principal"),
                      ("wall_max_principal_over_time", strain, "wall_max_principal_over_time")]:
    if key not in pd:
        continue
    xs = finite_series(sec[src])
    lo, hi = srange(pd[key])
    check(close(lo, min(xs), 1e-12) and close(hi, max(xs), 1e-12),
          "tract.vtk: %s spans [%.6g, %.6g], the result's %s" % (key, lo, hi, src))
if "strain_valid" in pd:
    nulls = sum(1 for x in strain["wall_max_principal"] if x is None)
    got = sum(1 for i in range(0, o.GetNumberOfPoints() - ns, RING) if pd["strain_valid"].GetValue(i) == 0)
    check(got == nulls, "tract.vtk: strain_valid is 0 at the %d stations whose strain is null" % nulls)
names = o.GetFieldData().GetAbstractArray("material_names")
mats = sorted(set(tract["material"]))
check(names is not None and sorted(names.GetValue(i) for i in range(names.GetNumberOfValues())) == mats,
      "tract.vtk: field data material_names = %s" % mats)
if "material" in pd and names is not None:
    lo, hi = srange(pd["material"])
    check(pd["material"].GetDataTypeAsString() == "int" and lo == 0 and hi == names.GetNumberOfValues() - 1,
          "tract.vtk: material is an int index into material_names")
# a point on ring k lies r_permanent(k) from the centre line point k (radius floored at 1e-3 of its largest)
rp = tract["r_permanent_m"]
worst = 0.0
for k in range(ns):
    c = tract["centerline_m"][k]
    p = o.GetPoint(k * RING)
    d = math.dist(p, c)
    worst = max(worst, abs(d - max(rp[k], 1e-3 * max(rp))))
check(worst < 1e-12, "tract.vtk: ring k lies r_permanent_m[k] from centre line point k (worst %.2g m)" % worst)

# ---- strain.vtk ----
r, o = read_legacy(sys.argv[3])
offs = strain["offsets"]
check(o.GetNumberOfPoints() == len(offs) * ns * RING,
      "strain.vtk: %d points = %d offset cylinders x %d stations x 24" % (o.GetNumberOfPoints(), len(offs), ns))
check(o.GetNumberOfPolys() == len(offs) * 2 * RING * (ns - 1), "strain.vtk: %d triangles, open cylinders" % o.GetNumberOfPolys())
pd = arrays(o.GetPointData())
want = ["max_principal", "max_principal_over_time", "radial", "circumferential", "axial", "offset_m", "s_m", "strain_valid"]
check(all(k in pd for k in want), "strain.vtk: point data %s (got %s)" % (", ".join(want), ", ".join(sorted(pd))))
check(o.GetPointData().GetScalars() is not None and o.GetPointData().GetScalars().GetName() == "max_principal",
      "strain.vtk: max_principal is the active scalars (the colour ParaView opens with)")
if "max_principal" in pd:
    xs = finite_series([x for off in offs for x in off["max_principal"]])
    lo, hi = srange(pd["max_principal"])
    check(close(lo, min(xs), 1e-12) and close(hi, max(xs), 1e-12), "strain.vtk: max_principal spans the offsets' [%.6g, %.6g]" % (lo, hi))
if "offset_m" in pd:
    lo, hi = srange(pd["offset_m"])
    want_off = [off["offset_m"] for off in offs]
    check(close(lo, min(want_off), 1e-12) and close(hi, max(want_off), 1e-12), "strain.vtk: offset_m spans %s" % want_off)
# the cylinder at offset 0 is the deformed wall: its radius is the permanent radius within 1 %
k0 = [i for i, off in enumerate(offs) if off["offset_m"] == 0]
if k0:
    base = k0[0] * ns * RING
    worst = 0.0
    for k in range(1, ns - 1):
        d = math.dist(o.GetPoint(base + k * RING), tract["centerline_m"][k])
        worst = max(worst, abs(d / rp[k] - 1)) if rp[k] > 0 else worst
    check(worst < 0.01, "strain.vtk: the offset-0 cylinder is the permanent cavity wall (worst %.2g relative)" % worst)

# ---- trajectory.vtk ----
r, o = read_legacy(sys.argv[4], True)
nt = len(traj["t_s"])
check(o.GetNumberOfPoints() == nt and o.GetNumberOfLines() == 1, "trajectory.vtk: %d points on one polyline" % nt)
pd = arrays(o.GetPointData())
check(all(k in pd for k in ["t_s", "speed_mps", "depth_m", "axis_x", "velocity_mps"]),
      "trajectory.vtk: t_s, speed_mps, depth_m, axis_x, velocity_mps (got %s)" % ", ".join(sorted(pd)))
if "speed_mps" in pd:
    lo, hi = srange(pd["speed_mps"])
    check(close(hi, max(traj["speed_mps"]), 1e-12), "trajectory.vtk: speed up to %.6g m/s" % hi)


# ---- time series ----
def series(d, base, expect_np, t_end):
    pvd = os.path.join(d, base + ".pvd")
    root = ET.parse(pvd).getroot()
    check(root.tag == "VTKFile" and root.get("type") == "Collection", "%s.pvd: a VTKFile of type Collection" % base)
    steps = [(float(e.get("timestep")), e.get("file")) for e in root.iter("DataSet")]
    check(len(steps) >= 2, "%s.pvd: %d time steps" % (base, len(steps)))
    times = [t for t, _ in steps]
    check(all(b > a for a, b in zip(times, times[1:])), "%s.pvd: the times increase" % base)
    check(close(times[-1], t_end, 1e-9), "%s.pvd: the last time is %.6g s, the result's %.6g s" % (base, times[-1], t_end))
    bad_time = bad_np = 0
    frames = []
    for t, f in steps:
        rd = xml.vtkXMLPolyDataReader()
        rd.SetFileName(os.path.join(d, f))
        rd.Update()
        o = rd.GetOutput()
        tv = o.GetFieldData().GetArray("TimeValue")
        if tv is None or not close(tv.GetValue(0), t, 1e-15):
            bad_time += 1
        if o.GetNumberOfPoints() != expect_np or o.GetNumberOfPolys() == 0:
            bad_np += 1
        frames.append(o)
    check(bad_time == 0, "%s: every .vtp opens with vtkXMLPolyDataReader and its TimeValue is its .pvd time" % base)
    check(bad_np == 0, "%s: every frame has %d points and its triangles" % (base, expect_np))
    return times, frames


times, frames = series(sys.argv[5], "cavity", ns * RING + ns, max(tract["t_pass_s"]) + tract["temporary"]["tau_s"][-1])
pd = arrays(frames[-1].GetPointData())
check(all(k in pd for k in ["r_m", "s_m", "open", "material"]), "cavity: point data r_m, s_m, open, material")
lo, hi = srange(arrays(frames[0].GetPointData())["open"])
check(hi == 0 or times[0] < min(tract["t_pass_s"]), "cavity: at t = 0 no station is open yet")
lo, hi = srange(pd["open"])
check(lo == 1, "cavity: at the end every station is open")
rmax = max(srange(arrays(f.GetPointData())["r_m"])[1] for f in frames)
want = max(max(row) for row in tract["temporary"]["r_m"])
check(rmax <= want * (1 + 1e-12) and rmax > 0.5 * max(tract["r_temporary_max_m"]),
      "cavity: the largest r_m over the frames %.6g m is within the temporary cavity's %.6g m" % (rmax, want))
last = [x for row in tract["temporary"]["r_m"] for x in row[-1:]]
lo, hi = srange(pd["r_m"])
check(close(hi, max(last), 1e-9), "cavity: the last frame is the cavity at its last tau (%.6g m)" % hi)

surf = body["surface"]
times, frames = series(sys.argv[6], "projectile", len(surf["vertices_m"]), traj["t_s"][-1])
com = body["center_of_mass_m"]
# the centroid of the vertices, carried along: the position plus R (centroid - com)
cx = [sum(v[i] for v in surf["vertices_m"]) / len(surf["vertices_m"]) for i in range(3)]
worst = 0.0
for t, f in zip(times, frames):
    k = traj["t_s"].index(t)
    ax, ay, pos = traj["axis_x"][k], traj["axis_y"][k], traj["position_m"][k]
    az = [ax[1] * ay[2] - ax[2] * ay[1], ax[2] * ay[0] - ax[0] * ay[2], ax[0] * ay[1] - ax[1] * ay[0]]
    b = [cx[i] - com[i] for i in range(3)]
    want = [pos[i] + ax[i] * b[0] + ay[i] * b[1] + az[i] * b[2] for i in range(3)]
    npnt = f.GetNumberOfPoints()
    got = [sum(f.GetPoint(j)[i] for j in range(npnt)) / npnt for i in range(3)]
    worst = max(worst, math.dist(got, want))
check(worst < 1e-9, "projectile: each frame is the body surface at the sample's position and axes (worst %.2g m)" % worst)
fd = frames[-1].GetFieldData()
check(fd.GetArray("speed_mps") is not None and close(fd.GetArray("speed_mps").GetValue(0), traj["speed_mps"][-1], 1e-12),
      "projectile: the last frame carries the last speed as field data")
print("# %d checks, %d failed" % (n, n_fail))
sys.exit(1 if n_fail else 0)
