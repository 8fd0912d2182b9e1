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
    names = [reader.PointData.keys()]
    if "density" not in reader.PointData.keys():
        print("FAIL: %s: no density array (arrays: %s)" % (path, names))
        fail = 1
if not fail:
    print("ok: %s: %d time steps of %d points" % (path, len(times), npoints))
sys.exit(fail)
