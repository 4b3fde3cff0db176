"""Opens a mesofrac XDMF file with ParaView's XDMF reader (run with pvbatch) and checks that points
arrive and that the named arrays exist with finite ranges.

usage: pvbatch check_xdmf_paraview.py FILE.xdmf ARRAY [ARRAY ...]
"""
import math
import sys

from paraview.simple import UpdatePipeline, XDMFReader

reader = XDMFReader(FileNames=[sys.argv[1]])
UpdatePipeline()
info = reader.GetDataInformation()
points = info.GetNumberOfPoints()
arrays = {}
for data in (reader.PointData, reader.CellData):
    for i in range(len(data)):
        arrays[data[i].GetName()] = data[i].GetRange()
ok = points > 0
for name in sys.argv[2:]:
    ok = ok and name in arrays and all(math.isfinite(v) for v in arrays[name])
print("points", points, "arrays", sorted(arrays))
sys.exit(0 if ok else 1)
