#!/usr/bin/python3
"""locosim — plot one result file of `locosim run`.

Owns: reading the HDF5 result layout written by locosim (time, vehicle, per-axle,
control and friction channels) and drawing the six-panel overview figure of the
reference study (creep, traction coefficient, traction coefficient against creep,
torques, speeds, resistance) into one PNG, written atomically.

Usage: scripts/plot_results.py FILE.h5 [-o OUT.png] [--axle N]

Exit status: 0 on success (the PNG path is printed), 2 on a missing or unreadable
file, a missing dataset or a bad --axle.
"""

import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend must be chosen first)
import numpy as np  # noqa: E402

MS_TO_KMH = 3.6

# Series datasets (n,) and the units the conversions below assume.
SERIES = {
    "time": "s",
    "vehicle/speed": "m/s",
    "vehicle/resistance": "N",
    "friction/condition": "1",
}

# Per-axle datasets (n, n_axles); a single-axle file may store them as (n,).
PER_AXLE = {
    "axles/wheel_speed": "m/s",
    "axles/creep": "1",
    "axles/creep_target": "1",
    "axles/torque_ref": "N*m",
    "axles/torque_command": "N*m",
    "axles/torque": "N*m",
    "axles/mu_est": "1",
    "axles/mu_max": "1",
    "control/active": "1",
}

# Shading of friction conditions 1, 2, ... (condition 0 is the baseline, unshaded).
CONDITION_COLOURS = ["tab:cyan", "tab:olive", "tab:purple", "tab:brown", "tab:pink"]
# Points of the mu-against-creep panel, one colour per condition 0, 1, ...
CURVE_COLOURS = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:brown"]
OTHER_AXLES_STYLE = dict(color="0.6", linewidth=0.6, alpha=0.6)


class ResultError(Exception):
    """A result file that cannot be plotted; the message names file and dataset."""


# --------------------------------------------------------------------------- reading


def _text(value):
    """An HDF5 string attribute as str (h5py may return bytes)."""
    if isinstance(value, bytes):
        return value.decode("utf-8", errors="replace")
    return str(value)


def _dataset(h5, path, name, expected_units):
    if name not in h5 or not isinstance(h5[name], h5py.Dataset):
        raise ResultError(f"{path}: missing dataset /{name}")
    ds = h5[name]
    units = _text(ds.attrs.get("units", expected_units))
    if units != expected_units:
        raise ResultError(
            f"{path}: dataset /{name} has units '{units}', expected '{expected_units}'"
        )
    return ds[()]


def _as_columns(values, n, path, name):
    """Per-axle data as an (n, n_axles) array, whether stored 1-D or 2-D."""
    values = np.asarray(values)
    if values.ndim == 1 and values.shape[0] == n:
        return values.reshape(n, 1)
    if values.ndim == 2 and values.shape[0] == n:
        return values
    if values.ndim == 2 and values.shape[1] == n:  # stored axle-major
        return values.T
    raise ResultError(
        f"{path}: dataset /{name} has shape {values.shape}, expected ({n},) or ({n}, n_axles)"
    )


def load_results(path):
    """Reads the channels the figure needs; raises ResultError with a clear message."""
    if not os.path.exists(path):
        raise ResultError(f"{path}: no such file")
    if not os.path.isfile(path):
        raise ResultError(f"{path}: not a regular file")
    if not h5py.is_hdf5(path):
        raise ResultError(f"{path}: not an HDF5 file")
    try:
        h5 = h5py.File(path, "r")
    except OSError as exc:
        raise ResultError(f"{path}: cannot open HDF5 file: {exc}") from exc

    with h5:
        data = {name: _dataset(h5, path, name, units) for name, units in SERIES.items()}
        n = data["time"].shape[0]
        if data["time"].ndim != 1 or n == 0:
            raise ResultError(f"{path}: dataset /time is empty or not 1-D")
        for name in SERIES:
            data[name] = np.asarray(data[name]).reshape(-1)
            if data[name].shape[0] != n:
                raise ResultError(
                    f"{path}: dataset /{name} has {data[name].shape[0]} rows, /time has {n}"
                )
        for name, units in PER_AXLE.items():
            data[name] = _as_columns(_dataset(h5, path, name, units), n, path, name)
        n_axles = {data[name].shape[1] for name in PER_AXLE}
        if len(n_axles) != 1:
            raise ResultError(f"{path}: per-axle datasets disagree on the number of axles")

        if "friction" not in h5 or "condition_names" not in h5["friction"].attrs:
            raise ResultError(f"{path}: missing attribute /friction@condition_names")
        names = _text(h5["friction"].attrs["condition_names"])
        data["condition_names"] = [s.strip() for s in names.split(",")]
        data["scenario"] = _text(h5.attrs.get("scenario", os.path.basename(path)))
        data["description"] = _text(h5.attrs.get("description", ""))
        data["n_axles"] = n_axles.pop()
    return data


