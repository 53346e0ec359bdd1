#!/usr/bin/python3
"""Grid study of the lid-driven cavity at Re = 100 and 1000 (issue 11).

Runs cases/cavity/re{100,1000}_n60.toml at N = 30, 60, 110 and 220 (with
--set cavity.n=N, everything else as shipped: the steady mode and the
default scheme), and reports

    the relative l2 errors of u(0.5, y), v(x, 0.5) and p(x, 0.5) - p(0.5, 0.5)
    against the 256 x 256 FV solution, with the observed order between
    successive N (log(e1/e2) / log(N2/N1));

    three scalars of the profiles, u_min on the vertical centreline, v_max
    and v_min on the horizontal one, and p(0.1, 0.5) - p(0.5, 0.5): their
    values at each N, the apparent order from the three finest grids (the
    non-uniform refinement ratios solved for exactly), the Richardson
    extrapolation from the two finest with that order, and the FV value.

Writes <out>/grid_study.{md,csv}, <out>/grid_study_scalars.{md,csv} and <out>/grid_study.png (the l2 errors
against N on log axes).

    /usr/bin/python3 validation/grid_study.py --run [--cases re1000_n220,...] [--set K=V]
"""

import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import cavity  # noqa: E402
import common  # noqa: E402

REYNOLDS = (100, 1000)
RESOLUTIONS = (30, 60, 110, 220)
CASES = {f"re{re}_n{n}": (re, n) for re in REYNOLDS for n in RESOLUTIONS}
P_STATION = 0.1  # x of the pressure scalar on y = 0.5


def scalars(profiles):
    """u_min, v_max, v_min, p(P_STATION) - p(0.5) of one run's (or the FV) profiles."""
    (yu, u), (xv, v), (xp, p) = profiles["u"], profiles["v"], profiles["p"]
    return {"u_min": float(np.min(u)), "v_max": float(np.max(v)), "v_min": float(np.min(v)),
            "p_0.1": float(np.interp(P_STATION, xp, p) - np.interp(0.5, xp, p))}


def apparent_order(n, f):
    """Order q from three grids n1 < n2 < n3 (spacings h = 1/n) and values f1, f2, f3.

    Solves (f2 - f1)/(f3 - f2) = (h1^q - h2^q)/(h2^q - h3^q) for q in (0.2, 6)
    by bisection; None when the differences change sign (no monotone convergence).
    """
    h = 1.0 / np.asarray(n, float)
    d21, d32 = f[1] - f[0], f[2] - f[1]
    if d21 == 0 or d32 == 0 or np.sign(d21) != np.sign(d32):
        return None
    target = d21 / d32

    def g(q):
        return (h[0] ** q - h[1] ** q) / (h[1] ** q - h[2] ** q) - target

    lo, hi = 0.2, 6.0
    if g(lo) * g(hi) > 0:
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def richardson(n2, n3, f2, f3, q):
    """The extrapolated value from the two finest grids with order q."""
    r = n3 / n2
    return f3 + (f3 - f2) / (r ** q - 1)


def main(argv=None):
    args, cases = common.parse_arguments(__doc__, CASES, argv)
    refs = cavity.load_references()
    case_files = {case: (f"cavity/re{re}_n60.toml", (f"cavity.n={n}",)) for case, (re, n) in CASES.items()}
    runs, failed = common.collect_runs(args, cases, case_files, cavity.read_run)
    if not runs:
        return common.no_results("grid study")

    columns = ["Re", "N", "particles", "steps", "steady", "wall s", "l2 u FV", "order", "l2 v FV", "order", "l2 p FV",
               "order"]
    rows, scalar_rows, errors_of = [], [], {}
    for re in REYNOLDS:
        # Only runs that reached the steady state enter the orders and extrapolations.
        ns = [n for n in RESOLUTIONS if f"re{re}_n{n}" in runs]
        unsteady = [n for n in ns if not runs[f"re{re}_n{n}"][0].get("steady")]
        prev = None
        for n in ns:
            summary, profiles = runs[f"re{re}_n{n}"]
            e = cavity.errors(profiles, refs[re])
            errors_of[(re, n)] = e
            orders = []
            for q in ("fv_u", "fv_v", "fv_p"):
                orders.append(common.fmt(np.log(errors_of[(re, prev)][q] / e[q]) / np.log(n / prev), ".2f")
                              if prev and prev not in unsteady and n not in unsteady else "-")
            rows.append([str(re), str(n), common.fmt(summary.get("particles", {}).get("total")),
                         common.fmt(summary.get("steps")), common.fmt(summary.get("steady")),
                         common.fmt(summary.get("wall_seconds"), ".1f"),
                         common.fmt(e["fv_u"], ".4f"), orders[0], common.fmt(e["fv_v"], ".4f"), orders[1],
                         common.fmt(e["fv_p"], ".4f"), orders[2]])
            prev = n
        fv = scalars({"u": refs[re]["fv_u"], "v": refs[re]["fv_v"], "p": refs[re]["fv_p"]})
        values = {n: scalars(runs[f"re{re}_n{n}"][1]) for n in ns}
        ns = [n for n in ns if n not in unsteady]
        for name in ("u_min", "v_max", "v_min", "p_0.1"):
            f = [values[n][name] for n in ns]
            q = apparent_order(ns[-3:], f[-3:]) if len(ns) >= 3 else None
            extrapolated = richardson(ns[-2], ns[-1], f[-2], f[-1], q) if q else None
            if not f:
                continue
            scalar_rows.append([str(re), name] + [f"{values[n][name]:.5f}" if n in ns else "-" for n in RESOLUTIONS] +
                               [common.fmt(q, ".2f"), common.fmt(extrapolated, ".5f"), f"{fv[name]:.5f}",
                                common.fmt(abs(f[-1] - fv[name]) / abs(fv[name]) if fv[name] else None, ".2e")])
    scalar_columns = ["Re", "quantity"] + [f"N = {n}" for n in RESOLUTIONS] + [
        "apparent order", "Richardson", "FV 256", "|finest - FV| / |FV|"]

    out = args.out
    written = common.report_table(
        out / "grid_study", "Cavity grid study: l2 against the FV solution", columns, rows,
        ["order: log(e1/e2)/log(N2/N1) between successive N. Steady mode, the shipped scheme; "
         "scalars in grid_study_scalars.md."])
    written += common.report_table(
        out / "grid_study_scalars", "Cavity grid study: scalars, apparent order and Richardson extrapolation",
        scalar_columns, scalar_rows,
        ["apparent order: from the three finest grids (the refinement ratios solved for exactly); Richardson: "
         "from the two finest with that order; FV 256: the reference solution's value (itself a grid solution)."])
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for re, style in zip(REYNOLDS, ("-", "--")):
        ns = [n for n in RESOLUTIONS if (re, n) in errors_of]
        for q, color in (("fv_u", "tab:blue"), ("fv_v", "tab:red"), ("fv_p", "tab:green")):
            ax.loglog(ns, [errors_of[(re, n)][q] for n in ns], style, color=color, marker="o",
                      label=f"Re = {re}, {q[-1]}")
    ns = np.array(RESOLUTIONS, float)
    ax.loglog(ns, 0.5 * (ns / ns[0]) ** -2, ":", color="0.5", label="order 2")
    written.append(common.save_plot(fig, ax, out / "grid_study.png", "N", "relative l2 against FV",
                                    "Cavity grid study (steady mode, default scheme)"))
    return common.report_written(written, failed)


if __name__ == "__main__":
    sys.exit(main())
