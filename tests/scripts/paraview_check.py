# pvpython paraview_check.py FILE NPOINTS NSTEPS: ParaView opens FILE (an
# XDMF index or a .pvd series) and reads NPOINTS points at each of NSTEPS
# time steps; exits 1 otherwise.
import sys

from paraview.simple import OpenDataFile, UpdatePipeline

path, npoints, nsteps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = OpenDataFile(path)
if reader is None:
    print("FAIL: ParaView cannot open %s" % path)
    sys.exit(1)
times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
fail = 0
if len(times) != nsteps:
    print("FAIL: %s: %d time steps, expected %d" % (path, len(times), nsteps))
    fail = 1
for t in (times[0], times[-1]) if times else ():
    UpdatePipeline(time=t, proxy=reader)
    n = reader.GetDataInformation().GetNumberOfPoints()
    if n != npoints:
        print("FAIL: %s at t = %g: %d points, expected %d" % (path, t, n, npoints))
        fail = 1
    names = list(reader.PointData.keys())
    for want in ("velocity", "density", "pressure", "kind"):
        if want not in names:
            print("FAIL: %s: no %s array (arrays: %s)" % (path, want, names))
            fail = 1
    if "density" in names:
        # water at rest is near 1000 kg/m^3: a misread array is far off
        lo, hi = reader.PointData["density"].GetRange()
        if not (900.0 < lo <= hi < 1100.0):
            print("FAIL: %s at t = %g: density range [%g, %g]" % (path, t, lo, hi))
            fail = 1
if any(b <= a for a, b in zip(times, times[1:])):
    print("FAIL: %s: times not increasing: %s" % (path, times))
    fail = 1
if not fail:
    print("ok: %s: %d time steps of %d points" % (path, len(times), npoints))
sys.exit(fail)
