#!/usr/bin/python3
"""Duct with a one-sided cosine contraction (cases.md, case 3; the paper's Figs. 15-17).

For each case cases/duct/<case>.toml, reads the run in <out>/<case>/ (running
`eisph` first with --run or --rerun) and compares it with the finite-volume
solution of shared/reference/fv/duct_*:

    u(y) at x = 3D, 4D, 10D    relative l2 at the FV points (ours interpolated,
                               in-fluid points only); the paper gives 0.0622 at 3D
    recirculation              separation and reattachment on the lower and upper
                               walls: sign changes along x of u in the first fluid
                               particle row next to each wall, from the last snapshot
    p on y = D/2               relative l2 against the FV p for x >= 4D only (the FV
                               line is the local mid-line (y_low + D)/2, which is
                               y = D/2 only outside the contraction)

prints the table, writes it to <out>/duct_errors.{csv,md} and draws
<out>/duct_u_profiles.png (Fig. 17), duct_p_centerline.png, duct_wall_u.png
and the contour plots <out>/<case>_u.png, <case>_p.png (Figs. 15, 16).

Run with Debian's interpreter:  /usr/bin/python3 validation/duct.py [--run]
"""

import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

# case -> (case file under cases/, the case's own --set overrides)
CASES = {"duct_uniform": ("duct/uniform.toml", ()), "duct_nonuniform": ("duct/nonuniform.toml", ()),
         "duct_nonuniform_plain": ("duct/nonuniform.toml", ("kernel.gradient_correction=none",
                                                            "kernel.laplacian_correction=none"))}
D = 0.1
STATIONS = {"x3D": 3, "x4D": 4, "x10D": 10}  # profile line -> x / D
PAPER_L2_X3D = {"duct_uniform": 0.0622, "duct_nonuniform": 0.0469}  # the paper's l2 of u at x = 3D
P_FROM = 4 * D  # the centreline pressure is compared for x >= 4D
STYLE = {"duct_uniform": dict(color="tab:red", ls="-", lw=1.3), "duct_nonuniform": dict(color="tab:green", ls="-.", lw=1.3),
         "duct_nonuniform_plain": dict(color="tab:purple", ls=":", lw=1.5)}


def lower_wall(x):
    """y of the lower wall: the cosine contraction of cases.md (a = D/2, x0 = 3D, L = 2D)."""
    x = np.asarray(x, float)
    return np.where(np.abs(x - 3 * D) <= D, 0.25 * D * (1 + np.cos(2 * np.pi * (x - 3 * D) / (2 * D))), 0.0)


def load_references():
    fv = common.reference_dir("fv")
    refs = {name: common.read_csv(fv / f"duct_u_{name}.csv") for name in STATIONS}
    refs["p"] = common.read_csv(fv / "duct_p_centerline.csv")
    with open(fv / "duct_recirculation.csv") as f:
        lines = [line.strip().split(",") for line in f if line.strip()]
    header = lines[0]
    refs["recirculation"] = {r[0]: {k: float(v) for k, v in zip(header[1:], r[1:])} for r in lines[1:]}
    return refs


def bubble(crossings):
    """(separation, reattachment) of the main bubble: of the intervals from a + to - change of u
    to the next - to + change, the longest (a reattachment None if u stays negative to the end)."""
    best, best_len = (None, None), -1.0
    for i, (x, d) in enumerate(crossings):
        if d > 0:
            continue
        reat = next((xr for xr, dr in crossings[i + 1:] if dr > 0), None)
        length = (reat if reat is not None else np.inf) - x
        if length > best_len:
            best, best_len = (x, reat), length
    return best


def read_run(run_dir):
    """Our profiles, the centreline, the last snapshot and the near-wall rows."""
    res = {name: common.read_profile(run_dir, name, "y") for name in STATIONS}
    res["centerline"] = common.read_profile(run_dir, "centerline", "x", fluid_only=True)
    snap = common.read_last_snapshot(run_dir)
    dx = common.snapshot_spacing(snap)
    res["snap"], res["dx"] = snap, dx
    res["rows"] = {}
    for side in ("lower", "upper"):
        x, y, u = common.near_wall_rows(snap, dx, side)
        res["rows"][side] = (x, y, u, common.sign_changes(x, u))
    return res


