#!/usr/bin/python3
"""Backward-facing step (a case of our own, cases/step/backward_facing_step.toml).

Expansion ratio 2 (step height h = 0.05 m, channel 2 h behind the step, step
face at x = 0.2), developed inlet profile of mean U = 0.1 m/s, nu = 1e-4:
Re = U (2 h)/nu = 100.  Reads the run in <out>/<case>/ (running `eisph` first
with --run or --rerun) and reports the recirculation behind the step from
u on the line "lower_wall_near" (y = h/40 above the lower wall):

    reattachment   the first change of u from negative to positive, x measured
                   from the step face, in step heights
    secondary      any later separation (+ to -) and its reattachment
    corner eddy    u > 0 between the step face and the first - change, if any

and the sign changes of u in the first particle row below the upper wall
(last snapshot).  There is no reference number to assert: the table shows the
published figure for this geometry, about x_r/h = 3 (Armaly et al. 1983,
expansion ratio 1.94, Re_D = 100), for orientation.  Prints the table, writes
it to <out>/step_recirculation.{csv,md} and draws <out>/step_*.png.

Run with Debian's interpreter:  /usr/bin/python3 validation/step.py [--run]
"""

import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

# case -> (case file under cases/, the case's own --set overrides)
CASES = {"backward_facing_step": ("step/backward_facing_step.toml", ())}
H_STEP, X_STEP, H_CHANNEL = 0.05, 0.2, 0.1
ARMALY_XR_OVER_H = 3.0  # about: Armaly et al. (1983), Re_D = 100, expansion ratio 1.94
STYLE = {"backward_facing_step": dict(color="tab:red", ls="-")}


def solid(xc, yc):
    """Triangle centroids in the step block or outside the channel."""
    return ((xc < X_STEP - 1e-9) & (yc < H_STEP - 1e-9)) | (yc < -1e-9) | (yc > H_CHANNEL + 1e-9)


def recirculation(x, u):
    """From u along a line just above the lower wall behind the step (x sorted, from the face).

    Returns {"crossings": [(x, dir)], "reattachment": x of the first - to + change,
    "secondary": [(separation, reattachment or None)] after it, "corner_eddy": x of the
    first + to - change when u > 0 next to the face before it (else None)}.
    """
    cross = common.sign_changes(x, u)
    first_reat = next((i for i, (_, d) in enumerate(cross) if d > 0), None)
    res = {"crossings": cross, "reattachment": None, "secondary": [], "corner_eddy": None}
    if first_reat is None:
        return res
    res["reattachment"] = cross[first_reat][0]
    before = cross[:first_reat]
    if before and before[0][1] < 0:
        res["corner_eddy"] = before[0][0]
    rest = cross[first_reat + 1:]
    for i, (xs, d) in enumerate(rest):
        if d < 0:
            xr = next((xx for xx, dd in rest[i + 1:] if dd > 0), None)
            res["secondary"].append((xs, xr))
    return res


def read_run(run_dir):
    res = {"near": common.read_profile(run_dir, "lower_wall_near", "x", fluid_only=True),
           "x2h": common.read_profile(run_dir, "x_step_plus_2h", "y")}
    near = res["near"]
    behind = near["x"] >= X_STEP - 1e-12
    res["recirculation"] = recirculation(near["x"][behind], near["u"][behind])
    res["near_y"] = float(np.median(near["y"])) if len(near["y"]) else None
    snap = common.read_last_snapshot(run_dir)
    dx = common.snapshot_spacing(snap)
    res["snap"], res["dx"] = snap, dx
    x, y, u = common.near_wall_rows(snap, dx, "upper")
    res["upper_row"] = (x, u, common.sign_changes(x, u))
    x, y, u = common.near_wall_rows(snap, dx, "lower")
    keep = x > X_STEP
    res["lower_row"] = (x[keep], u[keep], common.sign_changes(x[keep], u[keep]))
    return res


def over_h(x):
    return None if x is None else (x - X_STEP) / H_STEP


def table(results):
    columns = ["case", "x_r/h", "Armaly (about)", "x_r/h (snapshot row)", "corner eddy to x/h", "secondary sep/h",
               "secondary reat/h", "upper-wall sign changes", "mass imb", "particles", "steps", "steady", "wall s"]
    rows = []
    for case, r in results.items():
        rec, s = r["res"]["recirculation"], r["summary"]
        sec = rec["secondary"][0] if rec["secondary"] else (None, None)
        lower_snap = next((x for x, d in r["res"]["lower_row"][2] if d > 0), None)
        upper = r["res"]["upper_row"][2]
        rows.append([case, common.fmt(over_h(rec["reattachment"])), f"{ARMALY_XR_OVER_H:g}",
                     common.fmt(over_h(lower_snap)), common.fmt(over_h(rec["corner_eddy"])),
                     common.fmt(over_h(sec[0])), common.fmt(over_h(sec[1])),
                     " ".join(f"{over_h(x):.2f}{'+' if d > 0 else '-'}" for x, d in upper) or "none",
                     common.fmt(s.get("mass_balance", {}).get("imbalance"), ".1e"),
                     common.fmt(s.get("particles", {}).get("total")), common.fmt(s.get("steps")),
                     common.fmt(s.get("steady")), common.fmt(s.get("wall_seconds"), ".1f")])
    return columns, rows


