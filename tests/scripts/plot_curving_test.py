"""locosim — test of scripts/plot_curving.py on a synthetic result of the spatial model.

Owns: writing a small netCDF-4-like HDF5 file with h5py (root /time and locosim_version, each
group with its own time dimension scale and its coordinate: /vehicle/position,
/track/curvature and /track/cant over `body` (or /bodies/track_curvature, /bodies/track_cant), /wheels/normal_load and
/wheels/y_over_q over `wheel` (1L, 1R, …), /axles/angle_of_attack and
/axles/lateral_displacement over `axle`, /track@start_chainage_m), then checking what
load_results() reads (chainage = position + start chainage, the carbody's column, the unit
conversions), that the script writes a PNG, and that a file without a dataset, with a wrong
unit or of the planar model exits 2.

Usage: plot_curving_test.py SCRIPTS_DIR WORK_DIR
Exit status 0 when every check passes, 1 otherwise (each failure printed).
"""

import os
import subprocess
import sys

import h5py
import numpy as np

scripts_dir, work = sys.argv[1:3]
sys.path.insert(0, scripts_dir)
import plot_curving  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


N = 201
AXLES = 6
WHEELS = [f"{a}{side}" for a in range(1, AXLES + 1) for side in "LR"]
BODIES = ["carbody", "bogie_front", "bogie_rear"] + [f"wheelset_{a}" for a in range(1, AXLES + 1)]
START = 15.5
SPEED = 14.0

t = np.linspace(0.0, 20.0, N)
position = SPEED * t
s = position + START
# A left curve of 1/300 m from 100 m to 200 m with 100 mm cant, zero elsewhere.
in_curve = (s >= 100.0) & (s <= 200.0)
curvature = np.where(in_curve, 1.0 / 300.0, 0.0)
cant = np.where(in_curve, 0.1, 0.0)


def write(path, skip=(), units=None, with_attribute=True, track_group="track/"):
    units = units or {}
    with h5py.File(path, "w") as f:
        f.attrs["locosim_version"] = "test"
        f.attrs["scenario"] = "synthetic_curve"
        f.attrs["description"] = "synthetic spatial result"
        root_time = f.create_dataset("time", data=t)
        root_time.attrs["units"] = "s"
        root_time.make_scale("time")

        def group(name, dim=None, labels=None):
            g = f.require_group(name)
            if "time" not in g:
                gt = g.create_dataset("time", data=t)
                gt.attrs["units"] = "s"
                gt.make_scale("time")
            if dim and dim not in g:
                if isinstance(labels[0], str):
                    c = g.create_dataset(dim, data=np.array(labels, dtype=h5py.string_dtype()))
                else:
                    c = g.create_dataset(dim, data=np.array(labels, dtype=np.int32))
                c.attrs["units"] = "1"
                c.make_scale(dim)
            return g

        def dataset(name, values, unit, dim=None, labels=None):
            if name in skip:
                return
            gname, _, var = name.partition("/")
            g = group(gname, dim, labels)
            d = g.create_dataset(var, data=values)
            d.attrs["units"] = units.get(name, unit)
            d.dims[0].attach_scale(g["time"])
            if dim:
                d.dims[1].attach_scale(g[dim])

        dataset("vehicle/position", position, "m")
        body_curvature = np.zeros((N, len(BODIES)))
        body_curvature[:, 0] = curvature
        body_curvature[:, 1] = 99.0  # a bogie's column: must not be taken for the carbody's
        body_cant = np.zeros((N, len(BODIES)))
        body_cant[:, 0] = cant
        prefix = track_group  # "track/" as the spatial model writes it, or "bodies/track_"
        dataset(prefix + "curvature", body_curvature, "1/m", "body", BODIES)
        dataset(prefix + "cant", body_cant, "m", "body", BODIES)
        loads = np.full((N, len(WHEELS)), 109.5e3)
        dataset("wheels/normal_load", loads, "N", "wheel", WHEELS)
        dataset("wheels/y_over_q", np.full((N, len(WHEELS)), 0.1), "1", "wheel", WHEELS)
        dataset("axles/angle_of_attack", np.full((N, AXLES), 2e-3), "rad", "axle", list(range(1, AXLES + 1)))
        dataset("axles/lateral_displacement", np.full((N, AXLES), 4e-3), "m", "axle", list(range(1, AXLES + 1)))
        if with_attribute:
            f.require_group("track").attrs["start_chainage_m"] = START


