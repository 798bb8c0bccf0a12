#!/usr/bin/python3
"""locosim — scenario (d): the wheel loads and tractive effort on irregular against perfect track.

Owns: reading two result files of the spatial model (configs/irregular_track_notch8.yaml and its
twin configs/irregular_track_notch8_perfect.yaml), over the rows from --from-s on (notch 8
settled, every wheelset past the irregularity's fade-in): the standard deviation of each wheel's
normal load in both runs, the mean tractive effort of both and the loss; and the irregularity
the front wheelset ran over (its rails' deviations in /track/irregularity, against its chainage,
resampled every 0.25 m) as vertical profile v = (z_L + z_R)/2, alignment a = (y_L + y_R)/2 and
cross-level c = z_R − z_L (> 0 right rail high, as a designed cant), its one-sided PSD [m²/(rad/m)] by Welch's method against the target
spectrum (scripts/plot_irregularity_psd.py's formulas) with two numbers per component over the
generated band: the RMS of log10(estimate/target) over the Welch bins and the variance ratio
(∫ estimate / ∫ target over the band). One PNG (PSDs and load deviations), a table on stdout.

Usage: scripts/irregularity_report.py IRREGULAR.h5 PERFECT.h5 [--psd fra_class_4] [--band 1.5 120]
       [--from-s 12] [-o report.png]
Exit status: 0 on success, 2 on a missing file or channel.
"""

import argparse
import math
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.signal import welch  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from locosim_plotting import save_atomically  # noqa: E402
from plot_irregularity_psd import target  # noqa: E402

FRONT_WHEELSET_BODY = 3  # /track/chainage is per body: carbody, two bogies, then the wheelsets
SPACING_M = 0.25


def read(path, from_s):
    with h5py.File(path, "r") as h5:
        t = h5["/time"][:]
        keep = t >= from_s
        out = {"Q": h5["/wheels/normal_load"][:][keep], "TE": h5["/vehicle/tractive_effort"][:][keep],
               "s": h5["/track/chainage"][:][keep][:, FRONT_WHEELSET_BODY], "t": t[keep]}
        if "/track/irregularity/left_vertical" in h5:
            for name in ("left_vertical", "right_vertical", "left_lateral", "right_lateral"):
                out[name] = h5["/track/irregularity/" + name][:][keep][:, 0]
    if out["Q"].ndim != 2 or out["Q"].shape[1] != 12:
        raise KeyError(f"{path}: /wheels/normal_load is not 12 wheels wide")
    return out


