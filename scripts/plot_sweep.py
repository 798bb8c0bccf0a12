#!/usr/bin/python3
"""locosim — plot one figure of a parameter sweep against one or two swept parameters.

Owns: reading the summary CSV `locosim sweep` writes (leading `# key: value` provenance
lines, among them `# swept: a,b,c` naming the swept columns; then a header row and one
row per sweep point: `point`, `status`, the swept parameters, `file`, `error`, then the
figures), checking the names asked for against it, and drawing the figure (the metric)
into one PNG, written atomically:

* one parameter (--x): the metric against x, one line with markers per group. Where
  several points share an x and a group (Monte Carlo samples, a pooled column) every
  point is drawn faint and the line joins their means. A sampled x (below) is drawn as
  its points and the means of up to 12 bins of x of equal count. A text parameter
  (e.g. `variant`) is a categorical axis in the order of the sweep.
* two parameters (--x, --y): one panel per group, each a grid of cells over (x, y)
  coloured by the metric (one colour scale for all panels) and annotated with its value
  (the mean and the count where several points share a cell); a cell without a value
  says why (failed, invalid, pending, nan). Points that fill less than half of the cells
  of their panel, or a parameter of more than 30 values, are drawn as points at their
  (x, y) instead.

The groups are the values of --group (one or more swept columns, comma-separated, or
`none`); by default the other swept columns that take more than one value, less the
sampled ones: numbers with more values than half the points (a grid axis has at most
half as many once another column varies) or more than 10 values not evenly spaced (a
grid's range is; a value list is short). The swept columns neither on an axis nor a group
are pooled, and the title says so. More than 40 lines or 24 panels is an error. Only
points with status `done` are drawn; the title (after the sweep's name, `# sweep:`, else
`# description:` or `# title:`, else the file name) says how many of the sweep's points
are not (and why) and how many have no value of the metric. Parameters and metrics are
named exactly as in the header (e.g. `friction.conditions.dry.mu_s`). The unit of the
axis is taken from the metric's name (`_N`, `_J`, `_s`, `_m`, ... before an `_axle<k>`;
else 1); --scale multiplies the values and --unit then names the unit they are in. What
it shares with the other scripts (the error type, exit status, atomic PNG output) is in
locosim_plotting.py.

Usage: scripts/plot_sweep.py SUMMARY.csv --metric NAME --x PARAM [--y PARAM]
           [--group PARAM[,PARAM...]|none] [--scale FACTOR --unit TEXT] -o OUT.png

Exit status: 0 on success (the PNG path is printed), 2 on a missing file or one that is
not a sweep summary, an unknown metric or parameter (the message lists the valid ones),
no plotted point with a value of the metric, or too many groups.
"""

import argparse
import csv
import math
import os
import re
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend must be chosen first)
from matplotlib.lines import Line2D  # noqa: E402
import numpy as np  # noqa: E402

import locosim_plotting as lp  # noqa: E402

# The columns every summary has, in this order around the swept ones.
LEADING = ("point", "status")
TRAILING = ("file", "error")

# The values of `status`; only `done` points are plotted.
STATUSES = ("done", "failed", "invalid", "pending")

# The provenance line naming the swept columns.
SWEPT_KEY = "swept"

# Units a figure's name ends in (before an optional `_axle<k>`), longest first.
UNIT_SUFFIX = re.compile(r"_(kN|kW|kJ|MJ|Pa|N|J|W|s|m)(_axle\d+)?$")

