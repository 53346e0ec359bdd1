#!/usr/bin/python3
"""Cylinder in a channel (cases.md, case 4; the paper's Figs. 21-24).

For each case, reads the run in <out>/<case>/ (running `eisph` first with
--run or --rerun) and compares it with the finite-volume solution of
shared/reference/fv/cylinder_*:

    u(y) on x = 1.5 D          relative l2 at the FV points in the fluid (Fig. 23)
    p on the cylinder surface  relative l2 against theta over 0..180 deg, ours from the top
                               half (theta >= 0); the bottom-top asymmetry (Fig. 24)
    Cd, Cd_pressure, Cd_viscous, Cl   against cylinder_forces.csv (Cd = Fx / (0.5 rho U^2 D))

The cases are `cylinder_uniform` (cases/cylinder/uniform.toml, its outlet rule)
and `cylinder_uniform_outlet_copy`: the same file run with
--set solver.outlet_pressure=copy (the paper's outlet), so the table also
compares the two outlet pressure treatments, with p along the channel's
mid-height y = 2.5 D from the last snapshot (its slope in the interior and
next to the outlet).  Prints the table, writes it to
<out>/cylinder_errors.{csv,md} and draws <out>/cylinder_*.png.

Run with Debian's interpreter:  /usr/bin/python3 validation/cylinder.py [--run]
"""

import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

# case -> (case file under cases/, the case's own --set overrides)
CASES = {"cylinder_uniform": ("cylinder/uniform.toml", ()),
         "cylinder_uniform_outlet_copy": ("cylinder/uniform.toml", ("solver.outlet_pressure=copy",)),
         "cylinder_nonuniform": ("cylinder/nonuniform.toml", ())}
D, H, L = 0.1, 0.5, 1.0              # diameter, channel height and length
CENTRE, RADIUS = (0.15, 0.25), 0.05
U_IN, RHO = 0.2, 1.0
BODY = "cylinder"
INTERIOR = (0.6, 0.9)                # x range of the interior pressure slope on the mid-height
OUTLET_CELLS = 3                     # the outlet slope: over the last OUTLET_CELLS spacings
STYLE = {"cylinder_uniform": dict(color="tab:red", ls="-", marker="o"),
         "cylinder_uniform_outlet_copy": dict(color="tab:blue", ls="--", marker="s"),
         "cylinder_nonuniform": dict(color="tab:green", ls="-.", marker="^")}


def load_references():
    fv = common.reference_dir("fv")
    refs = {"u": common.read_csv(fv / "cylinder_u_x1p5D.csv"), "surface": common.read_csv(fv / "cylinder_surface_p.csv")}
    with open(fv / "cylinder_forces.csv") as f:
        lines = [line.strip().split(",") for line in f if line.strip()]
    refs["forces"] = {r[0]: {k: float(v) for k, v in zip(lines[0][1:], r[1:])} for r in lines[1:]}
    return refs


def solid(xc, yc):
    """Triangle centroids in the cylinder or outside the channel."""
    return (np.hypot(xc - CENTRE[0], yc - CENTRE[1]) < RADIUS - 1e-9) | (yc < -1e-9) | (yc > H + 1e-9)


def slope(x, p, lo, hi):
    """Least-squares dp/dx of the points with lo <= x <= hi (None if fewer than two)."""
    keep = (x >= lo - 1e-12) & (x <= hi + 1e-12) & np.isfinite(p)
    return float(np.polyfit(x[keep], p[keep], 1)[0]) if keep.sum() >= 2 else None


def read_run(run_dir):
    res = {"u": common.read_profile(run_dir, "x1p5D", "y")}
    surf = common.read_csv(common.Path(run_dir) / "profiles" / f"{BODY}_surface.csv")
    order = np.argsort(surf["theta_deg"])
    res["surface"] = {k: v[order] for k, v in surf.items()}
    res["forces_history"] = common.read_forces(run_dir, BODY)
    snap = common.read_last_snapshot(run_dir)
    dx = common.snapshot_spacing(snap)
    res["snap"], res["dx"] = snap, dx
    kinds = [common.PARTICLE_KINDS[k] for k in ("fluid", "inlet", "outlet")]
    row = np.isin(snap["kind"], kinds) & (np.abs(snap["y"] - H / 2) < 0.5 * dx)
    o = np.argsort(snap["x"][row])
    res["mid"] = (snap["x"][row][o], snap["p"][row][o])
    return res


