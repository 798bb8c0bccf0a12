#!/usr/bin/python3
"""locosim — how far one full-model run is from a reference run of the same scenario.
Owns: the accuracy figures of an integration scheme (docs/performance.md): per-axle normal load
and creep force against the reference, as the RMS of the difference over the whole run relative
to the reference's mean magnitude; steady means over given time windows; and the whole-vehicle
weight-transfer moment balance sum(x_i dN_i) / (-F_coupler h) at the end of the run. Both files
must hold rows at the same instants (e.g. both sampled at 1 ms, the reference run at 1/8 of the
step with the same control period).
Usage: scripts/integrator_accuracy.py REFERENCE.h5 RUN.h5 [--window FROM:TO ...] [--json OUT]
  [--limits RMS_PERCENT MEAN_PERCENT BALANCE_PERCENT]
Prints one line per figure and, with --limits, exits 1 when a figure exceeds its limit.
Exit status 2 on a missing or unreadable file or rows that do not match.
"""
import argparse
import json
import sys

import numpy as np

import locosim_plotting as lp
import plot_axle_loads as pal

CHANNELS = {"axles/normal_load": "N", "axles/creep_force": "N"}


def read(path):
    data = pal.load_results(path)
    result = lp.open_result(path)
    for name, units in CHANNELS.items():
        data[name] = np.asarray(lp.read_dataset(result, name, units))
    return data


def relative_rms_percent(ref, run):
    """Per column: RMS(run - ref) / mean|ref| [%]."""
    scale = np.mean(np.abs(ref), axis=0)
    return 100.0 * np.sqrt(np.mean((run - ref) ** 2, axis=0)) / scale


def window_mean_percent(t, ref, run, window):
    """Per column: (mean run - mean ref) / |mean ref| over t in [from, to] [%]."""
    mask = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
    if not mask.any():
        raise lp.ResultError(f"window {window[0]}:{window[1]} s holds no rows")
    m_ref, m_run = ref[mask].mean(axis=0), run[mask].mean(axis=0)
    return 100.0 * (m_run - m_ref) / np.abs(m_ref)


def balance_ratio(data):
    _, loads, coupler = pal.moment_balance(data)
    return loads / coupler if coupler != 0.0 else float("nan")


def parse_window(text):
    try:
        a, b = (float(x) for x in text.split(":"))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"--window '{text}': expected FROM:TO in seconds, e.g. 4:6") from exc
    if not b > a:
        raise argparse.ArgumentTypeError(f"--window '{text}': TO must be after FROM")
    return (a, b)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("reference")
    parser.add_argument("run")
    parser.add_argument("--window", type=parse_window, action="append", default=[],
                        help="steady window FROM:TO [s] for the mean figures (repeatable)")
    parser.add_argument("--json", help="also write the figures to this JSON file")
    parser.add_argument("--limits", type=float, nargs=3, metavar=("RMS", "MEAN", "BALANCE"),
                        help="limits in percent; exit 1 when one is exceeded")
    args = parser.parse_args(argv)
    try:
        ref, run = read(args.reference), read(args.run)
        t_ref, t_run = ref["time"], run["time"]
        if t_ref.shape != t_run.shape or np.max(np.abs(t_ref - t_run)) > 1e-9:
            raise lp.ResultError(f"{args.run}: its rows are not at the instants of {args.reference} "
                                 f"({t_run.size} against {t_ref.size} rows); sample both at the same period")
    except lp.ResultError as exc:
        print(f"integrator_accuracy: error: {exc}", file=sys.stderr)
        return 2
    figures = {"rms_percent": {}, "mean_percent": {}, "balance": {}}
    for name in CHANNELS:
        rms = relative_rms_percent(ref[name], run[name])
        figures["rms_percent"][name] = rms.tolist()
        print(f"{name}: RMS difference per axle [% of mean]: " + " ".join(f"{x:.4f}" for x in rms))
        for window in args.window:
            mean = window_mean_percent(t_ref, ref[name], run[name], window)
            figures["mean_percent"][f"{name} {window[0]:g}:{window[1]:g}"] = mean.tolist()
            print(f"{name}: mean difference {window[0]:g}-{window[1]:g} s per axle [%]: " +
                  " ".join(f"{x:+.4f}" for x in mean))
    b_ref, b_run = balance_ratio(ref), balance_ratio(run)
    balance_change = 100.0 * (b_run - b_ref) / abs(b_ref)
    figures["balance"] = {"reference": b_ref, "run": b_run, "change_percent": balance_change}
    print(f"moment balance sum(x dN)/(-F_c h): reference {b_ref:.6f}, run {b_run:.6f}, change {balance_change:+.4f} %")
    worst_rms = max(max(v) for v in figures["rms_percent"].values())
    worst_mean = max((max(abs(x) for x in v) for v in figures["mean_percent"].values()), default=0.0)
    figures["worst"] = {"rms_percent": worst_rms, "mean_percent": worst_mean, "balance_percent": abs(balance_change)}
    print(f"worst: RMS {worst_rms:.4f} %, steady mean {worst_mean:.4f} %, moment balance {abs(balance_change):.4f} %")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(figures, out, indent=2)
    if args.limits:
        over = [name for name, value, limit in zip(("RMS", "steady mean", "moment balance"),
                                                   (worst_rms, worst_mean, abs(balance_change)), args.limits)
                if value > limit]
        if over:
            print("over the limits: " + ", ".join(over))
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