# Group colours and markers (cycled).
COLOURS = ["tab:blue", "tab:red", "tab:green", "tab:orange", "tab:purple", "tab:brown",
           "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "<", ">"]  # 9 against 10 colours: 90 pairs

# A legend of more entries than this goes to the right of the axes.
MAX_LEGEND_INSIDE = 8

# A numeric column of more values than this, not evenly spaced, is a sampled parameter.
MAX_GRID_VALUES = 10

# A sampled x is drawn as points and the means of this many bins of equal count (at most).
MIN_BINS = 3
MAX_BINS = 12

# The most lines (one parameter) and panels (two parameters) drawn; more is an error.
MAX_LINES = 40
MAX_PANELS = 24

# A grid of cells has at most this many along an axis; more values are drawn as a scatter.
MAX_CELLS_PER_AXIS = 30

# Scattered points (a sampled parameter) are annotated with their values up to this many.
MAX_ANNOTATED = 60


# --------------------------------------------------------------------------- reading


class Summary:
    """A sweep summary CSV: provenance, column names and rows as {column: text}."""

    def __init__(self, path, provenance, header, rows, swept, figures):
        self.path = path
        self.provenance = provenance  # {key: value} of the `# key: value` lines
        self.header = header
        self.rows = rows
        self.swept = swept            # the swept parameters' columns, in file order
        self.figures = figures        # the figure columns (after `error`)


def not_a_summary(path, why):
    return lp.ResultError(f"{path}: not a sweep summary CSV (as `locosim sweep` writes): {why}")


def read_summary(path):
    """The Summary at `path`; ResultError naming the file if it is not one."""
    if not os.path.isfile(path):
        raise lp.ResultError(f"{path}: no such file" if not os.path.exists(path)
                             else f"{path}: not a regular file")
    provenance = {}
    try:
        with open(path, encoding="utf-8", newline="") as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise not_a_summary(path, f"cannot read it as UTF-8 text ({exc})")
    first = 0
    while first < len(lines) and (lines[first].startswith("#") or not lines[first].strip()):
        key, sep, value = lines[first][1:].partition(":")
        if sep and lines[first].startswith("#"):
            provenance.setdefault(key.strip(), value.strip())
        first += 1
    table = [row for row in csv.reader(lines[first:]) if row]
    if not table:
        raise not_a_summary(path, "it has no header row")
    header = [name.strip() for name in table[0]]
    if tuple(header[:2]) != LEADING:
        raise not_a_summary(path, f"its header starts with '{','.join(header[:2])}', "
                            f"expected '{','.join(LEADING)}'")
    missing = [name for name in TRAILING if name not in header]
    if missing:
        raise not_a_summary(path, f"its header has no column {' or '.join(missing)}")
    duplicated = sorted({name for name in header if header.count(name) > 1})
    if duplicated:
        raise not_a_summary(path, f"column(s) {', '.join(duplicated)} appear more than once")
    file_at, error_at = header.index("file"), header.index("error")
    if error_at != file_at + 1:
        raise not_a_summary(path, "its `error` column does not follow its `file` column")
    between = header[2:file_at]
    figures = header[error_at + 1:]
    if SWEPT_KEY in provenance:
        swept = [name.strip() for name in provenance[SWEPT_KEY].split(",") if name.strip()]
        absent = [name for name in swept if name not in between]
        if absent:
            raise not_a_summary(path, f"'# {SWEPT_KEY}:' names {', '.join(absent)}, which "
                                "is not a column between `status` and `file`")
    else:
        swept = between
    if not figures:
        raise not_a_summary(path, "it has no figure columns after `error`")
    rows = []
    for number, row in enumerate(table[1:], start=first + 2):
        if len(row) != len(header):
            raise not_a_summary(path, f"line {number} has {len(row)} fields, the header "
                                f"{len(header)}")
        values = dict(zip(header, (value.strip() for value in row)))
        if values["status"] not in STATUSES:
            raise not_a_summary(path, f"line {number}: status '{values['status']}', expected "
                                f"one of {', '.join(STATUSES)}")
        rows.append(values)
    if not rows:
        raise not_a_summary(path, "it has no sweep points")
    return Summary(path, provenance, header, rows, swept, figures)


def number(text):
    """float(text); NaN for '' and 'nan'; None if it is not a number."""
    if text == "" or text.lower() == "nan":
        return math.nan
    try:
        return float(text)
    except ValueError:
        return None


def has_value(row, column):
    """True if row[column] is a number other than NaN."""
    value = number(row[column])
    return value is not None and not math.isnan(value)


def is_numeric(rows, column):
    """True if every non-empty value of `column` is a number."""
    values = [row[column] for row in rows if row[column] != ""]
    return bool(values) and all(number(v) is not None for v in values)


class Axis:
    """The values one parameter takes at the sweep's points, in plotting order.

    Numbers are sorted (an empty or nan value, if any, last); text (a categorical axis)
    keeps the order of the sweep.
    """

    def __init__(self, name, rows):
        self.name = name
        self.numeric = is_numeric(rows, name)
        values = [self.value(row) for row in rows]
        if self.numeric:
            finite = sorted({v for v in values if not math.isnan(v)})
            self.levels = finite + ([math.nan] if any(math.isnan(v) for v in values) else [])
        else:
            self.levels = list(dict.fromkeys(values))
        self._positions = {level: i for i, level in enumerate(self.levels)
                           if not (self.numeric and math.isnan(level))}

    def value(self, row):
        return number(row[self.name]) if self.numeric else row[self.name]

    def index(self, row):
        value = self.value(row)
        if self.numeric and math.isnan(value):
            return len(self.levels) - 1
        return self._positions[value]

    def position(self, row):
        """Where the row goes along the axis: its value, or a category's index."""
        return self.value(row) if self.numeric else self.index(row)

    def label(self, level):
        return f"{level:g}" if self.numeric else str(level)

    def categorical_ticks(self, ax, along):
        """Ticks named by the categories on axis `along` ("x" or "y") of a text parameter."""
        if self.numeric:
            return
        n = len(self.levels)
        if along == "x":
            ax.set_xticks(range(n))
            ax.set_xticklabels(self.levels, rotation=20 if n > 3 else 0,
                               ha="right" if n > 3 else "center")
            ax.set_xlim(-0.5, n - 0.5)
        else:
            ax.set_yticks(range(n))
            ax.set_yticklabels(self.levels)
            ax.set_ylim(-0.5, n - 0.5)


# --------------------------------------------------------------------------- names


def check_name(summary, name, kind, valid):
    """ResultError unless `name` is one of `valid`; the message lists them."""
    if name not in valid:
        raise lp.ResultError(f"{summary.path}: unknown {kind} '{name}'; the {kind}s of this "
                             f"sweep are: {', '.join(valid)}")


def is_sampled(rows, name):
    """True if the column looks like a sampled parameter rather than a grid axis: numbers,
    and more values than half the points (a grid axis has at most n/2 once another column
    varies too) or more than MAX_GRID_VALUES values that are not evenly spaced (a grid's
    range is; a value list is short)."""
    if not is_numeric(rows, name):
        return False
    levels = np.array(sorted({v for v in (number(row[name]) for row in rows)
                              if not math.isnan(v)}))
    if len(levels) > len(rows) / 2 and len(rows) > 2:
        return True
    if len(levels) <= MAX_GRID_VALUES:
        return False
    steps = np.diff(levels)
    return float(steps.max() - steps.min()) > 1e-6 * float(levels[-1] - levels[0])


def varying(summary, used):
    """The swept columns other than `used` that take more than one value."""
    return [name for name in summary.swept if name not in used
            and len({row[name] for row in summary.rows}) > 1]


def default_groups(summary, used):
    """The varying swept columns other than `used`, less the sampled ones (their points are
    samples, not groups)."""
    return [name for name in varying(summary, used) if not is_sampled(summary.rows, name)]


def check_group_count(summary, groups, count, limit, what):
    """ResultError if `count` groups are more than `limit` lines or panels."""
    if count > limit:
        raise lp.ResultError(
            f"{summary.path}: the groups ({', '.join(groups)}) make {count} {what}, more "
            f"than the {limit} drawn at most; choose fewer with --group (or --group none)")


def parse_groups(summary, text, used):
    if text.strip().lower() == "none":
        return []
    names = [name.strip() for name in text.split(",") if name.strip()]
    for name in names:
        check_name(summary, name, "parameter", summary.swept)
        if name in used:
            raise lp.ResultError(f"{summary.path}: --group {name} is also --x or --y")
    return names


def group_label(row, groups):
    return ", ".join(f"{name}={row[name]}" for name in groups)


def group_order(summary, groups):
    """A sort key of rows that orders the groups by their values (numbers ascending, text
    in the order of the sweep), the first group column first."""
    axes = [Axis(name, summary.rows) for name in groups]
    return lambda row: tuple(axis.index(row) for axis in axes)


def metric_unit(metric):
    match = UNIT_SUFFIX.search(metric)
    return match.group(1) if match else "1"


# --------------------------------------------------------------------------- title


def census(summary, done, metric):
    """'n of N points plotted; k failed, ...' for the title."""
    counts = {status: sum(row["status"] == status for row in summary.rows) for status in STATUSES}
    without = sum(not has_value(row, metric) for row in done)
    plotted = len(done) - without
    missing = [f"{counts[s]} {s}" for s in STATUSES[1:] if counts[s]]
    if without:
        missing.append(f"{without} done without a value")
    text = f"{plotted} of {len(summary.rows)} points plotted"
    return text + ("; missing: " + ", ".join(missing) if missing else "; none missing")


def figure_title(summary, done, metric, parameters, groups):
    """The sweep's name, what is plotted against what, the census of the points and the
    swept columns neither on an axis nor a group (their points are pooled)."""
    if summary.provenance.get("sweep"):
        first = f"sweep {summary.provenance['sweep']} ({os.path.basename(summary.path)})"
    else:
        first = summary.provenance.get("description") or summary.provenance.get("title") \
            or os.path.basename(summary.path)
    title = f"{first}\n{metric} against {' and '.join(parameters)} — {census(summary, done, metric)}"
    pooled = [name for name in varying(summary, parameters) if name not in groups]
    if pooled:
        title += f"\npooled over {', '.join(pooled)}"
    return title


# --------------------------------------------------------------------------- one parameter


def plot_lines(ax, summary, done, metric, scale, x_axis, groups):
    """The metric against x, one line per group; means over repeated points."""
    by_group = {}
    for row in sorted(done, key=group_order(summary, groups)):
        if not has_value(row, metric) or (x_axis.numeric and math.isnan(x_axis.value(row))):
            continue
        by_group.setdefault(group_label(row, groups), []).append(
            (x_axis.position(row), number(row[metric]) * scale))
    handles, repeated_any = [], False
    n_groups = len(by_group)
    check_group_count(summary, groups, n_groups, MAX_LINES, "lines")
    sampled_x = x_axis.numeric and is_sampled(summary.rows, x_axis.name)
    for k, (label, points) in enumerate(by_group.items()):
        colour, marker = COLOURS[k % len(COLOURS)], MARKERS[k % len(MARKERS)]
        if sampled_x and len(points) >= 2 * MIN_BINS:
            # Samples of x: each point, and the mean of bins of equal count along x.
            repeated_any = True
            points = sorted(points)
            ax.scatter([x for x, _ in points], [y for _, y in points], s=14, color=colour,
                       marker=marker, alpha=0.35, linewidths=0)
            bins = min(MAX_BINS, max(MIN_BINS, round(math.sqrt(len(points)) / 1.5)))
            chunks = np.array_split(np.array(points), bins)
            ax.plot([c[:, 0].mean() for c in chunks], [c[:, 1].mean() for c in chunks],
                    color=colour, marker=marker, linewidth=1.4, markersize=5)
            text = (f"{label}: " if label else "") + \
                f"mean of {bins} bins of x of equal count ({len(points)} points)"
            handles.append(Line2D([], [], color=colour, marker=marker, linewidth=1.4, label=text))
            continue
        # On a categorical axis the groups are set side by side so they do not hide each other.
        shift = 0.0 if x_axis.numeric or n_groups == 1 else 0.25 * (k / (n_groups - 1) - 0.5)
        by_x = {}
        for x, y in points:
            by_x.setdefault(x, []).append(y)
        xs = sorted(by_x)
        per_x = [by_x[x] for x in xs]
        counts = sorted({len(ys) for ys in per_x})
        mean = [float(np.mean(ys)) for ys in per_x]
        shown = [x + shift for x in xs]
        if counts[-1] > 1:
            repeated_any = True
            ax.scatter([x + shift for x, _ in points], [y for _, y in points], s=14,
                       color=colour, marker=marker, alpha=0.35, linewidths=0)
            n = f"{counts[0]}" if len(counts) == 1 else f"{counts[0]}–{counts[-1]}"
            text = (f"{label}: " if label else "") + f"mean of {n} points per x"
        else:
            text = label or metric
        ax.plot(shown, mean, color=colour, marker=marker, linewidth=1.4, markersize=5)
        handles.append(Line2D([], [], color=colour, marker=marker, linewidth=1.4, label=text))
    if repeated_any:
        handles.append(Line2D([], [], color="0.4", marker="o", linestyle="none", alpha=0.35,
                              markersize=4, label="faint: each point"))
    x_axis.categorical_ticks(ax, "x")
    ax.grid(True, alpha=0.3)
    if len(handles) > MAX_LEGEND_INSIDE:
        ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                  ncol=1 + len(handles) // 30)
    elif handles and (len(handles) > 1 or groups or repeated_any):
        ax.legend(handles=handles, fontsize=8, loc="best")


# --------------------------------------------------------------------------- two parameters


def cell_grid(summary, rows, metric, scale, x_axis, y_axis):
    """(values, counts, reasons) of one panel's points: the mean metric per (y, x) cell,
    how many points with a value it has, and for a cell without one why not (the status
    of its points that are not done, or nan)."""
    shape = (len(y_axis.levels), len(x_axis.levels))
    sums, counts = np.zeros(shape), np.zeros(shape, dtype=int)
    reasons = {}
    for row in rows:
        cell = (y_axis.index(row), x_axis.index(row))
        if row["status"] != "done":
            reasons.setdefault(cell, row["status"])
        elif has_value(row, metric):
            sums[cell] += number(row[metric]) * scale
            counts[cell] += 1
        else:
            reasons[cell] = "nan"
    with np.errstate(invalid="ignore"):
        values = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)
    return values, counts, reasons


