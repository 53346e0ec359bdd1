#!/usr/bin/python3
"""Start-up Couette flow validation (cases.md, case 2; the paper's Fig. 12).

Reads the run of cases/couette.toml in <out>/couette/ (running `eisph` first
with --run or --rerun) and compares u(y) across the gap (profile line "gap",
x = 0.3) at t = 0.1, 0.5, 1.0 and 3.0 s with the exact series solution

    u(y,t) = U0 y/d + sum_{n>=1} 2 U0/(n pi) (-1)^n sin(n pi y/d) exp(-nu n^2 pi^2 t/d^2)

(200 terms) at the profile's points: max |u - u_exact| / U0 and the relative
l2 norm at each time.  Prints the table, writes it to
<out>/couette_errors.{csv,md} and draws <out>/couette_u.png.

Run with Debian's interpreter:  /usr/bin/python3 validation/couette.py [--run]
"""

import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

# case -> (case file under cases/, the case's own --set overrides)
CASES = {"couette": ("couette.toml", ())}
TIMES = (0.1, 0.5, 1.0, 3.0)
U0, GAP, NU = 0.001, 0.1, 1.0e-3  # the case's plate speed, gap and viscosity
TERMS = 200


def exact(y, t, terms=TERMS):
    """The start-up Couette series of cases.md at heights y, time t."""
    y = np.asarray(y, float)
    n = np.arange(1, terms + 1)[:, None]
    series = 2 * U0 / (n * np.pi) * (-1.0) ** n * np.sin(n * np.pi * y / GAP) * np.exp(-NU * n ** 2 * np.pi ** 2 * t / GAP ** 2)
    return U0 * y / GAP + series.sum(axis=0)


def profile_name(t):
    """The solver's name of the profile at time t: gap_t{t:g} (C++ {:g})."""
    return f"gap_t{t:g}"


def read_run(run_dir):
    """{t: (y, u)} of the gap profiles found (in-fluid points), warning about missing times."""
    profiles = {}
    for t in TIMES:
        try:
            prof = common.read_profile(run_dir, profile_name(t), "y", fluid_only=True)
        except OSError:
            print(f"warning: {run_dir}/profiles/{profile_name(t)}.csv missing", file=sys.stderr)
            continue
        profiles[t] = (prof["y"], prof["u"])
    if not profiles:
        raise ValueError("no gap_t*.csv profile")
    return profiles


def errors(profiles):
    """{t: (max |u - u_exact| / U0, relative l2)} at the profile's points."""
    out = {}
    for t, (y, u) in profiles.items():
        ue = exact(y, t)
        out[t] = (float(np.max(np.abs(u - ue)) / U0), float(np.sqrt(np.sum((u - ue) ** 2) / np.sum(ue ** 2))))
    return out


def table(summary, errs):
    columns = ["t (s)", "max|u-u_exact|/U0", "l2 rel", "points", "particles", "steps", "wall s"]
    rows = []
    for t in TIMES:
        if t not in errs:
            rows.append([format(t, "g"), "-", "-", "-", "-", "-", "-"])
            continue
        e = errs[t]
        rows.append([format(t, "g"), common.fmt(e[0], ".2e"), common.fmt(e[1], ".2e"), str(errs["_n"][t]),
                     common.fmt(summary.get("particles", {}).get("total")), common.fmt(summary.get("steps")),
                     common.fmt(summary.get("wall_seconds"), ".1f")])
    return columns, rows


def plot(out, profiles):
    """u/U0 against y/d: exact (lines) and eisph (markers) at each time, like Fig. 12."""
    fig, ax = plt.subplots(figsize=(6, 5))
    yy = np.linspace(0, GAP, 401)
    colours = dict(zip(TIMES, ("tab:blue", "tab:green", "tab:orange", "tab:red")))
    markers = dict(zip(TIMES, ("o", "s", "^", "D")))
    for t in TIMES:
        ax.plot(exact(yy, t) / U0, yy / GAP, color=colours[t], lw=1.2, label=f"exact, t = {t:g} s")
        if t in profiles:
            y, u = profiles[t]
            step = max(1, len(y) // 25)  # about 25 markers per curve
            ax.plot(u[::step] / U0, y[::step] / GAP, markers[t], mfc="none", mec=colours[t], ms=5,
                    label=f"eisph, t = {t:g} s")
    return common.save_plot(fig, ax, out / "couette_u.png", r"$u / U_0$", r"$y / d$",
                            "Start-up Couette flow: u across the gap (x = 0.3)")


def main(argv=None):
    args, cases = common.parse_arguments(__doc__, CASES, argv)

    runs, failed = common.collect_runs(args, cases, CASES, read_run)
    if not runs:
        return common.no_results("Couette")
    out = args.out
    written = []
    for case, (summary, profiles) in runs.items():
        errs = errors(profiles)
        errs["_n"] = {t: len(y) for t, (y, _) in profiles.items()}
        columns, rows = table(summary, errs)
        title = "Start-up Couette flow: u(y) on x = 0.3 against the exact series"
        notes = [f"Exact solution: the series of cases.md summed over {TERMS} terms, at the profile's points "
                 "(walls included). l2 rel = sqrt(sum (u - u_exact)^2 / sum u_exact^2).",
                 f"Run: status {summary.get('status')}, dt = {summary.get('dt')} s, "
                 f"{summary.get('seconds_per_step', float('nan')) * 1e3:.3g} ms/step."]
        written += common.report_table(out / "couette_errors", title, columns, rows, notes)
        written.append(plot(out, profiles))
    return common.report_written(written, failed)


if __name__ == "__main__":
    sys.exit(main())