def errors(res, refs):
    e = {}
    for name in STATIONS:
        ref, prof = refs[name], res[name]
        ours, valid = common.interp_fluid(prof["y"], prof["u"], prof["in_fluid"], ref["y"])
        e[f"l2_{name}"] = float(np.sqrt(np.sum((ours[valid] - ref["u"][valid]) ** 2) / np.sum(ref["u"][valid] ** 2)))
        e[f"n_{name}"] = int(valid.sum())
    c, rp = res["centerline"], refs["p"]
    keep = rp["x"] >= P_FROM - 1e-12
    e["l2_p"] = common.l2_relative(c["x"], c["p"], rp["x"][keep], rp["p"][keep])
    e["p_inlet"] = float(np.interp(0.0, c["x"], c["p"]))
    e["p_inlet_fv"] = float(np.interp(0.0, rp["x"], rp["p"]))
    for side in ("lower", "upper"):
        e[f"sep_{side}"], e[f"reat_{side}"] = bubble(res["rows"][side][3])
        e[f"crossings_{side}"] = res["rows"][side][3]
        e[f"row_y_{side}"] = float(np.median(np.abs(res["rows"][side][1] - (lower_wall(res["rows"][side][0])
                                                                         if side == "lower" else D))))
    return e


def over_d(x):
    return None if x is None else x / D


def table(results, refs):
    rec = refs["recirculation"]
    columns = ["case", "l2 u 3D", "paper 3D", "l2 u 4D", "l2 u 10D",
               "sep low/D", "FV", "reat low/D", "FV", "sep up/D", "FV", "reat up/D", "FV",
               "l2 p x>=4D", "p(0)", "FV p(0)", "mass imb", "particles", "steps", "steady", "wall s"]
    rows = []
    for case, r in results.items():
        e, s = r["errors"], r["summary"]
        mb = s.get("mass_balance", {}).get("imbalance")
        rows.append([case, common.fmt(e["l2_x3D"], ".4f"), common.fmt(PAPER_L2_X3D.get(case), ".4f"),
                     common.fmt(e["l2_x4D"], ".4f"), common.fmt(e["l2_x10D"], ".4f"),
                     common.fmt(over_d(e["sep_lower"])), common.fmt(rec["lowerWall"]["x_sep_over_D"]),
                     common.fmt(over_d(e["reat_lower"])), common.fmt(rec["lowerWall"]["x_reat_over_D"]),
                     common.fmt(over_d(e["sep_upper"])), common.fmt(rec["upperWall"]["x_sep_over_D"]),
                     common.fmt(over_d(e["reat_upper"])), common.fmt(rec["upperWall"]["x_reat_over_D"]),
                     common.fmt(e["l2_p"], ".4f"), common.fmt(e["p_inlet"], ".4f"), common.fmt(e["p_inlet_fv"], ".4f"),
                     common.fmt(mb, ".1e"), common.fmt(s.get("particles", {}).get("total")),
                     common.fmt(s.get("steps")), common.fmt(s.get("steady")),
                     common.fmt(s.get("wall_seconds"), ".1f")])
    return columns, rows