# --------------------------------------------------------------------------- helpers


def _spans(mask):
    """(start, stop) index pairs of the runs where mask is True; stop is exclusive."""
    edges = np.diff(np.concatenate(([0], mask.astype(np.int8), [0])))
    return zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1))


def _span_times(t, start, stop):
    return t[start], t[stop] if stop < len(t) else t[-1]


def condition_name(data, index):
    names = data["condition_names"]
    return names[index] if 0 <= index < len(names) else f"condition {index}"


def shade_friction(ax, data):
    """Shades where a friction condition other than the first is in force."""
    t, condition = data["time"], data["friction/condition"]
    for index in np.unique(condition):
        if index == 0:
            continue
        colour = CONDITION_COLOURS[(index - 1) % len(CONDITION_COLOURS)]
        label = f"{condition_name(data, index)} rail"
        for start, stop in _spans(condition == index):
            ax.axvspan(*_span_times(t, start, stop), color=colour, alpha=0.15,
                       linewidth=0, label=label)
            label = None  # one legend entry per condition


def mark_control_active(ax, t, active):
    """A thin strip along the bottom of the panel where the slip controller acts."""
    ax.fill_between(t, 0.0, 0.035, where=active != 0, step="post",
                    transform=ax.get_xaxis_transform(), color="tab:green",
                    alpha=0.5, linewidth=0, label="slip control active")


def plot_other_axles(ax, x, columns, axle, scale=1.0):
    """Every axle but the selected one, lightly, with one legend entry.

    x is the time series, or per-axle columns like `columns` (x against y per axle).
    """
    label = "other axles"
    for col in range(columns.shape[1]):
        if col == axle:
            continue
        x_col = x[:, col] if x.ndim == 2 else x
        ax.plot(x_col, columns[:, col] * scale, label=label, **OTHER_AXLES_STYLE)
        label = None


def finish_time_panel(ax, data, title, ylabel, legend_loc):
    shade_friction(ax, data)
    ax.set_title(title)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_xlim(data["time"][0], data["time"][-1])
    ax.grid(True, alpha=0.3)
    ax.legend(loc=legend_loc, fontsize=8)


# --------------------------------------------------------------------------- panels


def plot_creep(ax, data, axle):
    t = data["time"]
    plot_other_axles(ax, t, data["axles/creep"], axle)
    ax.plot(t, data["axles/creep"][:, axle], color="tab:blue", linewidth=1.2, label="creep")
    ax.plot(t, data["axles/creep_target"][:, axle], color="black", linestyle="--",
            linewidth=1.0, label="creep target")
    mark_control_active(ax, t, data["control/active"][:, axle])
    finish_time_panel(ax, data, "Creep", "creep [1]", "upper right")
    bottom, top = ax.get_ylim()
    ax.set_ylim(bottom, top + 0.35 * (top - bottom))  # headroom for the legend


def plot_traction(ax, data, axle):
    t = data["time"]
    plot_other_axles(ax, t, data["axles/mu_est"], axle)
    ax.plot(t, data["axles/mu_est"][:, axle], color="tab:blue", linewidth=1.2,
            label="traction coefficient μ")
    ax.plot(t, data["axles/mu_max"][:, axle], color="tab:red", linestyle="--",
            linewidth=1.0, label="maximum possible μ")
    finish_time_panel(ax, data, "Traction coefficient", "traction coefficient [1]",
                      "lower right")


def plot_traction_vs_creep(ax, data, axle):
    creep, mu = data["axles/creep"], data["axles/mu_est"]
    plot_other_axles(ax, creep, mu, axle)
    condition = data["friction/condition"]
    for index in np.unique(condition):
        in_force = condition == index
        # NaN outside the condition breaks the line instead of joining distant runs.
        ax.plot(np.where(in_force, creep[:, axle], np.nan),
                np.where(in_force, mu[:, axle], np.nan),
                color=CURVE_COLOURS[index % len(CURVE_COLOURS)], linewidth=0.7,
                marker=".", markersize=1.5, label=f"{condition_name(data, index)} rail")
    ax.set_title("Traction coefficient against creep")
    ax.set_xlabel("creep [1]")
    ax.set_ylabel("traction coefficient [1]")
    ax.set_xlim(left=min(0.0, np.nanmin(creep[:, axle])))
    ax.set_ylim(bottom=min(0.0, np.nanmin(mu[:, axle])))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)


