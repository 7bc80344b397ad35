# Opens a upanel VTK series in ParaView (run by pvbatch from paraview_client_test.cc) and checks
# what a user would see: the .pvd's time steps (count and values) and the Cp range at the last
# step, and the .vtm's blocks (body with its components, wake) and their cell counts.
#
#   pvbatch paraview_check.py PVD VTM ARRAY MIN MAX COMPONENTS BODY_CELLS WAKE_CELLS TIME...
#
# Prints PARAVIEW_CHECK_OK and exits 0 when everything matches; prints what differs and exits 1.
import sys

from paraview import servermanager
from paraview.simple import PVDReader, UpdatePipeline, XMLMultiBlockDataReader

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def close(a, b):
    return abs(a - b) <= 1e-12 * max(1.0, abs(a), abs(b))


(pvd, vtm, array, lo, hi, components, body_cells, wake_cells) = sys.argv[1:9]
lo, hi = float(lo), float(hi)
components, body_cells, wake_cells = int(components), int(body_cells), int(wake_cells)
times = [float(t) for t in sys.argv[9:]]

# 1. The time series as ParaView plays it.
series = PVDReader(FileName=pvd)
steps = list(series.TimestepValues)
check(len(steps) == len(times), "pvd: %d time steps, expected %d" % (len(steps), len(times)))
for got, want in zip(steps, times):
    check(got == want, "pvd: time %r, expected %r" % (got, want))
UpdatePipeline(time=steps[-1], proxy=series)
names = [series.CellData[i].GetName() for i in range(len(series.CellData))]
check(array in names, "pvd: no cell array %s among %s" % (array, names))
if array in names:
    got_lo, got_hi = series.CellData[array].GetRange()
    check(close(got_lo, lo) and close(got_hi, hi),
          "pvd: %s range [%r, %r], expected [%r, %r]" % (array, got_lo, got_hi, lo, hi))

# 2. The multi-block of the last step.
blocks = XMLMultiBlockDataReader(FileName=[vtm])
blocks.UpdatePipeline()
data = servermanager.Fetch(blocks)
check(data.GetNumberOfBlocks() == 2, "vtm: %d top-level blocks, expected 2" % data.GetNumberOfBlocks())
body = data.GetBlock(0)
check(body.GetNumberOfBlocks() == components,
      "vtm: body has %d blocks, expected %d" % (body.GetNumberOfBlocks(), components))
cells = sum(body.GetBlock(i).GetNumberOfCells() for i in range(body.GetNumberOfBlocks()))
check(cells == body_cells, "vtm: body has %d cells, expected %d" % (cells, body_cells))
wake = data.GetBlock(1)
check(wake.GetNumberOfCells() == wake_cells,
      "vtm: wake has %d cells, expected %d" % (wake.GetNumberOfCells(), wake_cells))
name = data.GetMetaData(1).Get(data.NAME())
check(name == "wake", "vtm: second block named %r, expected 'wake'" % name)

if failures:
    for f in failures:
        print("PARAVIEW_CHECK_FAIL " + f)
    sys.exit(1)
print("PARAVIEW_CHECK_OK %d steps, %s in [%.6g, %.6g], %d components" %
      (len(steps), array, lo, hi, components))
