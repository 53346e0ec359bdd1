#!/usr/bin/python3
"""The steady mode against time marching on every steady shipped case.

Each case runs twice, from the same case file: `time.mode = "steady"` (the
shipped default: pseudo-time steps with Anderson acceleration) and
`time.mode = "transient"` at CFL 1 (BDF2 time marching), both to the same
residual (--tolerance, default 1e-7: at the case files' 1e-5 a marching run
still sits a few 1e-4 from its limit on the slow cases, so the comparison of
the two limits needs a tighter stop). The line profiles every case writes
(cavity centrelines, duct sections, the cylinder's x = 1.5 D line, the step's
lines) are compared: for u, v and p, the relative l2 norm of cases.md,
sqrt(sum (a - b)^2 / sum b^2) with b the marching run, and the largest
difference relative to max |b|. The issue's target: equal to 1e-4.

Prints the table (steps, wall seconds and the speed-up of the steady mode
too), writes it to <out>/steady_vs_marching.{csv,md}.

Run with Debian's interpreter:  /usr/bin/python3 validation/steady_vs_marching.py [--run]
"""

import sys
from pathlib import Path

import numpy as np

import common

# case -> case file under cases/
CASE_FILES = {
    "re100_n60": "cavity/re100_n60.toml",
    "re400_n60": "cavity/re400_n60.toml",
    "re1000_n60": "cavity/re1000_n60.toml",
    "re100_n110": "cavity/re100_n110.toml",
    "re400_n110": "cavity/re400_n110.toml",
    "re1000_n110": "cavity/re1000_n110.toml",
    "re1000_nonuniform_coarse": "cavity/re1000_nonuniform_coarse.toml",
    "re1000_nonuniform_fine": "cavity/re1000_nonuniform_fine.toml",
    "duct_uniform": "duct/uniform.toml",
    "duct_nonuniform": "duct/nonuniform.toml",
    "cylinder_uniform": "cylinder/uniform.toml",
    "cylinder_nonuniform": "cylinder/nonuniform.toml",
    "backward_facing_step": "step/backward_facing_step.toml",
}
MODES = {
    "steady": ("time.mode=steady",),
    # CFL 1 (the case files give the steady mode's 6), and an end time far
    # enough for the slowest case to become steady.
    "marching": ("time.mode=transient", "time.cfl=1", "time.end=2000", "time.max_steps=0"),
}


def main(argv=None):
    args_list = list(sys.argv[1:] if argv is None else argv)
    tolerance = 1e-7
    if "--tolerance" in args_list:
        i = args_list.index("--tolerance")
        tolerance = float(args_list[i + 1])
        del args_list[i:i + 2]
    args, cases = common.parse_arguments(__doc__, CASE_FILES, args_list)
    table = {}
    for case in cases:
        for mode, sets in MODES.items():
            name = f"{case}_{mode}"
            table[name] = (CASE_FILES[case], tuple(sets) + (f"time.steady_tolerance={tolerance:g}",
                                                           "output.snapshot_interval=1e9"))
    names = list(table)
    runs, failed = common.collect_runs(args, names, table, lambda run_dir: run_dir)
    rows = []
    for case in cases:
        steady, marching = runs.get(f"{case}_steady"), runs.get(f"{case}_marching")
        if steady is None or marching is None:
            continue
        (s_sum, s_dir), (m_sum, m_dir) = steady, marching
        l2 = {"u": 0.0, "v": 0.0, "p": 0.0}
        worst = {"u": 0.0, "v": 0.0, "p": 0.0}
        for csv in sorted((Path(m_dir) / "profiles").glob("*.csv")):
            line = csv.stem
            if "_surface" in line:
                continue
            a = common.read_csv(Path(s_dir) / "profiles" / csv.name)
            b = common.read_csv(csv)
            keep = np.isfinite(b["u"]) & np.isfinite(a["u"])
            for q in ("u", "v", "p"):
                x, y = a[q][keep], b[q][keep]
                if np.sum(y ** 2) > 0:
                    l2[q] = max(l2[q], float(np.sqrt(np.sum((x - y) ** 2) / np.sum(y ** 2))))
                scale = np.max(np.abs(y)) if q == "p" else np.max(np.hypot(b["u"][keep], b["v"][keep]))
                if scale > 0:
                    worst[q] = max(worst[q], float(np.max(np.abs(x - y)) / scale))
        rows.append([case, s_sum["particles"]["total"],
                     s_sum["status"], s_sum["steps"], s_sum["wall_seconds"],
                     m_sum["status"], m_sum["steps"], m_sum["wall_seconds"],
                     m_sum["wall_seconds"] / max(s_sum["wall_seconds"], 1e-9),
                     l2["u"], l2["v"], l2["p"], worst["u"], worst["v"], worst["p"]])
    if not rows:
        return common.no_results("steady_vs_marching")
    columns = ["case", "particles", "steady", "steps", "wall s", "marching", "steps", "wall s", "speed-up",
               "l2 u", "l2 v", "l2 p", "max u", "max v", "max p"]
    fmt_rows = [[r[0], f"{r[1]:,}", r[2], f"{r[3]:,}", f"{r[4]:.1f}", r[5], f"{r[6]:,}", f"{r[7]:.1f}",
                 f"{r[8]:.1f}"] + [f"{x:.1e}" for x in r[9:]] for r in rows]
    notes = [f"Both runs to a residual of {tolerance:g} (steady mode: the steady equations' residual; marching: "
             "max|du| L/(dt U^2)), from the same case file; marching at time.cfl = 1 (BDF2).",
             "l2: the relative l2 norm of cases.md between the two runs' line profiles (the largest over a case's "
             "lines); max: the largest difference over max |u| (u, v) or max |p| of the marching run.",
             "Wall seconds on a shared 2-core machine: see the note for the load."]
    common.report_table(Path(args.out) / "steady_vs_marching", "Steady mode against time marching", columns,
                        fmt_rows, notes)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