def draw_cells(ax, values, counts, reasons, x_axis, y_axis, norm, cmap):
    ny, nx = values.shape
    mesh = ax.pcolormesh(np.arange(nx + 1) - 0.5, np.arange(ny + 1) - 0.5,
                         np.ma.masked_invalid(values), cmap=cmap, norm=norm, shading="flat")
    ax.set_facecolor("0.88")
    for i in range(ny):
        for j in range(nx):
            if counts[i, j]:
                shade = cmap(norm(values[i, j]))
                light = 0.299 * shade[0] + 0.587 * shade[1] + 0.114 * shade[2] > 0.55
                text = value_text(values[i, j], norm.vmax - norm.vmin) + (f"\n(mean of {counts[i, j]})"
                                                 if counts[i, j] > 1 else "")
                ax.text(j, i, text, ha="center", va="center", fontsize=7,
                        color="black" if light else "white")
            else:
                ax.text(j, i, reasons.get((i, j), "—"), ha="center", va="center",
                        fontsize=7, color="0.3", style="italic")
    ax.set_xticks(range(nx))
    ax.set_xticklabels([x_axis.label(level) for level in x_axis.levels],
                       rotation=20 if nx > 4 else 0, ha="right" if nx > 4 else "center")
    ax.set_yticks(range(ny))
    ax.set_yticklabels([y_axis.label(level) for level in y_axis.levels])
    ax.set_xlabel(x_axis.name)
    ax.set_ylabel(y_axis.name)
    return mesh


