#!/usr/bin/env bash
# Test of scripts/plot_sweep.py on summaries in the format `locosim sweep` writes, made here:
# a 3 × 3 × 2 grid (mu0_dry × wet_patch_length_m × variant, two points failed, one pending)
# and a Monte Carlo set (a sampled friction.conditions.dry.mu_s, four samples per
# wet_patch_length_m). Each mode gives a PNG: one parameter with the default groups,
# a categorical x (variant), several points per x and group (the means drawn), the sampled
# column left out of the default groups, two parameters (one panel per variant), scaled.
# The figures hold what the fixtures do: each line point is the mean of the done points at
# its x (read from the fixture here), the title counts the missing points, a failed or
# pending cell says so.
# An unknown metric or parameter exits 2 listing the valid names; a file that is not a
# summary exits 2 naming it.
# Usage: plot_sweep_test.sh SOURCE_DIR
set -u
source_dir=$1
script="$source_dir/scripts/plot_sweep.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

/usr/bin/python3 - "$work" <<'PY' || { echo "FAIL: writing the fixtures"; exit 1; }
import csv
import math
import random
import sys

work = sys.argv[1]
axle_figures = [f"{name}_axle{k}" for name in ("utilisation", "max_creep", "slip_energy_J")
                for k in range(1, 7)]
figures = ["mean_tractive_effort_N", "time_to_target_s", "distance_to_target_m",
           "rail_energy_J"] + axle_figures


def figure_values(mu, wet_m, bogie):
    # Any smooth function of the parameters serves: the test checks the drawing, not a model.
    effort = 9.81e3 * 126 * mu * (1.0 - wet_m / 400.0) * (0.95 if bogie else 1.0)
    values = [effort, 4.0e6 / effort, 500.0, effort * 500.0]
    values += [0.9] * 6 + [0.01 * (1 + wet_m / 100.0)] * 6 + [1.0e3 * wet_m] * 6
    return [f"{v:.6g}" for v in values]


def write(name, swept, points):
    with open(f"{work}/{name}", "w", newline="") as f:
        f.write("# locosim_version: 0.1.0\n# git_commit: 0000000\n")
        f.write(f"# swept: {','.join(swept)}\n")
        out = csv.writer(f, lineterminator="\n")
        out.writerow(["point", "status"] + swept + ["file", "error"] + figures)
        for k, (status, params, error, values) in enumerate(points, start=1):
            out.writerow([f"p{k:04d}", status] + params + [f"p{k:04d}.h5", error] + values)


grid = []
for variant in ("axle:ac_induction", "bogie:ac_induction"):
    for mu in (0.30, 0.35, 0.40):
        for wet_m in (0, 50, 100):
            status, error = "done", ""
            if (variant, mu, wet_m) in (("axle:ac_induction", 0.35, 50), ("bogie:ac_induction", 0.40, 100)):
                status, error = "failed", "simulation error: wheelset 3 lifted, at t = 12.5 s"
            if (variant, mu, wet_m) == ("bogie:ac_induction", 0.30, 0):
                status = "pending"
            values = figure_values(mu, wet_m, variant.startswith("bogie")) if status == "done" \
                else ["nan"] * len(figures)
            grid.append((status, [f"{mu:g}", f"{wet_m:g}", variant], error, values))
write("grid.csv", ["mu0_dry", "wet_patch_length_m", "variant"], grid)

rng = random.Random(7)
samples = []
for wet_m in (0, 50, 100, 150):
    for _ in range(4):
        mu = rng.uniform(0.28, 0.42)
        samples.append(("done", [f"{mu:.6f}", f"{wet_m:g}"], "", figure_values(mu, wet_m, False)))
samples.append(("invalid", ["0.1", "200"], "friction.conditions.dry.mu_s: below mu_k", ["nan"] * len(figures)))
write("monte_carlo.csv", ["friction.conditions.dry.mu_s", "wet_patch_length_m"], samples)
PY

