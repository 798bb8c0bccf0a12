#!/usr/bin/python3
"""locosim — scenario (b): how each axle meets a wet patch, with and without rail cleaning.

Usage: /usr/bin/python3 scripts/wet_patch_report.py CLEANING.h5 [NO_CLEANING.h5] [-o REPORT.csv]

The patch is the first segment of the run's friction.schedule (by position, from_m) whose
condition differs from the first segment's, up to the next segment. For each axle, in axle order (axle 1 leading): its entry time, first
from the model's geometry, (x_patch − x_axle)/V with x_axle the axle's position at t = 0
(/model@axle_x) and V the mean speed, then measured (the first row at which the axle centre
has passed x_patch); the time of its creep peak (/axles/creep, largest within 1.5 s after
entry) and that peak; the slip's onset (the first row from 0.1 s before entry at which the
creep has risen by 0.005 above its mean over the 0.5 s before entry), its time after entry and
its delay after axle 1's against the axle spacing ÷ speed in control periods; the peak's delay after axle 1's against the axle spacing ÷ speed (the
offset the geometry predicts) and the difference in control periods (a creep peak is a slip
only where the patch limits the axle's adhesion: in a cleaned run the trailing axles' "peaks"
are the largest creep of a window without slip); the axle's mean
adhesion (/axles/mu_est = creep force / normal load) while it is in the patch and its ratio
to axle 1's. With a second file (the same run without cleaning): each axle's mean adhesion
in it and the gain, and on the last rows the tractive effort while any axle is in the patch,
mean and impulse, in both runs and the gain [%].
Reads through scripts/locosim_results.py; units in the column names.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import locosim_results as lr  # noqa: E402


ONSET_RISE = 0.005  # creep rise above the level before entry that marks the slip's onset [-]


def patch_of(path):
    """(start, end) [m]: the first segment of the position schedule whose condition is not the first one's."""
    schedule = lr.config(path)["friction"]["schedule"]
    for i, seg in enumerate(schedule):
        if "from_m" in seg and seg["condition"] != schedule[0]["condition"]:
            end = float(schedule[i + 1]["from_m"]) if i + 1 < len(schedule) else float("inf")
            return float(seg["from_m"]), end
    raise lr.ResultError(f"{path}: friction.schedule has no patch by position (from_m) of another condition")


def axle_runs(path):
    """Per axle: entry/exit times, creep peak, mean adhesion in the patch; and the TE in the patch."""
    import h5py
    with h5py.File(path, "r") as h5:
        axle_x = np.array(h5["model"].attrs["axle_x"], dtype=float)
    x0, x1 = patch_of(path)
    vehicle = lr.frame(path, "vehicle")
    axles = lr.frame(path, "axles")
    t = vehicle.index.values
    pos = vehicle["position"].values
    V = float(vehicle["speed"].mean())
    period = float(lr.config(path)["simulation"].get("control_period_s", 1e-3))
    rows = []
    for k, xa in enumerate(axle_x):
        x = xa + pos
        inside = (x >= x0) & (x < x1)
        entry = t[np.argmax(x >= x0)] if (x >= x0).any() else float("nan")
        exit_ = t[np.argmax(x >= x1)] if (x >= x1).any() else t[-1]
        creep = axles[f"creep[axle={k + 1}]"].values
        window = (t >= entry) & (t <= entry + 1.5)
        i_peak = np.flatnonzero(window)[np.argmax(creep[window])] if window.any() else 0
        # Slip onset: the first row from 0.1 s before entry at which the creep has risen by
        # ONSET_RISE above its mean over the 0.5 s before entry.
        before = (t >= entry - 0.5) & (t < entry)
        level = float(creep[before].mean()) if before.any() else float(creep[0])
        rising = np.flatnonzero((t >= entry - 0.1) & (t <= entry + 1.5) & (creep > level + ONSET_RISE))
        onset = t[rising[0]] if rising.size else float("nan")
        mu = axles[f"mu_est[axle={k + 1}]"].values
        rows.append({"axle": k + 1, "x_axle_m": xa, "entry_predicted_s": (x0 - xa) / V, "entry_s": entry,
                     "exit_s": exit_, "creep_peak_s": t[i_peak], "creep_peak": creep[i_peak], "slip_onset_s": onset,
                     "mu_in_patch": float(mu[inside].mean()) if inside.any() else float("nan")})
    first_entry = rows[0]["entry_s"]
    last_exit = rows[-1]["exit_s"]
    span = (t >= first_entry) & (t < last_exit)
    te = vehicle["tractive_effort"].values
    impulse = float(np.trapz(te[span], t[span]))
    return rows, V, period, float(te[span].mean()), impulse, (first_entry, last_exit)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("cleaning")
    parser.add_argument("no_cleaning", nargs="?")
    parser.add_argument("-o", "--output")
    a = parser.parse_args()
    rows, V, period, te, impulse, span = axle_runs(a.cleaning)
    base = axle_runs(a.no_cleaning) if a.no_cleaning else None
    out = []
    runs = [("", rows)] + ([("_no_cleaning", base[0])] if base else [])
    for k, r in enumerate(rows):
        row = {"axle": r["axle"], "entry_predicted_s": round(r["entry_predicted_s"], 4), "entry_s": round(r["entry_s"], 4),
               "entry_error_control_periods": round((r["entry_s"] - r["entry_predicted_s"]) / period, 1),
               "spacing_over_speed_s": round((rows[0]["x_axle_m"] - r["x_axle_m"]) / V, 4)}
        for suffix, run in runs:
            q = run[k]
            delay = q["creep_peak_s"] - run[0]["creep_peak_s"]
            onset_delay = q["slip_onset_s"] - run[0]["slip_onset_s"]
            row[f"slip_onset_s{suffix}"] = round(q["slip_onset_s"], 4)
            row[f"onset_after_entry_s{suffix}"] = round(q["slip_onset_s"] - q["entry_s"], 4)
            row[f"onset_delay_error_control_periods{suffix}"] = round((onset_delay - row["spacing_over_speed_s"]) / period, 1)
            row[f"creep_peak{suffix}"] = round(q["creep_peak"], 5)
            row[f"creep_peak_s{suffix}"] = round(q["creep_peak_s"], 4)
            row[f"peak_after_entry_s{suffix}"] = round(q["creep_peak_s"] - q["entry_s"], 4)
            row[f"peak_delay_s{suffix}"] = round(delay, 4)
            row[f"delay_error_control_periods{suffix}"] = round((delay - row["spacing_over_speed_s"]) / period, 1)
            row[f"mu_in_patch{suffix}"] = round(q["mu_in_patch"], 5)
            row[f"mu_vs_axle1{suffix}"] = round(q["mu_in_patch"] / run[0]["mu_in_patch"], 4)
        if base:
            row["mu_gain_pct"] = round(100.0 * (r["mu_in_patch"] / base[0][k]["mu_in_patch"] - 1.0), 2)
        out.append(row)
    lr.write_rows(out, a.output)
    print(f"# speed {V * 3.6:.2f} km/h; patch from axle 1 entry {span[0]:.3f} s to axle 6 exit {span[1]:.3f} s", file=sys.stderr)
    print(f"# tractive effort in the patch: mean {te / 1e3:.2f} kN, impulse {impulse / 1e3:.1f} kN*s (cleaning file)",
          file=sys.stderr)
    if base:
        print(f"# without cleaning: mean {base[3] / 1e3:.2f} kN, impulse {base[4] / 1e3:.1f} kN*s; "
              f"gain {100.0 * (te / base[3] - 1.0):.2f} %", file=sys.stderr)


if __name__ == "__main__":
    main()