def draw_scatter(ax, rows, metric, scale, x_axis, y_axis, norm, cmap):
    """One panel's points at their (x, y), coloured by the metric and annotated; points
    without a value as grey crosses. For sampled parameters, which fill no grid."""
    done = [row for row in rows if row["status"] == "done" and has_value(row, metric)]
    xs = [x_axis.position(row) for row in done]
    ys = [y_axis.position(row) for row in done]
    values = [number(row[metric]) * scale for row in done]
    mesh = ax.scatter(xs, ys, c=values, cmap=cmap, norm=norm, s=36, edgecolors="black",
                      linewidths=0.4, zorder=3)
    if len(done) <= MAX_ANNOTATED:
        for x, y, value in zip(xs, ys, values):
            ax.annotate(value_text(value, norm.vmax - norm.vmin), (x, y), xytext=(4, 3), textcoords="offset points",
                        fontsize=6)
    plotted = {id(row) for row in done}
    others = [row for row in rows if id(row) not in plotted]
    for status in STATUSES + ("nan",):
        chosen = [row for row in others if (row["status"] if row["status"] != "done"
                                            else "nan") == status]
        if chosen:
            ax.scatter([x_axis.position(row) for row in chosen],
                       [y_axis.position(row) for row in chosen], marker="x", color="0.45",
                       s=30, zorder=2, label=f"{status} ({len(chosen)})")
    if others:
        ax.legend(fontsize=7, loc="best")
    ax.grid(True, alpha=0.3)
    x_axis.categorical_ticks(ax, "x")
    y_axis.categorical_ticks(ax, "y")
    ax.set_xlabel(x_axis.name)
    ax.set_ylabel(y_axis.name)
    return mesh


