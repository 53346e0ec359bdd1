#!/usr/bin/python3
"""Order in time of the transient semi-implicit step: a dt-refinement study.

Two flows with exact time-dependent solutions, each run at five fixed steps
(time.dt_max; the steps land on the profile times):

    couette             start-up Couette flow, cases/couette.toml (cases.md
                        section 2), u(y) across the gap at t = 0.1, 0.5, 1, 3 s
    poiseuille_startup  plane Poiseuille flow started by a body force,
                        cases/poiseuille_startup.toml, at t = 0.5, 1, 2, 5 s

with time.scheme = "bdf2" (the default) and, for comparison, "euler". For
every time it reports the largest error against the exact series and the
observed order from successive differences between the runs,
p = log2(|u_dt - u_dt/2| / |u_dt/2 - u_dt/4|) (the particles are the same, so
the spatial error cancels and p is the order in time), next to the order of
the error against the exact solution (which flattens once the spatial error
dominates). Writes <out>/time_order.{csv,md} and <out>/time_order.png.

Run with Debian's interpreter:  /usr/bin/python3 validation/time_order.py [--run]
"""

import math
import sys
from pathlib import Path

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

FLOWS = {
    # name: (case file, profile times, reference velocity, dt values)
    "couette": ("couette.toml", ("0.1", "0.5", "1", "3"), 1e-3, (0.02, 0.01, 0.005, 0.0025, 0.00125)),
    "poiseuille_startup": ("poiseuille_startup.toml", ("0.5", "1", "2", "5"), 1.25e-3, (0.1, 0.05, 0.025, 0.0125, 0.00625)),
}
SCHEMES = ("bdf2", "euler")


def couette_exact(y, t, U0=1e-3, d=0.1, nu=1e-3):
    u = U0 * y / d
    for n in range(1, 400):
        u = u + 2 * U0 / (n * math.pi) * (-1) ** n * np.sin(n * math.pi * y / d) * np.exp(-nu * (n * math.pi / d) ** 2 * t)
    return u


def poiseuille_exact(y, t, F=1e-3, d=0.1, nu=1e-3):
    u = F * y * (d - y) / (2 * nu)
    for n in range(1, 400, 2):
        u = u - 4 * F * d * d / (nu * (n * math.pi) ** 3) * np.sin(n * math.pi * y / d) * np.exp(-nu * (n * math.pi / d) ** 2 * t)
    return u


EXACT = {"couette": couette_exact, "poiseuille_startup": poiseuille_exact}


def case_table():
    table = {}
    for flow, (file, _, _, dts) in FLOWS.items():
        for scheme in SCHEMES:
            for dt in dts:
                # viscous_number large: dt_max sets the step; tight momentum solves.
                table[f"{flow}_{scheme}_dt{dt:g}"] = (file, (f"time.scheme={scheme}", f"time.dt_max={dt:g}",
                                                             "time.viscous_number=1000",
                                                             "solver.momentum_tolerance=1e-10",
                                                             "output.snapshot_interval=1000"))
    return table


def main(argv=None):
    table = case_table()
    args, cases = common.parse_arguments(__doc__, table, argv)
    runs, failed = common.collect_runs(args, cases, table, lambda run_dir: run_dir)
    rows = []
    fig, axes = plt.subplots(1, len(FLOWS), figsize=(11, 4.2))
    for ax, (flow, (_, times, u_ref, dts)) in zip(np.atleast_1d(axes), FLOWS.items()):
        for scheme in SCHEMES:
            names = [f"{flow}_{scheme}_dt{dt:g}" for dt in dts]
            if not all(n in runs for n in names):
                continue
            for t in times:
                profiles = [common.read_profile(runs[n][1], f"gap_t{t}", "y") for n in names]
                y = profiles[0]["y"]
                exact = EXACT[flow](y, float(t))
                errors = [float(np.max(np.abs(p["u"] - exact))) / u_ref for p in profiles]
                diffs = [float(np.max(np.abs(profiles[k]["u"] - profiles[k + 1]["u"]))) / u_ref
                         for k in range(len(profiles) - 1)]
                orders = [math.log2(diffs[k] / diffs[k + 1]) if diffs[k + 1] > 0 else float("nan")
                          for k in range(len(diffs) - 1)]
                exact_orders = [math.log2(errors[k] / errors[k + 1]) for k in range(len(errors) - 1)]
                rows.append([flow, scheme, t] + [f"{e:.2e}" for e in errors] +
                            [" ".join(f"{o:.2f}" for o in orders), " ".join(f"{o:.2f}" for o in exact_orders)])
                if t == times[1]:
                    ax.loglog(dts[:-1], diffs, "o-" if scheme == "bdf2" else "s--",
                              label=f"{scheme}: |u_dt - u_dt/2| at t = {t} s")
        dt = np.array(dts)
        ax.loglog(dt, 0.5 * (dt / dt[0]) ** 2 * ax.get_ylim()[1], "k:", lw=0.8, label="slope 2")
        ax.set_xlabel("dt (s)")
        ax.set_ylabel("max difference / U_ref")
        ax.set_title(flow)
        ax.legend(fontsize=7)
    if not rows:
        return common.no_results("time-order")
    common.save_figure(fig, Path(args.out) / "time_order.png")
    dt_names = {flow: ", ".join(f"{d:g}" for d in dts) for flow, (_, _, _, dts) in FLOWS.items()}
    columns = ["flow", "scheme", "t (s)"] + [f"error dt{k + 1}" for k in range(5)] + \
              ["order (self)", "order (exact)"]
    notes = [f"dt (s): couette {dt_names['couette']}; poiseuille_startup {dt_names['poiseuille_startup']}.",
             "error dtk: max |u - u_exact| / U_ref at the k-th dt. order (self): log2 of the ratio of successive "
             "differences between runs (dt, dt/2, dt/4, ...), the order in time; order (exact): log2 of the ratio "
             "of successive errors against the exact series, which flattens where the spatial error takes over.",
             "The particles are those of the case files (30 across the gap)."]
    common.report_table(Path(args.out) / "time_order", "Order in time of the semi-implicit step", columns, rows, notes)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