def plot_profile(out, results):
    """u(y) at x = step + 2 h."""
    fig, ax = plt.subplots(figsize=(5, 5))
    for case, r in results.items():
        p = r["res"]["x2h"]
        ax.plot(p["u"], p["y"] / H_STEP, **STYLE.get(case, {}), label=f"eisph {case}")
    ax.axvline(0, color="0.5", lw=0.6)
    return common.save_plot(fig, ax, out / "step_u_x2h.png", "u (m/s)", "y / h",
                            "Backward-facing step: u at x = step + 2 h")


def plot_wall(out, results):
    """u just above the lower wall against the distance from the step face."""
    fig, ax = plt.subplots(figsize=(8, 4))
    for case, r in results.items():
        n = r["res"]["near"]
        ax.plot(over_h(n["x"]), n["u"], **STYLE.get(case, {}), label=f"eisph {case}, y = {r['res']['near_y']:g} m")
        xr = r["res"]["recirculation"]["reattachment"]
        if xr is not None:
            ax.axvline(over_h(xr), color=STYLE.get(case, {}).get("color", "k"), ls=":", lw=1,
                       label=f"reattachment x/h = {over_h(xr):.2f}")
    ax.axvspan(ARMALY_XR_OVER_H - 0.25, ARMALY_XR_OVER_H + 0.25, color="0.85", zorder=0,
               label="about 3 h (Armaly et al. 1983)")
    ax.axhline(0, color="0.5", lw=0.6)
    return common.save_plot(fig, ax, out / "step_wall_u.png", "(x - x_step) / h", "u (m/s)",
                            "Backward-facing step: u just above the lower wall")


def plot_contour(out, case, res):
    snap, dx = res["snap"], res["dx"]

    def zero_line(ax):
        try:
            ax.tricontour(snap["x"][snap["kind"] == 0], snap["y"][snap["kind"] == 0], snap["u"][snap["kind"] == 0],
                          levels=[0.0], colors="w", linewidths=0.8)
        except (ValueError, RuntimeError):
            pass

    return common.contour_plot(out / f"step_{case}_u.png", snap, "u", dx, solid, "u (m/s)", (11, 2.6),
                               f"Backward-facing step ({case}): u at t = {snap['time']:g} s (white: u = 0)",
                               ([0, X_STEP, X_STEP, 0.8], [H_STEP, H_STEP, 0, 0]), draw=zero_line)


def main(argv=None):
    args, cases = common.parse_arguments(__doc__, CASES, argv)

    runs, failed = common.collect_runs(args, cases, CASES, read_run)
    results = {case: dict(summary=summary, res=res)
               for case, (summary, res) in runs.items()}

    if not results:
        return common.no_results("step")

    columns, rows = table(results)
    title = "Backward-facing step (expansion ratio 2, Re_D = 100): recirculation behind the step"
    notes = ["x_r/h: first change of u from negative to positive on lower_wall_near (h/40 above the lower wall), "
             "measured from the step face x = 0.2, in step heights h = 0.05 m. x_r/h (snapshot row): the same from "
             "the first fluid particle row above the lower wall in the last snapshot.",
             "Armaly (about): Armaly et al. (1983) measured about x_r/h = 3 at Re_D = 100 for expansion ratio "
             "1.94; shown for orientation, not asserted.",
             "corner eddy: u > 0 next to the step face, up to the first + to - change; secondary: a later "
             "separation and reattachment on the lower wall; upper wall: sign changes of u in the first particle "
             "row below it (x/h from the step face, + = to positive)."]
    for case, r in results.items():
        xs = ", ".join(f"{over_h(x):.3f}{'+' if d > 0 else '-'}" for x, d in r["res"]["recirculation"]["crossings"])
        notes.append(f"{case}: all sign changes on lower_wall_near (x/h): {xs or 'none'}")
    out = args.out
    written = common.report_table(out / "step_recirculation", title, columns, rows, notes)
    written += [plot_profile(out, results), plot_wall(out, results)]
    for case, r in results.items():
        written.append(plot_contour(out, case, r["res"]))
    return common.report_written(written, failed)


if __name__ == "__main__":
    sys.exit(main())