def is_scattered(summary, groups, x_axis, y_axis):
    """True if the points of a panel fill less than half of the cells of their grid, or
    an axis has more than MAX_CELLS_PER_AXIS values (e.g. a sampled parameter): then they
    are drawn as a scatter."""
    cells = len(x_axis.levels) * len(y_axis.levels)
    if cells <= 25:
        return False
    if max(len(x_axis.levels), len(y_axis.levels)) > MAX_CELLS_PER_AXIS:
        return True
    filled = {}
    for row in summary.rows:
        filled.setdefault(group_label(row, groups), set()).add(
            (x_axis.index(row), y_axis.index(row)))
    return max(len(f) for f in filled.values()) < 0.5 * cells


def draw_grid(summary, args, groups, unit, title):
    x_axis, y_axis = Axis(args.x, summary.rows), Axis(args.y, summary.rows)
    labels = list(dict.fromkeys(group_label(row, groups) for row in
                                sorted(summary.rows, key=group_order(summary, groups))))
    check_group_count(summary, groups, len(labels), MAX_PANELS, "panels")
    panels = []
    for label in labels:
        rows = [row for row in summary.rows if group_label(row, groups) == label]
        panels.append((label, rows) + cell_grid(summary, rows, args.metric, args.scale,
                                                x_axis, y_axis))
    scattered = is_scattered(summary, groups, x_axis, y_axis)
    finite = np.concatenate([p[2][np.isfinite(p[2])] for p in panels])
    if scattered:  # the colours are the points' own values, not cell means
        finite = np.array([number(row[args.metric]) * args.scale for row in summary.rows
                           if row["status"] == "done" and has_value(row, args.metric)])
    low, high = float(finite.min()), float(finite.max())
    if low == high:
        low, high = low - 0.5 * abs(low or 1.0), high + 0.5 * abs(high or 1.0)
    norm = matplotlib.colors.Normalize(low, high)
    cmap = plt.get_cmap("viridis")
    columns = min(len(panels), 3)
    rows_of_panels = -(-len(panels) // columns)
    if scattered:
        width, height = 5.5, 4.5
    else:
        width = max(3.5, 0.9 * len(x_axis.levels) + 1.6)
        height = max(2.8, 0.55 * len(y_axis.levels) + 1.4)
    fig, axes = plt.subplots(rows_of_panels, columns, squeeze=False, layout="constrained",
                             figsize=(max(7.0, width * columns + 1.5),
                                      height * rows_of_panels + 1.0))
    mesh = None
    for ax, (label, rows, values, counts, reasons) in zip(axes.flat, panels):
        if scattered:
            mesh = draw_scatter(ax, rows, args.metric, args.scale, x_axis, y_axis, norm, cmap)
        else:
            mesh = draw_cells(ax, values, counts, reasons, x_axis, y_axis, norm, cmap)
        if label:
            ax.set_title(label, fontsize=9)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    fig.suptitle(wrap(title, fig), fontsize=10)
    colorbar = fig.colorbar(mesh, ax=[ax for ax in axes.flat if ax.get_visible()])
    colorbar.set_label(f"{args.metric} [{unit}]")
    colorbar.formatter.set_powerlimits((-3, 5))
    colorbar.update_ticks()
    return fig


def wrap(title, fig):
    """The title with lines longer than the figure is wide broken at word boundaries."""
    width = int(fig.get_figwidth() * 13)
    return "\n".join(textwrap.fill(line, width) for line in title.split("\n"))


def value_text(value, span):
    """A value as text with the significant digits (4 to 8) that resolve a hundredth of
    `span` (the colour scale's range), positional where that stays short."""
    digits = 4
    if value != 0 and span > 0:
        digits = math.ceil(math.log10(abs(value))) - math.floor(math.log10(span / 100))
        digits = min(8, max(4, digits))
    if value == 0 or 1e-3 <= abs(value) < 10 ** max(6, digits):
        return np.format_float_positional(value, precision=digits, unique=False,
                                          fractional=False, trim="-")
    return f"{value:.{digits - 1}e}"


# --------------------------------------------------------------------------- figure


def draw(summary, args):
    valid_parameters = summary.swept
    check_name(summary, args.metric, "metric", summary.figures)
    check_name(summary, args.x, "parameter", valid_parameters)
    if args.y is not None:
        check_name(summary, args.y, "parameter", valid_parameters)
        if args.y == args.x:
            raise lp.ResultError(f"{summary.path}: --x and --y are both '{args.x}'")
    used = [args.x] + ([args.y] if args.y else [])
    done = [row for row in summary.rows if row["status"] == "done"]
    if not is_numeric(summary.rows, args.metric) and any(
            row[args.metric] != "" for row in summary.rows):
        raise lp.ResultError(f"{summary.path}: column '{args.metric}' holds text, not numbers")
    with_value = [row for row in done if has_value(row, args.metric)]
    if not with_value:
        raise lp.ResultError(f"{summary.path}: no point with status done has a value of "
                             f"{args.metric} ({census(summary, done, args.metric)})")
    groups = (parse_groups(summary, args.group, used) if args.group is not None
              else default_groups(summary, used))
    unit = args.unit or metric_unit(args.metric)
    title = figure_title(summary, done, args.metric, used, groups)
    if args.y is not None:
        return draw_grid(summary, args, groups, unit, title)
    x_axis = Axis(args.x, summary.rows)
    width = 9.0 if x_axis.numeric else min(30.0, max(9.0, 1.3 * len(x_axis.levels)))
    fig, ax = plt.subplots(figsize=(width, 5.5))
    plot_lines(ax, summary, done, args.metric, args.scale, x_axis, groups)
    ax.set_xlabel(args.x)
    ax.set_ylabel(f"{args.metric} [{unit}]")
    ax.set_title(wrap(title, fig), fontsize=10)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------- command line


def parse_args(argv):
    parser = argparse.ArgumentParser(
        usage="%(prog)s SUMMARY.csv --metric NAME --x PARAM [--y PARAM] [--group PARAM] "
              "[--scale FACTOR --unit TEXT] -o OUT.png",
        description="Plot one figure of a `locosim sweep` summary CSV against one swept "
                    "parameter (lines, one per group) or two (a grid of cells per group).")
    parser.add_argument("file", metavar="SUMMARY.csv", help="summary written by `locosim sweep`")
    parser.add_argument("--metric", required=True, metavar="NAME",
                        help="figure column to plot, e.g. mean_tractive_effort_N")
    parser.add_argument("--x", required=True, metavar="PARAM", help="swept column along x")
    parser.add_argument("--y", metavar="PARAM", help="swept column along y (a grid of cells)")
    parser.add_argument("--group", metavar="PARAM[,PARAM...]|none",
                        help="swept column(s) whose values make the lines or panels "
                             "(default: the other swept columns that vary; none: one group)")
    parser.add_argument("--scale", type=float, default=1.0, metavar="FACTOR",
                        help="multiply the metric by FACTOR (needs --unit)")
    parser.add_argument("--unit", metavar="TEXT", help="unit of the (scaled) metric")
    parser.add_argument("-o", "--output", metavar="OUT.png", required=True, help="PNG to write")
    args = parser.parse_args(argv)
    if args.scale != 1.0 and not args.unit:
        parser.error("--scale needs --unit naming the unit the scaled values are in")
    if not math.isfinite(args.scale) or args.scale == 0.0:
        parser.error(f"--scale {args.scale}: expected a finite, non-zero factor")
    return args


def plot(args):
    """Draws args.metric of the summary args.file and returns the PNG written."""
    lp.check_output_dir(args.output)
    summary = read_summary(args.file)
    if os.path.exists(args.output) and os.path.samefile(args.file, args.output):
        raise lp.ResultError(f"{args.output}: the output would overwrite the summary")
    lp.save_atomically(draw(summary, args), args.output)
    return args.output


def main(argv=None):
    args = parse_args(argv)
    return lp.run("plot_sweep.py", lambda: plot(args))


if __name__ == "__main__":
    sys.exit(main())