def plot_profiles(out, refs, results):
    """u(y) at x = 3D, 4D, 10D: FV lines, ours dashed (like Fig. 17)."""
    fig, axes = plt.subplots(1, 3, figsize=(11, 4.5), sharey=True)
    for ax, (name, xd) in zip(axes, STATIONS.items()):
        ax.plot(refs[name]["u"], refs[name]["y"] / D, color="k", lw=1.0, label="FV (D/160)")
        for case, r in results.items():
            p = r["res"][name]
            ax.plot(p["u"], p["y"] / D, **{**STYLE.get(case, {}), "ls": "--"}, label=f"eisph {case}")
        ax.set_title(f"x = {xd} D")
        ax.set_xlabel("u (m/s)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("y / D")
    axes[0].legend(fontsize=8)
    fig.suptitle("Duct: u across the channel")
    return common.save_figure(fig, out / "duct_u_profiles.png")


def plot_centerline(out, refs, results):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    rp = refs["p"]
    ax.plot(rp["x"] / D, rp["p"], color="k", lw=1.0, label="FV, local mid-line (y_low + D)/2")
    for case, r in results.items():
        c = r["res"]["centerline"]
        ax.plot(c["x"] / D, c["p"], **STYLE.get(case, {}), label=f"eisph {case}, y = D/2")
    ax.axvspan(2, 4, color="0.85", zorder=0, label="lines differ (not scored)")
    return common.save_plot(fig, ax, out / "duct_p_centerline.png", "x / D", r"p / $\rho$ (m$^2$/s$^2$)",
                            "Duct: pressure along the mid-line")


def plot_wall_rows(out, refs, results):
    """u of the first particle row next to each wall against x, with the FV bubble ends."""
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    rec = refs["recirculation"]
    for ax, side, key in zip(axes, ("upper", "lower"), ("upperWall", "lowerWall")):
        for case, r in results.items():
            x, _, u, _ = r["res"]["rows"][side]
            ax.plot(x / D, u, **STYLE.get(case, {}), label=f"eisph {case}")
        for k, lab in (("x_sep_over_D", "FV separation"), ("x_reat_over_D", "FV reattachment")):
            ax.axvline(rec[key][k], color="k", ls=":" if "sep" in k else "--", lw=0.9, label=lab)
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_ylabel("u (m/s)")
        ax.set_title(f"first fluid row next to the {side} wall")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[1].set_xlabel("x / D")
    return common.save_figure(fig, out / "duct_wall_u.png")


def plot_contours(out, case, res):
    snap, dx = res["snap"], res["dx"]
    solid = lambda xc, yc: (yc < lower_wall(xc) - 1e-9) | (yc > D + 1e-9)
    x = np.linspace(0, 10 * D, 401)
    return [common.contour_plot(out / f"{case}_{field}.png", snap, field, dx, solid, label, (11, 2.4),
                                f"Duct ({case}): {field} at t = {snap['time']:g} s", (x, lower_wall(x)))
            for field, label in (("u", "u (m/s)"), ("p", r"p / $\rho$ (m$^2$/s$^2$)"))]


def main(argv=None):
    args, cases = common.parse_arguments(__doc__, CASES, argv)
    refs = load_references()

    runs, failed = common.collect_runs(args, cases, CASES, read_run)
    results = {case: dict(summary=summary, res=res, errors=errors(res, refs))
               for case, (summary, res) in runs.items()}

    if not results:
        return common.no_results("duct")

    columns, rows = table(results, refs)
    title = "Duct with a one-sided contraction: against the FV solution (D/160)"
    notes = ["l2 u: relative l2 of u(y) at the FV points (in-fluid points; ours linearly interpolated). "
             "paper 3D: the paper's l2 at x = 3D (Fig. 18: uniform 0.0622, non-uniform 0.0469).",
             "sep / reat: x / D where u in the first fluid particle row next to the wall (about one dx from it) "
             "changes sign (+ to -: separation, then - to +; the longest such interval), from the last snapshot; FV: from its wall shear "
             "(duct_recirculation.csv).",
             "l2 p: our p on y = D/2 against the FV p on its local mid-line (y_low + D)/2, for x >= 4D only, where "
             "both are y = D/2 (in 2D < x < 4D the lines differ). p(0): the inlet pressure on the mid-line "
             "(there both lines are y = D/2 too); the outlet is p = 0.",
             "mass imb: (outflow - inflow) / inflow at the end of the run."]
    for case, r in results.items():
        e = r["errors"]
        for side in ("lower", "upper"):
            xs = ", ".join(f"{x / D:.3f}{'+' if d > 0 else '-'}" for x, d in e[f"crossings_{side}"])
            notes.append(f"{case}: all sign changes of u next to the {side} wall (x/D, + = to positive), row at "
                         f"about {e[f'row_y_{side}'] / D:.3f} D from the wall: {xs or 'none'}")
    out = args.out
    written = common.report_table(out / "duct_errors", title, columns, rows, notes)
    written += [plot_profiles(out, refs, results), plot_centerline(out, refs, results),
                plot_wall_rows(out, refs, results)]
    for case, r in results.items():
        written += plot_contours(out, case, r["res"])
    return common.report_written(written, failed)


if __name__ == "__main__":
    sys.exit(main())
