"""locosim — what the plotting scripts in this directory share.

Owns: the pieces common to plot_results.py and plot_axle_loads.py — the error type
and the exit status 2 they report it with, opening and validating an HDF5 result
file, reading datasets with a units check, the scenario and friction-condition
attributes, the command line (FILE.h5, -o OUT.png and its default name), shading
of the friction-condition spans on time panels, and writing the PNG atomically
(to OUT.partial, then os.replace).

Not a script: importing it has no side effects. It does not choose a matplotlib
backend; the scripts select Agg before they import it.
"""

import argparse
import os
import sys

import h5py
import matplotlib.pyplot as plt
import numpy as np

# Exit status of a script that could not plot its file.
EXIT_ERROR = 2

# Shading of friction conditions 1, 2, ... (condition 0 is the baseline, unshaded).
CONDITION_COLOURS = ["tab:cyan", "tab:olive", "tab:purple", "tab:brown", "tab:pink"]


class ResultError(Exception):
    """A result file that cannot be plotted; the message names file and dataset."""


# --------------------------------------------------------------------------- reading


def text(value):
    """An HDF5 string attribute as str (h5py may return bytes)."""
    if isinstance(value, bytes):
        return value.decode("utf-8", errors="replace")
    return str(value)


def open_result(path):
    """The result file at `path`, open for reading; ResultError if it is not one."""
    if not os.path.exists(path):
        raise ResultError(f"{path}: no such file")
    if not os.path.isfile(path):
        raise ResultError(f"{path}: not a regular file")
    if not h5py.is_hdf5(path):
        raise ResultError(f"{path}: not an HDF5 file")
    try:
        return h5py.File(path, "r")
    except OSError as exc:
        raise ResultError(f"{path}: cannot open HDF5 file: {exc}") from exc


def read_dataset(h5, path, name, expected_units):
    """The values of dataset /name, whose `units` attribute (if any) must match."""
    if name not in h5 or not isinstance(h5[name], h5py.Dataset):
        raise ResultError(f"{path}: missing dataset /{name}")
    ds = h5[name]
    units = text(ds.attrs.get("units", expected_units))
    if units != expected_units:
        raise ResultError(
            f"{path}: dataset /{name} has units '{units}', expected '{expected_units}'"
        )
    return ds[()]


def read_datasets(h5, path, units_by_name):
    """{name: values} of every dataset in `units_by_name` ({name: expected units})."""
    return {name: read_dataset(h5, path, name, units) for name, units in units_by_name.items()}


def flatten_series(data, path, names, n):
    """Makes each of `names` in data a 1-D array, which must have the n rows of /time."""
    for name in names:
        data[name] = np.asarray(data[name]).reshape(-1)
        if data[name].shape[0] != n:
            raise ResultError(
                f"{path}: dataset /{name} has {data[name].shape[0]} rows, /time has {n}"
            )


def read_condition_names(h5):
    """The names in /friction@condition_names, condition 0 first; None if it is absent."""
    if "friction" not in h5 or "condition_names" not in h5["friction"].attrs:
        return None
    names = text(h5["friction"].attrs["condition_names"])
    return [s.strip() for s in names.split(",")]


def read_titles(h5, path, data):
    """Sets data["scenario"] (the file name if unset) and data["description"]."""
    data["scenario"] = text(h5.attrs.get("scenario", os.path.basename(path)))
    data["description"] = text(h5.attrs.get("description", ""))


# --------------------------------------------------------------------------- drawing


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


def finish_time_panel(ax, data, title, ylabel, legend_loc, **legend):
    """Friction shading, titles, the full time range, grid and legend of a time panel."""
    shade_friction(ax, data)
    ax.set_title(title)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_xlim(data["time"][0], data["time"][-1])
    ax.grid(True, alpha=0.3)
    ax.legend(loc=legend_loc, fontsize=8, **legend)


def require_full_model(h5, path, groups, consequence):
    """ResultError unless the file has the given groups of the full locomotive model.

    `consequence` ends the message, e.g. "so it holds no wheel loads or axle positions".
    """
    missing = [g for g in groups if g not in h5 or not isinstance(h5[g], h5py.Group)]
    if missing:
        model = text(h5.attrs.get("model", "unknown"))
        names = " or ".join(f"/{g}" for g in missing)
        raise ResultError(
            f"{path}: not a result of the full locomotive model (model: locomotive); "
            f"this file was written by model '{model}' and has no {names} group, {consequence}")


def series_length(data, path):
    """The number of rows of /time; ResultError if it is empty or not 1-D."""
    n = np.asarray(data["time"]).shape[0] if np.ndim(data["time"]) == 1 else 0
    if n == 0:
        raise ResultError(f"{path}: dataset /time is empty or not 1-D")
    return n


# --------------------------------------------------------------------------- output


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


def check_output_dir(out_path):
    """ResultError unless the directory `out_path` is to be written into exists."""
    out_dir = os.path.dirname(os.path.abspath(out_path))
    if not os.path.isdir(out_dir):
        raise ResultError(f"{out_path}: output directory {out_dir} does not exist")


def default_output(path, suffix):
    """FILE.h5 (or .hdf5) -> FILE<suffix>; any other name gets <suffix> appended."""
    root, ext = os.path.splitext(path)
    return (root if ext.lower() in (".h5", ".hdf5") else path) + suffix


def write_png(args, output_suffix, draw):
    """Saves the figure draw() returns as a PNG and returns the path written.

    The path is args.output, or by default args.file with output_suffix. draw() is
    only called once the output directory is known to exist.
    """
    out_path = args.output or default_output(args.file, output_suffix)
    check_output_dir(out_path)
    save_atomically(draw(), out_path)
    return out_path


# --------------------------------------------------------------------------- command line


def argument_parser(description, output_suffix):
    """A parser with the FILE.h5 argument and -o OUT.png (default FILE<output_suffix>)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("file", metavar="FILE.h5", help="result file written by `locosim run`")
    parser.add_argument("-o", "--output", metavar="OUT.png",
                        help=f"PNG to write (default: FILE with {output_suffix} instead of .h5)")
    return parser


def run(prog, plot):
    """Calls plot(), which returns the PNG it wrote, and prints that path.

    A ResultError or OSError is printed as `prog: error: ...` on stderr instead.
    Returns the exit status: 0, or EXIT_ERROR.
    """
    try:
        out_path = plot()
    except (ResultError, OSError) as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_ERROR
    print(out_path)
    return 0