def errors(res, refs, summary):
    e = {}
    ru, pu = refs["u"], res["u"]
    ours, valid = common.interp_fluid(pu["y"], pu["u"], pu["in_fluid"], ru["y"])
    valid &= ru["in_fluid"] > 0.5
    e["l2_u"] = float(np.sqrt(np.sum((ours[valid] - ru["u"][valid]) ** 2) / np.sum(ru["u"][valid] ** 2)))
    e["n_u"] = int(valid.sum())

    s, rs = res["surface"], refs["surface"]
    th = rs["theta_deg"]
    # Periodic interpolation over the whole circle: between two top-half points it uses the
    # top half only; below the first top angle / above the last it bridges to the nearest
    # bottom point across 0 / 180 deg.
    top = np.interp(th, s["theta_deg"], s["p"], period=360)
    bottom = np.interp(-th, s["theta_deg"], s["p"], period=360)
    e["l2_surface"] = float(np.sqrt(np.sum((top - rs["p"]) ** 2) / np.sum(rs["p"] ** 2)))
    e["asym"] = float(np.sqrt(np.sum((bottom - top) ** 2) / np.sum(top ** 2)))
    e["p_front"] = float(np.interp(0.0, s["theta_deg"], s["p"], period=360))
    e["p_front_fv"] = float(np.interp(0.0, th, rs["p"]))
    e["surface_top"], e["surface_bottom"] = (th, top), (th, bottom)

    f = summary.get("forces", {}).get(BODY, {})
    for k in ("Cd", "Cd_pressure", "Cd_viscous", "Cl"):
        e[k] = f.get(k)
    cd_fv = refs["forces"]["total"]["Cd"]
    e["Cd_err"] = None if e["Cd"] is None else (e["Cd"] - cd_fv) / cd_fv

    x, p = res["mid"]
    dx = res["dx"]
    e["dpdx_interior"] = slope(x, p, *INTERIOR)
    e["dpdx_outlet"] = slope(x, p, L - OUTLET_CELLS * dx, L)
    return e


def table(results, refs):
    fr = refs["forces"]
    columns = ["case", "outlet p", "Cd", "FV Cd", "Cd err", "Cd_p", "FV", "Cd_v", "FV", "Cl", "FV Cl",
               "l2 u 1.5D", "l2 p surf", "asym b-t", "p front", "FV", "dp/dx 6-9D", f"dp/dx last {OUTLET_CELLS}dx",
               "mass imb", "particles", "steps", "steady", "wall s"]
    rows = []
    for case, r in results.items():
        e, s = r["errors"], r["summary"]
        rows.append([case, str(s.get("scheme", {}).get("outlet_pressure", "-")),
                     common.fmt(e["Cd"], ".3f"), common.fmt(fr["total"]["Cd"], ".3f"),
                     "-" if e["Cd_err"] is None else f"{100 * e['Cd_err']:+.2f} %",
                     common.fmt(e["Cd_pressure"], ".3f"), common.fmt(fr["pressure"]["Cd"], ".3f"),
                     common.fmt(e["Cd_viscous"], ".3f"), common.fmt(fr["viscous"]["Cd"], ".3f"),
                     common.fmt(e["Cl"], ".2e"), common.fmt(fr["total"]["Cl"], ".1e"),
                     common.fmt(e["l2_u"], ".4f"), common.fmt(e["l2_surface"], ".4f"), common.fmt(e["asym"], ".2e"),
                     common.fmt(e["p_front"], ".4f"), common.fmt(e["p_front_fv"], ".4f"),
                     common.fmt(e["dpdx_interior"], ".4f"), common.fmt(e["dpdx_outlet"], ".4f"),
                     common.fmt(s.get("mass_balance", {}).get("imbalance"), ".1e"),
                     common.fmt(s.get("particles", {}).get("total")), common.fmt(s.get("steps")),
                     common.fmt(s.get("steady")), common.fmt(s.get("wall_seconds"), ".1f")])
    return columns, rows


def plot_u(out, refs, results):
    """u(y) on x = 1.5 D (Fig. 23)."""
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    ru = refs["u"]
    fluid = ru["in_fluid"] > 0.5
    ax.plot(np.where(fluid, ru["u"], np.nan), ru["y"] / D, color="k", lw=1.0, label="FV")
    for case, r in results.items():
        p = r["res"]["u"]
        st = STYLE.get(case, {})
        ax.plot(p["u"], p["y"] / D, color=st.get("color"), ls=st.get("ls"), lw=1.2, label=f"eisph {case}")
    ax.axhspan((CENTRE[1] - RADIUS) / D, (CENTRE[1] + RADIUS) / D, color="0.85", zorder=0, label="cylinder")
    return common.save_plot(fig, ax, out / "cylinder_u_x1p5D.png", "u (m/s)", "y / D", "Cylinder: u on x = 1.5 D")


