#!/usr/bin/python3
"""vtk_readback.py PVD POINTS_CSV CELLS_CSV -- read a ParaView series back with
an independent reader (xml.etree for the .pvd collection, meshio for each
.vtu) and compare every array with the values the test computed itself:
  POINTS_CSV  frame,node,x,y,z,ux,uy,uz,vx,vy,vz,rx,ry,rz,ax,ay,az
  CELLS_CSV   frame,elem,axial_force
Exit status 0 when everything agrees to 1e-9 relative (the files hold 10
significant digits), 1 otherwise (with the reason), 2 when meshio is missing."""
import os
import sys
import xml.etree.ElementTree as ET

try:
    import meshio
    import numpy as np
except ImportError as e:
    print(f"vtk_readback: {e} (install python3-meshio: make deps)")
    sys.exit(2)

pvd, pts_csv, cells_csv = sys.argv[1:4]
root = ET.parse(pvd).getroot()
assert root.get("type") == "Collection", "not a Collection"
sets = root.find("Collection").findall("DataSet")
pts = np.loadtxt(pts_csv, delimiter=",", skiprows=1, ndmin=2)
cells = np.loadtxt(cells_csv, delimiter=",", skiprows=1, ndmin=2)
nframes = int(pts[:, 0].max()) + 1
if len(sets) != nframes:
    print(f"vtk_readback: {len(sets)} datasets in {pvd}, expected {nframes}")
    sys.exit(1)

def close(a, b, what):
    scale = max(1.0, float(np.abs(b).max()))
    err = float(np.abs(a - b).max()) / scale
    if not err < 1e-9:
        print(f"vtk_readback: {what}: relative error {err:.3e}")
        return False
    return True

ok = True
for k, ds in enumerate(sets):
    m = meshio.read(os.path.join(os.path.dirname(pvd), ds.get("file")))
    ref = pts[pts[:, 0] == k]
    ok &= close(m.points, ref[:, 2:5], f"frame {k} points")
    for name, c in (("displacement", 5), ("velocity", 8), ("rotation", 11), ("ice_axis", 14)):
        ok &= close(np.asarray(m.point_data[name]), ref[:, c:c + 3], f"frame {k} {name}")
    lines = [b for b in m.cells if b.type == "line"]
    if len(lines) != 1 or len(lines[0].data) != int((cells[:, 0] == k).sum()):
        print(f"vtk_readback: frame {k}: expected one block of line cells, one per element")
        sys.exit(1)
    ok &= close(np.asarray(m.cell_data["axial_force"][0]).reshape(-1), cells[cells[:, 0] == k][:, 2], f"frame {k} axial_force")
sys.exit(0 if ok else 1)
