#!/usr/bin/python3
"""locosim — plot how the spatial locomotive model runs through a curve.

Owns: reading the curving channels of one result file of `locomotive_model.dimensions:
spatial` through locosim_results.py (the track's curvature and cant at the carbody
(/track/curvature, /track/cant over `body`; /bodies/track_curvature, /bodies/track_cant are
read too), the
wheel loads Q and the ratios Y/Q per wheel, the angle of attack and the lateral displacement
per axle, the distance travelled and the start chainage) and drawing them into one PNG,
written atomically, against the chainage of the locomotive frame origin,
s = /vehicle/position + /track@start_chainage_m:

  (a) track curvature [1/km] and cant [mm] at the carbody,
  (b) wheel loads Q [kN] per wheel (1L, 1R, …; left solid, right dashed),
  (c) Y/Q per wheel,
  (d) angle of attack per axle [mrad],
  (e) lateral displacement of each wheelset from the track centre line [mm].

The stretch where the carbody's track curvature is not zero is shaded in every panel.
Frames: the track-following frame (x along the track, y left, z up); curvature and cant > 0
for a left curve.

Usage: scripts/plot_curving.py FILE.h5 [-o OUT.png]   (default FILE_curving.png)

Exit status: 0 on success (the PNG path is printed), 2 on a missing or unreadable file, a
missing dataset or coordinate, or a unit other than the ones below.
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend must be chosen first)
import numpy as np  # noqa: E402

import locosim_plotting as lp  # noqa: E402
import locosim_results as lr  # noqa: E402

OUTPUT_SUFFIX = "_curving.png"

# Each quantity read: the datasets that may hold it (the first present is used: the spatial
# model writes the track at each body as /track/curvature and /track/cant; /bodies/track_*
# is read as well), its dimension besides time (None for a series) and the factor to the
# plotted unit for each unit accepted.
DATASETS = {
    "position": (["vehicle/position"], None, {"m": 1.0}),
    "curvature": (["track/curvature", "bodies/track_curvature"], "body", {"1/m": 1e3}),  # -> 1/km
    "cant": (["track/cant", "bodies/track_cant"], "body", {"m": 1e3, "mm": 1.0}),      # -> mm
    "normal_load": (["wheels/normal_load"], "wheel", {"N": 1e-3}),                     # -> kN
    "y_over_q": (["wheels/y_over_q"], "wheel", {"1": 1.0}),
    "angle_of_attack": (["axles/angle_of_attack"], "axle", {"rad": 1e3, "mrad": 1.0}),  # -> mrad
    "lateral_displacement": (["axles/lateral_displacement"], "axle", {"m": 1e3, "mm": 1.0}),  # -> mm
}

# The carbody's label on the `body` dimension (it is also the first body).
CARBODY = "carbody"

SPATIAL_ONLY = ("a curving plot needs a result of the spatial model "
                "(locomotive_model.dimensions: spatial)")


def _read(path, result, quantity):
    """(values over time [× dimension] in the plotted unit, coordinate labels or None)."""
    candidates, dimension, factors = DATASETS[quantity]
    name = next((c for c in candidates if result.has(c)), None)
    if name is None:
        raise lp.ResultError(f"{path}: missing dataset " + " or ".join(f"/{c}" for c in candidates) +
                             f"; {SPATIAL_ONLY}")
    group, _, var = name.rpartition("/")
    ds = result.group(group)
    variable = ds[var]
    units = lp.text(variable.attrs.get("units", ""))
    if units not in factors:
        raise lp.ResultError(f"{path}: dataset /{name} has units '{units}', expected "
                             + " or ".join(f"'{u}'" for u in factors))
    if "time" not in variable.dims:
        raise lp.ResultError(f"{path}: dataset /{name} is not over time")
    if dimension is None:
        if variable.ndim != 1:
            raise lp.ResultError(f"{path}: dataset /{name} should be a series over time")
        return np.asarray(variable.values, dtype=float) * factors[units], None
    if variable.ndim != 2 or dimension not in variable.dims:
        raise lp.ResultError(f"{path}: dataset /{name} should be over time and {dimension}, "
                             f"it is over {', '.join(variable.dims)}")
    variable = variable.transpose("time", dimension)
    labels = [lp.text(v) for v in ds[dimension].values]
    return np.asarray(variable.values, dtype=float) * factors[units], labels


def _start_chainage(path, result):
    """/track@start_chainage_m; else the resolved config's track.start_chainage_m; else 0
    (the default straight track, on which the chainage is the distance travelled)."""
    value = result.group_attr("track", "start_chainage_m") if result.has_group("track") else None
    if value is None:
        try:
            track = lr.config(path).get("track") or {}
            value = track.get("start_chainage_m", 0.0) if isinstance(track, dict) else 0.0
        except lp.ResultError:
            value = 0.0
    try:
        return float(np.asarray(value, dtype=float).reshape(-1)[0])
    except (TypeError, ValueError, IndexError) as exc:
        raise lp.ResultError(f"{path}: attribute /track@start_chainage_m is not a number") from exc


def load_results(path):
    """The channels the figure needs, in plotted units; ResultError with a clear message."""
    result = lp.open_result(path)
    data = {}
    for quantity in DATASETS:
        data[quantity], labels = _read(path, result, quantity)
        if labels is not None:
            data[quantity + ":labels"] = labels
    n = data["position"].shape[0]
    for quantity in DATASETS:
        if data[quantity].shape[0] != n:
            raise lp.ResultError(f"{path}: the {quantity} dataset has {data[quantity].shape[0]} rows, "
                                 f"/vehicle/position has {n}")
    if n == 0:
        raise lp.ResultError(f"{path}: no rows")
    for quantity in ("curvature", "cant"):
        bodies = data[quantity + ":labels"]
        data[quantity] = data[quantity][:, bodies.index(CARBODY) if CARBODY in bodies else 0]
    data["start_chainage_m"] = _start_chainage(path, result)
    data["chainage"] = data["position"] + data["start_chainage_m"]
    lp.read_titles(result, data)
    return data


# --------------------------------------------------------------------------- drawing


def _axle_colour(index):
    return lp.AXLE_COLOURS[index % len(lp.AXLE_COLOURS)]


def _wheel_style(label, index):
    """Colour of the wheel's axle (from the label's number, else by position), solid left,
    dashed right."""
    digits = "".join(c for c in label if c.isdigit())
    axle = int(digits) - 1 if digits else index // 2
    return _axle_colour(axle), ("--" if label.upper().endswith("R") else "-")


def _shade_curve(ax, data):
    s, curved = data["chainage"], np.abs(data["curvature"]) > 0.0
    if not curved.any():
        return
    edges = np.flatnonzero(np.diff(np.concatenate(([0], curved.astype(int), [0]))))
    for start, stop in zip(edges[::2], edges[1::2]):
        ax.axvspan(s[start], s[stop - 1], color="0.92", zorder=0, linewidth=0)


def _per_wheel(ax, data, name, ylabel, title):
    values, labels = data[name], data[name + ":labels"]
    for k, label in enumerate(labels):
        colour, style = _wheel_style(label, k)
        ax.plot(data["chainage"], values[:, k], color=colour, linestyle=style, linewidth=0.9, label=label)
    ax.set_ylabel(ylabel)
    ax.set_title(title, loc="left", fontsize=10)
    ax.legend(loc="upper right", ncol=max(1, len(labels) // 2), fontsize=7)


def _per_axle(ax, data, name, ylabel, title):
    values, labels = data[name], data[name + ":labels"]
    for k, label in enumerate(labels):
        ax.plot(data["chainage"], values[:, k], color=_axle_colour(k), linewidth=0.9, label=f"axle {label}")
    ax.axhline(0.0, color="black", linewidth=0.5)
    ax.set_ylabel(ylabel)
    ax.set_title(title, loc="left", fontsize=10)
    ax.legend(loc="upper right", ncol=max(1, len(labels)), fontsize=7)


def draw_figure(data):
    fig, axes = plt.subplots(5, 1, figsize=(11, 15), sharex=True)
    s = data["chainage"]
    ax = axes[0]
    ax.plot(s, data["curvature"], color="tab:blue", label="curvature")
    ax.set_ylabel("curvature [1/km]", color="tab:blue")
    ax.set_title("(a) Track at the carbody (> 0: left curve)", loc="left", fontsize=10)
    twin = ax.twinx()
    twin.plot(s, data["cant"], color="tab:red", linestyle="--", label="cant")
    twin.set_ylabel("cant [mm]", color="tab:red")
    _per_wheel(axes[1], data, "normal_load", "Q [kN]", "(b) Wheel loads Q (left solid, right dashed)")
    _per_wheel(axes[2], data, "y_over_q", "Y/Q [1]", "(c) Y/Q per wheel")
    _per_axle(axes[3], data, "angle_of_attack", "angle of attack [mrad]", "(d) Angle of attack per axle")
    _per_axle(axes[4], data, "lateral_displacement", "y [mm]",
              "(e) Lateral displacement of each wheelset from the track centre line (> 0: left)")
    for a in axes:
        _shade_curve(a, data)
        a.grid(True, linewidth=0.3)
    axes[-1].set_xlabel(f"chainage of the locomotive frame origin s [m] "
                        f"(distance travelled + start chainage {data['start_chainage_m']:g} m)")
    title = data["scenario"] + (f" — {data['description']}" if data["description"] else "")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.98))
    return fig


# --------------------------------------------------------------------------- command line


def parse_args(argv):
    parser = lp.argument_parser(
        "Plot the curving channels (track curvature and cant, wheel loads, Y/Q, angle of attack, "
        "lateral displacement) of a result of the spatial locomotive model against chainage.",
        OUTPUT_SUFFIX)
    return parser.parse_args(argv)


def plot(args):
    """Draws the figure of args.file and returns the PNG written."""
    data = load_results(args.file)
    return lp.write_png(args, OUTPUT_SUFFIX, lambda: draw_figure(data))


def main(argv=None):
    args = parse_args(argv)
    return lp.run("plot_curving.py", lambda: plot(args))


if __name__ == "__main__":
    sys.exit(main())