good = os.path.join(work, "curve.h5")
write(good)
data = plot_curving.load_results(good)
check(np.allclose(data["chainage"], position + START), "chainage = /vehicle/position + /track@start_chainage_m")
check(np.allclose(data["curvature"], curvature * 1e3), "carbody curvature in 1/km (not a bogie's column)")
check(np.allclose(data["cant"], cant * 1e3), "cant in mm")
check(np.allclose(data["normal_load"], 109.5), "Q in kN")
check(data["normal_load:labels"] == WHEELS, f"wheel labels {data['normal_load:labels']}")
check(np.allclose(data["angle_of_attack"], 2.0), "angle of attack in mrad")
check(np.allclose(data["lateral_displacement"], 4.0), "lateral displacement in mm")

png = os.path.join(work, "curve.png")
run = subprocess.run([sys.executable, os.path.join(scripts_dir, "plot_curving.py"), good, "-o", png],
                     capture_output=True, text=True)
check(run.returncode == 0, f"plot exit {run.returncode}: {run.stderr}")
check(run.stdout.strip() == png, f"prints the PNG path: {run.stdout!r}")
with open(png, "rb") as f:
    check(f.read(8) == b"\x89PNG\r\n\x1a\n", "writes a PNG")

# Default output name FILE_curving.png next to the file.
run = subprocess.run([sys.executable, os.path.join(scripts_dir, "plot_curving.py"), good], capture_output=True, text=True)
check(run.returncode == 0 and os.path.exists(os.path.join(work, "curve_curving.png")), f"default name: {run.stderr}")

# The track at each body under /bodies (track_curvature, track_cant) is read as well.
bodies_layout = os.path.join(work, "bodies_layout.h5")
write(bodies_layout, track_group="bodies/track_")
check(np.allclose(plot_curving.load_results(bodies_layout)["curvature"], curvature * 1e3), "/bodies/track_curvature")

# Without the attribute the chainage starts at the distance travelled (the default track).
no_attribute = os.path.join(work, "no_attribute.h5")
write(no_attribute, with_attribute=False)
check(np.allclose(plot_curving.load_results(no_attribute)["chainage"], position), "no start chainage: 0")


def refused(path, expected):
    run = subprocess.run([sys.executable, os.path.join(scripts_dir, "plot_curving.py"), path, "-o",
                          os.path.join(work, "refused.png")], capture_output=True, text=True)
    check(run.returncode == 2, f"{path}: exit {run.returncode}, expected 2")
    check(expected in run.stderr, f"{path}: message {run.stderr!r} lacks {expected!r}")


missing = os.path.join(work, "missing.h5")
write(missing, skip=("wheels/y_over_q",))
refused(missing, "missing dataset /wheels/y_over_q")
wrong_unit = os.path.join(work, "wrong_unit.h5")
write(wrong_unit, units={"axles/angle_of_attack": "deg"})
refused(wrong_unit, "/axles/angle_of_attack has units 'deg'")
planar = os.path.join(work, "planar.h5")
write(planar, skip=("track/curvature", "track/cant"), with_attribute=False)
refused(planar, "missing dataset /track/curvature or /bodies/track_curvature")
refused(os.path.join(work, "absent.h5"), "no such file")

for message in failures:
    print("FAIL:", message)
if failures:
    sys.exit(1)
print("curving plot test passed")