png() {  # png NAME ARGS...: plots into $work/NAME.png and checks it is a PNG
  local name=$1
  shift
  /usr/bin/python3 "$script" "$@" -o "$work/$name.png" >"$work/out" 2>&1 || { echo "FAIL: $name: $(cat "$work/out")"; exit 1; }
  [ "$(head -c 8 "$work/$name.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "FAIL: $name: not a PNG"; exit 1; }
  grep -q "$work/$name.png" "$work/out" || { echo "FAIL: $name: the PNG path is not printed"; exit 1; }
}
png one_parameter "$work/grid.csv" --metric mean_tractive_effort_N --x mu0_dry --scale 1e-3 --unit kN
png categorical "$work/grid.csv" --metric time_to_target_s --x variant
png repeated "$work/grid.csv" --metric rail_energy_J --x mu0_dry --group variant --scale 1e-6 --unit MJ
png one_group "$work/grid.csv" --metric max_creep_axle3 --x wet_patch_length_m --group none
png monte_carlo "$work/monte_carlo.csv" --metric mean_tractive_effort_N --x wet_patch_length_m
png two_parameters "$work/grid.csv" --metric mean_tractive_effort_N --x wet_patch_length_m --y mu0_dry
png two_one_panel "$work/monte_carlo.csv" --metric slip_energy_J_axle1 --x wet_patch_length_m \
  --y friction.conditions.dry.mu_s

# What is drawn: the lines' means against the fixtures' own values (read here with csv),
# the failed and pending points left out and named in the title and in their cells.
/usr/bin/python3 - "$source_dir/scripts" "$work" <<'PY' || { echo "FAIL: the figures' contents"; exit 1; }
import csv
import sys

sys.path.insert(0, sys.argv[1])
work = sys.argv[2]
import plot_sweep  # noqa: E402


def rows(name):
    with open(f"{work}/{name}", newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def figure(*argv):
    args = plot_sweep.parse_args(list(argv) + ["-o", f"{work}/unused.png"])
    return plot_sweep.draw(plot_sweep.read_summary(args.file), args)


def close(a, b):
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b), 1.0)


grid = rows("grid.csv")
fig = figure(f"{work}/grid.csv", "--metric", "rail_energy_J", "--x", "mu0_dry", "--group", "variant",
             "--scale", "1e-6", "--unit", "MJ")
ax = fig.axes[0]
assert "15 of 18 points plotted; missing: 2 failed, 1 pending" in ax.get_title(), ax.get_title()
assert ax.get_ylabel() == "rail_energy_J [MJ]", ax.get_ylabel()
assert "pooled over wet_patch_length_m" in ax.get_title(), ax.get_title()
lines = [line for line in ax.get_lines() if len(line.get_xdata())]
assert len(lines) == 2, len(lines)
for line, variant in zip(lines, ("axle:ac_induction", "bogie:ac_induction")):
    for x, y in zip(line.get_xdata(), line.get_ydata()):
        energies = [float(r["rail_energy_J"]) for r in grid
                    if r["variant"] == variant and float(r["mu0_dry"]) == x and r["status"] == "done"]
        assert len(energies) in (2, 3) and close(y, 1e-6 * sum(energies) / len(energies)), (variant, x, y)
legend = [t.get_text() for t in ax.get_legend().get_texts()]
assert "variant=axle:ac_induction: mean of 2–3 points per x" in legend, legend

samples = rows("monte_carlo.csv")
fig = figure(f"{work}/monte_carlo.csv", "--metric", "mean_tractive_effort_N", "--x", "wet_patch_length_m")
ax = fig.axes[0]
lines = [line for line in ax.get_lines() if len(line.get_xdata())]
assert len(lines) == 1, "the sampled mu_s must not make groups"
assert list(lines[0].get_xdata()) == [0, 50, 100, 150], lines[0].get_xdata()
for x, y in zip(lines[0].get_xdata(), lines[0].get_ydata()):
    efforts = [float(r["mean_tractive_effort_N"]) for r in samples
               if float(r["wet_patch_length_m"]) == x and r["status"] == "done"]
    assert len(efforts) == 4 and close(y, sum(efforts) / 4), (x, y)