def plot_torque(ax, data, axle):
    t, knm = data["time"], 1e-3
    plot_other_axles(ax, t, data["axles/torque"], axle, knm)
    ax.plot(t, data["axles/torque_ref"][:, axle] * knm, color="black", linestyle="--",
            linewidth=1.0, label="reference torque")
    ax.plot(t, data["axles/torque"][:, axle] * knm, color="tab:blue", linewidth=1.2,
            label="realised torque")
    ax.plot(t, data["axles/torque_command"][:, axle] * knm, color="tab:orange",
            linewidth=0.6, label="torque command")
    finish_time_panel(ax, data, "Axle torque", "torque [kN·m]", "lower right")


def plot_speeds(ax, data, axle):
    t = data["time"]
    plot_other_axles(ax, t, data["axles/wheel_speed"], axle, MS_TO_KMH)
    ax.plot(t, data["vehicle/speed"] * MS_TO_KMH, color="black", linewidth=1.2,
            label="locomotive speed")
    ax.plot(t, data["axles/wheel_speed"][:, axle] * MS_TO_KMH, color="tab:blue",
            linewidth=1.0, label="wheel circumferential speed")
    finish_time_panel(ax, data, "Speeds", "speed [km/h]", "lower right")


def plot_resistance(ax, data):
    resistance = data["vehicle/resistance"] * 1e-3
    ax.plot(data["time"], resistance, color="tab:brown", linewidth=1.2,
            label="train resistance")
    finish_time_panel(ax, data, "Train resistance", "resistance [kN]", "lower right")
    # From zero, so a nearly constant resistance does not look like a large swing.
    bottom, top = ax.get_ylim()
    ax.set_ylim(min(0.0, bottom), max(top, 1.1 * np.nanmax(resistance)))


# --------------------------------------------------------------------------- figure


def draw_figure(data, axle):
    fig, axes = plt.subplots(3, 2, figsize=(14, 12))
    title = data["scenario"]
    if data["n_axles"] > 1:
        title += f" — axle {axle + 1} of {data['n_axles']}"
    if data["description"]:
        title += "\n" + data["description"]
    fig.suptitle(title, fontsize=13)

    plot_creep(axes[0, 0], data, axle)
    plot_traction(axes[0, 1], data, axle)
    plot_traction_vs_creep(axes[1, 0], data, axle)
    plot_torque(axes[1, 1], data, axle)
    plot_speeds(axes[2, 0], data, axle)
    plot_resistance(axes[2, 1], data)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return fig


def save_atomically(fig, out_path):
    """Writes to OUT.partial next to the target, then renames it into place."""
    partial = out_path + ".partial"
    try:
        fig.savefig(partial, dpi=110, format="png")
        os.replace(partial, out_path)
    except BaseException:
        if os.path.exists(partial):
            os.remove(partial)
        raise
    finally:
        plt.close(fig)


def default_output(path):
    root, ext = os.path.splitext(path)
    return (root if ext.lower() in (".h5", ".hdf5") else path) + ".png"


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description="Plot a locosim result file (creep, traction coefficient, torque, "
                    "speeds, resistance) into one PNG.")
    parser.add_argument("file", metavar="FILE.h5", help="result file written by `locosim run`")
    parser.add_argument("-o", "--output", metavar="OUT.png",
                        help="PNG to write (default: FILE with .png instead of .h5)")
    parser.add_argument("--axle", type=int, default=1, metavar="N",
                        help="axle to plot, 1-based (default 1)")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    try:
        data = load_results(args.file)
        if not 1 <= args.axle <= data["n_axles"]:
            raise ResultError(
                f"{args.file}: --axle {args.axle} out of range, the file has "
                f"{data['n_axles']} axle(s)")
        out_path = args.output or default_output(args.file)
        out_dir = os.path.dirname(os.path.abspath(out_path))
        if not os.path.isdir(out_dir):
            raise ResultError(f"{out_path}: output directory {out_dir} does not exist")
        save_atomically(draw_figure(data, args.axle - 1), out_path)
    except (ResultError, OSError) as exc:
        print(f"plot_results.py: error: {exc}", file=sys.stderr)
        return 2
    print(out_path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