def plot_surface(out, refs, results):
    """p on the surface against theta, both halves of ours (Fig. 24)."""
    fig, ax = plt.subplots(figsize=(6.5, 5))
    rs = refs["surface"]
    ax.plot(rs["theta_deg"], rs["p"], color="k", lw=1.0, label="FV")
    for case, r in results.items():
        s = r["res"]["surface"]
        st = STYLE.get(case, {})
        top, bot = s["theta_deg"] >= 0, s["theta_deg"] < 0
        ax.plot(s["theta_deg"][top], s["p"][top], st.get("marker", "o"), mfc="none", mec=st.get("color"), ms=5,
                label=f"eisph {case}, top (theta >= 0)")
        ax.plot(-s["theta_deg"][bot], s["p"][bot], "+", color=st.get("color"), ms=6,
                label=f"eisph {case}, bottom (-theta)")
    ax.set_xlim(0, 180)
    return common.save_plot(fig, ax, out / "cylinder_surface_p.png", "theta (deg, from the front stagnation point)",
                            r"p / $\rho$ (m$^2$/s$^2$)", "Cylinder: surface pressure", legend=7)


def plot_midheight(out, results):
    """p along y = 2.5 D from the last snapshot, for each outlet rule."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for case, r in results.items():
        x, p = r["res"]["mid"]
        st = STYLE.get(case, {})
        for ax in axes:
            ax.plot(x / D, p, color=st.get("color"), ls=st.get("ls"), marker=".", ms=3, lw=1.0,
                    label=f"eisph {case} ({r['summary'].get('scheme', {}).get('outlet_pressure', '?')})")
    axes[0].set_title("p along y = 2.5 D")
    axes[1].set_title("near the outlet")
    axes[1].set_xlim(7, 10.05)
    near = [r["res"]["mid"] for r in results.values()]
    vals = np.concatenate([p[x >= 0.7] for x, p in near if len(x)]) if near else np.array([0.0])
    if vals.size:
        pad = 0.1 * (vals.max() - vals.min() + 1e-12)
        axes[1].set_ylim(vals.min() - pad, vals.max() + pad)
    for ax in axes:
        ax.set_xlabel("x / D")
        ax.set_ylabel(r"p / $\rho$ (m$^2$/s$^2$)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    return common.save_figure(fig, out / "cylinder_p_midheight.png")


def plot_cd_history(out, results):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for case, r in results.items():
        h = r["res"]["forces_history"]
        if len(h.get("time", [])):
            st = STYLE.get(case, {})
            ax.plot(h["time"], h["Cd"], color=st.get("color"), ls=st.get("ls"), label=f"eisph {case}")
    return common.save_plot(fig, ax, out / "cylinder_cd_history.png", "t (s)", "Cd",
                            "Cylinder: drag coefficient during the run")


def plot_contours(out, case, res):
    snap, dx = res["snap"], res["dx"]
    t = np.linspace(0, 2 * np.pi, 200)
    circle = (CENTRE[0] + RADIUS * np.cos(t), CENTRE[1] + RADIUS * np.sin(t))
    return [common.contour_plot(out / f"{case}_{field}.png", snap, field, dx, solid, label, (11, 3.6),
                                f"Cylinder ({case}): {field} at t = {snap['time']:g} s", circle)
            for field, label in (("u", "u (m/s)"), ("p", r"p / $\rho$ (m$^2$/s$^2$)"))]


def main(argv=None):
    args, cases = common.parse_arguments(__doc__, CASES, argv)
    refs = load_references()

    runs, failed = common.collect_runs(args, cases, CASES, read_run)
    results = {case: dict(summary=summary, res=res, errors=errors(res, refs, summary))
               for case, (summary, res) in runs.items()}

    if not results:
        return common.no_results("cylinder")

    columns, rows = table(results, refs)
    title = "Cylinder in a channel (Re = 10 on 5 D): against the FV solution"
    notes = ["Cd = Fx / (0.5 rho U^2 D) on the cylinder at the end of the run (summary.json); Cd err relative "
             "to the FV Cd = 25.71; Cd_p, Cd_v: pressure and viscous parts.",
             "l2 u 1.5D: relative l2 of u(y) on x = 1.5 D at the FV points in the fluid. l2 p surf: relative l2 of "
             "the surface p at the FV angles (0..180 deg), ours from the top half (theta >= 0). asym b-t: l2 of "
             "p_bottom(theta) - p_top(theta) relative to p_top. p front: p at theta = 0 (FV 0.383).",
             f"dp/dx: least-squares slope of p along the mid-height y = 2.5 D in the last snapshot (fluid and "
             f"outlet particles), over {INTERIOR[0] / D:g}-{INTERIOR[1] / D:g} D and over the last "
             f"{OUTLET_CELLS} particle spacings before the outlet; a copy rule forces a zero gradient there.",
             "mass imb: (outflow - inflow) / inflow at the end of the run."]
    out = args.out
    written = common.report_table(out / "cylinder_errors", title, columns, rows, notes)
    written += [plot_u(out, refs, results), plot_surface(out, refs, results), plot_midheight(out, results),
                plot_cd_history(out, results)]
    for case, r in results.items():
        written += plot_contours(out, case, r["res"])
    return common.report_written(written, failed)


if __name__ == "__main__":
    sys.exit(main())
