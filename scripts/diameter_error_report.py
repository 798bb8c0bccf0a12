#!/usr/bin/python3
"""locosim — scenario (c): Case 1 with a wheel diameter error on axle 1, per control configuration.

Usage: /usr/bin/python3 scripts/diameter_error_report.py [--locosim build/src/locosim]
       [--config configs/case1_locomotive.yaml] [--error-percent 2.0] [--out-dir results/diameter_error]
       [--rerun] [-o REPORT.csv]

For each control configuration (locomotive, bogie, axle) it writes two variants of the config
into --out-dir, nominal wheels and both wheels of axle 1 larger in diameter by --error-percent
(`wheels: radius_error_mm: {axle1: …}`, the true radius; the controllers keep the nominal), runs
`locosim run` on each (skipped when its result exists, unless --rerun) and reports per run: the
mean tractive effort over the dry part before the wet section (4–6 s), the wet section (6–8 s)
and the dry part after it (8–10 s); the difference the error makes [kN and %]; per controller
the reference axle (/control/reference_axle) most often chosen in each part; axle 1's true
creep (/wheels/creep, mean of its wheels) and the creep its controller sees with the nominal
radius (/axles/wheel_speed / V − 1), both mean over 4–6 s, and axle 1's normal load there (a
larger wheel lifts its bogie corner in the planar model and takes load from the other axles).
Reads through scripts/locosim_results.py; units in the column names.
"""

import argparse
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import locosim_results as lr  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PARTS = {"dry_before": (4.0, 6.0), "wet": (6.0, 8.0), "dry_after": (8.0, 10.0)}


def variant_text(base_text, config_dir, configuration, error_mm):
    text = base_text.replace("file: ../models/", "file: " + os.path.join(os.path.dirname(config_dir), "models") + "/")
    text = text.replace("  configuration: axle ", f"  configuration: {configuration} ")
    if f"  configuration: {configuration} " not in text:
        raise SystemExit(f"cannot set control.configuration = {configuration} in the config")
    if error_mm != 0.0:
        text += f"\nwheels:\n  radius_error_mm: {{axle1: {error_mm:.6g}}}   # true radius minus nominal [mm]\n"
    return text


def mode(values):
    values = np.asarray(values).astype(int)
    return int(np.bincount(values - values.min()).argmax() + values.min()) if values.size else 0


def figures(path):
    vehicle = lr.frame(path, "vehicle")
    axles = lr.frame(path, "axles")
    wheels = lr.frame(path, "wheels")
    control = lr.frame(path, "control")
    t = vehicle.index.values
    out = {}
    for name, (a, b) in PARTS.items():
        w = (t >= a) & (t < b)
        out[f"TE_{name}_kN"] = float(vehicle["tractive_effort"].values[w].mean()) / 1e3
        refs = [c for c in control.columns if c.startswith("reference_axle[")]
        out[f"reference_axle_{name}"] = " ".join(str(mode(control[c].values[w])) for c in refs)
    w = (t >= 4.0) & (t < 6.0)
    V = vehicle["speed"].values[w]
    out["axle1_true_creep_dry"] = float(0.5 * (wheels["creep[wheel=1L]"].values[w] + wheels["creep[wheel=1R]"].values[w]).mean())
    out["axle1_estimated_creep_dry"] = float((axles["wheel_speed[axle=1]"].values[w] / V - 1.0).mean())
    out["axle1_load_dry_kN"] = float(axles["normal_load[axle=1]"].values[w].mean()) / 1e3
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--locosim", default=os.path.join(ROOT, "build", "src", "locosim"))
    parser.add_argument("--config", default=os.path.join(ROOT, "configs", "case1_locomotive.yaml"))
    parser.add_argument("--error-percent", type=float, default=2.0)
    parser.add_argument("--out-dir", default=os.path.join(ROOT, "results", "diameter_error"))
    parser.add_argument("--rerun", action="store_true")
    parser.add_argument("-o", "--output")
    a = parser.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    config = os.path.abspath(a.config)
    base = open(config).read()
    radius_m = 0.5335
    error_mm = a.error_percent / 100.0 * radius_m * 1e3
    rows = []
    for configuration in ("locomotive", "bogie", "axle"):
        results = {}
        for label, e in (("nominal", 0.0), ("error", error_mm)):
            stem = f"case1_{configuration}_{label}"
            cfg = os.path.join(a.out_dir, stem + ".yaml")
            h5 = os.path.join(a.out_dir, stem + ".h5")
            with open(cfg, "w") as f:
                f.write(variant_text(base, os.path.dirname(config), configuration, e))
            if a.rerun or not os.path.exists(h5):
                subprocess.run([a.locosim, "run", cfg, "-o", h5, "--quiet", "--no-plot"], check=True)
            results[label] = figures(h5)
        n, err = results["nominal"], results["error"]
        row = {"configuration": configuration, "axle1_radius_error_mm": round(error_mm, 3)}
        for part in PARTS:
            row[f"TE_{part}_nominal_kN"] = round(n[f"TE_{part}_kN"], 2)
            row[f"TE_{part}_error_kN"] = round(err[f"TE_{part}_kN"], 2)
            row[f"TE_{part}_change_pct"] = round(100.0 * (err[f"TE_{part}_kN"] / n[f"TE_{part}_kN"] - 1.0), 2)
        for part in PARTS:
            row[f"reference_axle_{part}_nominal"] = n[f"reference_axle_{part}"]
            row[f"reference_axle_{part}_error"] = err[f"reference_axle_{part}"]
        row["axle1_true_creep_dry_error"] = round(err["axle1_true_creep_dry"], 5)
        row["axle1_estimated_creep_dry_error"] = round(err["axle1_estimated_creep_dry"], 5)
        row["axle1_true_creep_dry_nominal"] = round(n["axle1_true_creep_dry"], 5)
        row["axle1_load_dry_nominal_kN"] = round(n["axle1_load_dry_kN"], 2)
        row["axle1_load_dry_error_kN"] = round(err["axle1_load_dry_kN"], 2)
        rows.append(row)
    lr.write_rows(rows, a.output)


if __name__ == "__main__":
    main()