def psd_numbers(x, comp, psd, band):
    f, p = welch(x, fs=1.0 / SPACING_M, window="hann", nperseg=min(len(x), 2048), noverlap=min(len(x), 2048) // 2,
                 detrend="constant")
    w, s_est = 2 * math.pi * f, p / (2 * math.pi)
    inside = (w >= 2 * math.pi / band[1]) & (w <= 2 * math.pi / band[0])
    s_target = np.array([target(psd, comp, v) for v in w[inside]])
    log_rms = float(np.sqrt(np.mean(np.log10(s_est[inside] / s_target) ** 2)))
    dw = w[1] - w[0]
    variance_ratio = float(np.sum(s_est[inside]) * dw / (np.sum(s_target) * dw))
    return w, s_est, log_rms, variance_ratio


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("irregular")
    parser.add_argument("perfect")
    parser.add_argument("--psd", default="fra_class_4")
    parser.add_argument("--band", nargs=2, type=float, default=[1.5, 120.0], metavar=("MIN_M", "MAX_M"))
    parser.add_argument("--from-s", type=float, default=12.0)
    parser.add_argument("-o", "--output", default=None)
    args = parser.parse_args(argv)
    try:
        irr, perf = read(args.irregular, args.from_s), read(args.perfect, args.from_s)
        if "left_vertical" not in irr:
            raise KeyError(f"{args.irregular}: no /track/irregularity channels (a run without irregularities?)")
    except (OSError, KeyError) as e:
        print(f"irregularity_report: {e}", file=sys.stderr)
        return 2

    print(f"rows from t = {args.from_s} s: irregular {len(irr['t'])}, perfect {len(perf['t'])}; "
          f"front wheelset chainage {irr['s'][0]:.1f} … {irr['s'][-1]:.1f} m")
    print("wheel  std Q irregular [kN]  std Q perfect [kN]  mean Q irregular [kN]")
    names = [f"{a}{side}" for a in range(1, 7) for side in "LR"]
    sd_irr, sd_perf = irr["Q"].std(axis=0), perf["Q"].std(axis=0)
    for i, n in enumerate(names):
        print(f"{n:>5}  {sd_irr[i] / 1e3:20.3f}  {sd_perf[i] / 1e3:18.3f}  {irr['Q'][:, i].mean() / 1e3:21.2f}")
    te_irr, te_perf = irr["TE"].mean(), perf["TE"].mean()
    print(f"mean tractive effort: irregular {te_irr / 1e3:.2f} kN, perfect {te_perf / 1e3:.2f} kN, "
          f"loss {(te_perf - te_irr) / 1e3:.2f} kN ({100 * (te_perf - te_irr) / te_perf:.2f} %)")
    print(f"std of the tractive effort: irregular {irr['TE'].std() / 1e3:.2f} kN, perfect {perf['TE'].std() / 1e3:.2f} kN")

    order = np.argsort(irr["s"])
    s = irr["s"][order]
    s, unique = np.unique(s, return_index=True)
    grid = np.arange(math.ceil(s[0] / SPACING_M) * SPACING_M, s[-1], SPACING_M)
    rails = {k: np.interp(grid, s, irr[k][order][unique]) for k in ("left_vertical", "right_vertical", "left_lateral",
                                                                     "right_lateral")}
    series = {"vertical": 0.5 * (rails["left_vertical"] + rails["right_vertical"]),
              "lateral": 0.5 * (rails["left_lateral"] + rails["right_lateral"]),
              "cross_level": rails["right_vertical"] - rails["left_vertical"]}
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    print(f"PSD of the irregularity under the front wheelset ({len(grid)} points, {grid[-1] - grid[0]:.0f} m) against "
          f"{args.psd}, band {args.band[0]} … {args.band[1]} m:")
    for ax, (comp, x) in zip(axes.flat, series.items()):
        w, s_est, log_rms, ratio = psd_numbers(x, comp, args.psd, args.band)
        print(f"  {comp:<12} std {x.std() * 1e3:6.2f} mm  RMS of log10(estimate/target) {log_rms:.3f}  "
              f"variance ratio {ratio:.3f}")
        ax.loglog(w[1:], s_est[1:], lw=0.8, label="under wheelset 1 (Welch)")
        band_w = np.logspace(math.log10(2 * math.pi / args.band[1]), math.log10(2 * math.pi / args.band[0]), 200)
        ax.loglog(band_w, [target(args.psd, comp, v) for v in band_w], "k--", lw=1.2, label=f"target {args.psd}")
        ax.set_title(f"{comp.replace('_', '-')}: log-RMS {log_rms:.2f}, variance ratio {ratio:.2f}")
        ax.set_xlabel("spatial frequency Ω [rad/m]")
        ax.set_ylabel("PSD [m²/(rad/m)]")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=8)
    ax = axes[1, 1]
    x = np.arange(12)
    ax.bar(x - 0.2, sd_irr / 1e3, 0.4, label="irregular")
    ax.bar(x + 0.2, sd_perf / 1e3, 0.4, label="perfect")
    ax.set_xticks(x)
    ax.set_xticklabels(names)
    ax.set_ylabel("std of the wheel load [kN]")
    ax.set_title(f"TE {te_irr / 1e3:.1f} vs {te_perf / 1e3:.1f} kN (loss {(te_perf - te_irr) / 1e3:.2f} kN)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = args.output or os.path.splitext(args.irregular)[0] + "_report.png"
    save_atomically(fig, out)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
