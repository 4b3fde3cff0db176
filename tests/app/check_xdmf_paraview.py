"""Opens a mesofrac XDMF file with ParaView's XDMF reader (run with pvbatch) and checks that the
points and every array arrive with finite ranges."""
import math
import sys

from paraview.simple import UpdatePipeline, XDMFReader

reader = XDMFReader(FileNames=[sys.argv[1]])
UpdatePipeline()
info = reader.GetDataInformation()
points = info.GetNumberOfPoints()
arrays = [reader.PointData[i] for i in range(len(reader.PointData))]
names = [a.GetName() for a in arrays]
ok = points > 0 and "eole_variance" in names and any(n.startswith("H_") for n in names)
for a in arrays:
    lo, hi = a.GetRange()
    ok = ok and math.isfinite(lo) and math.isfinite(hi)
print("points", points, "arrays", names)
sys.exit(0 if ok else 1)