assert "16 of 17 points plotted; missing: 1 invalid" in ax.get_title(), ax.get_title()
assert "pooled over friction.conditions.dry.mu_s" in ax.get_title(), ax.get_title()

# A sampled x: the points, and the means of three bins of equal count (6, 5, 5 of the 16).
fig = figure(f"{work}/monte_carlo.csv", "--metric", "mean_tractive_effort_N", "--x",
             "friction.conditions.dry.mu_s", "--group", "none")
ax = fig.axes[0]
lines = [line for line in ax.get_lines() if len(line.get_xdata())]
assert len(lines) == 1, len(lines)
done = sorted((float(r["friction.conditions.dry.mu_s"]), float(r["mean_tractive_effort_N"]))
              for r in samples if r["status"] == "done")
start = 0
for k, size in enumerate((6, 5, 5)):
    chunk = done[start:start + size]
    start += size
    assert close(lines[0].get_xdata()[k], sum(x for x, _ in chunk) / size), k
    assert close(lines[0].get_ydata()[k], sum(y for _, y in chunk) / size), k

fig = figure(f"{work}/grid.csv", "--metric", "mean_tractive_effort_N", "--x", "wet_patch_length_m",
             "--y", "mu0_dry")
panels = [ax for ax in fig.axes if ax.get_title()]
assert [ax.get_title() for ax in panels] == ["variant=axle:ac_induction", "variant=bogie:ac_induction"]
cells = {(round(t.get_position()[0]), round(t.get_position()[1])): t.get_text() for t in panels[1].texts}
# x = 0, 50, 100 m and y = 0.30, 0.35, 0.40 are cells 0..2.
assert cells[(0, 0)] == "pending" and cells[(2, 2)] == "failed", cells
effort = [float(r["mean_tractive_effort_N"]) for r in grid if r["variant"] == "bogie:ac_induction"
          and r["wet_patch_length_m"] == "50" and r["mu0_dry"] == "0.35"]
assert close(float(cells[(1, 1)]), round(effort[0], -2)), (cells[(1, 1)], effort)
PY

fails() {  # fails WHAT TEXT ARGS...: the script must exit 2 with TEXT in its message
  local what=$1 text=$2
  shift 2
  /usr/bin/python3 "$script" "$@" >/dev/null 2>"$work/err"
  local status=$?
  [ $status -eq 2 ] || { echo "FAIL: $what must exit 2 (got $status)"; exit 1; }
  grep -qF -- "$text" "$work/err" || { echo "FAIL: $what: message: $(cat "$work/err")"; exit 1; }
}
fails "an unknown metric" "mean_tractive_effort_N, time_to_target_s" \
  "$work/grid.csv" --metric tractive_effort --x mu0_dry -o "$work/x.png"
fails "an unknown metric" "'tractive_effort'" "$work/grid.csv" --metric tractive_effort --x mu0_dry -o "$work/x.png"
fails "an unknown parameter" "mu0_dry, wet_patch_length_m, variant" \
  "$work/grid.csv" --metric rail_energy_J --x mu0 -o "$work/x.png"
fails "an unknown group" "'speed'" "$work/grid.csv" --metric rail_energy_J --x mu0_dry --group speed -o "$work/x.png"
fails "a figure used as a parameter" "unknown parameter 'file'" \
  "$work/grid.csv" --metric rail_energy_J --x file -o "$work/x.png"
fails "--scale without --unit" "--unit" "$work/grid.csv" --metric rail_energy_J --x mu0_dry --scale 1e-6 -o "$work/x.png"
printf 'chainage_m,vertical_m\n0,0\n' >"$work/other.csv"
fails "a CSV that is not a summary" "$work/other.csv" "$work/other.csv" --metric rail_energy_J --x mu0_dry -o "$work/x.png"
fails "a missing file" "$work/none.csv" "$work/none.csv" --metric rail_energy_J --x mu0_dry -o "$work/x.png"
[ -e "$work/x.png" ] && { echo "FAIL: a failed plot left a PNG"; exit 1; }
echo "sweep plot test passed"
