#!/usr/bin/python3
"""Every shipped case on 1 and on N MPI ranks: the same answers (issue 12).

Runs each case file under cases/ (all Eulerian: the method the files set)
for the first K steps (time.max_steps, --steps, default 20) on one rank and
with `mpirun -np N` (--ranks, default 2; README "Several MPI ranks": the
serial solvers mapped onto distributed ones, direct -> mumps, momentum ->
petsc), and compares the last snapshots over every particle: the largest
difference of u and v relative to the case's U_ref, of p relative to
rho U_ref^2, and the step counts. Writes validation/results/mpi_cases.md
(--out for the runs, default validation/out/mpi).

Both runs solve the momentum equation to solver.momentum_tolerance = 1e-10
(--momentum-tolerance; "case" keeps the case's own), so that the comparison
measures the distribution and not where a loose Krylov stop falls: at the
steady mode's default 1e-3, Eigen's BiCGSTAB and PETSc's (the same
algorithm, whose iterates differ in the order of the reductions) can stop
one iteration apart, a difference of 1e-3 of the step's change, which the
duct cases' Anderson-accelerated pseudo-time steps then carry (1e-3 U after
20 steps; the same on one rank with PETSc's solvers, so not the
distribution). With that, the answers should agree to round-off: the case
files' direct pressure solver (Eigen's LU) becomes MUMPS. --bound (default
1e-8 of U and rho U^2) is what the script calls a pass, with equal step
counts; with --steps 0 (each run to the case's own stop) the counts may
differ, and both runs must stop the same way (steady, or at the end time).

  /usr/bin/python3 validation/mpi_cases.py [--ranks 2] [--steps 20] [--cases GLOB] [--momentum-tolerance case]
"""

import argparse
import os
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import numpy as np

import common

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--ranks", type=int, default=2)
parser.add_argument("--steps", type=int, default=20, help="time.max_steps (0: to the case's own stop)")
parser.add_argument("--stem", default="", help="results file name (default mpi_cases[_case_tolerance])")
parser.add_argument("--cases", default="**/*.toml", help="glob under cases/ (default every case file)")
parser.add_argument("--bound", type=float, default=1e-8)
parser.add_argument("--momentum-tolerance", default="1e-10", help='solver.momentum_tolerance of both runs, or "case"')
parser.add_argument("--eisph", default=str(common.REPO_ROOT / "build" / "eisph"))
parser.add_argument("--out", default=str(common.REPO_ROOT / "validation" / "out" / "mpi"))
parser.add_argument("--results", default=str(common.REPO_ROOT / "validation" / "results"))
args = parser.parse_args()

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")


def run(case, ranks, out):
    cmd = [args.eisph, "run", str(case), "--out", str(out), "--set", f"time.max_steps={args.steps}"]
    if args.momentum_tolerance != "case":
        cmd += ["--set", f"solver.momentum_tolerance={args.momentum_tolerance}"]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks)] + cmd
    start = time.monotonic()
    done = subprocess.run(cmd, env=ENV, capture_output=True, text=True)
    return done, time.monotonic() - start


rows, failed = [], 0
cases = sorted((common.REPO_ROOT / "cases").glob(args.cases))
for case in cases:
    name = str(case.relative_to(common.REPO_ROOT / "cases"))
    base = Path(args.out) / name.replace("/", "_").removesuffix(".toml")
    runs = {}
    for ranks in (1, args.ranks):
        out = base.with_name(base.name + f"_r{ranks}")
        done, wall = run(case, ranks, out)
        if done.returncode not in (0,):
            print(f"{name} on {ranks} rank(s): exit {done.returncode}\n{done.stderr[-1500:]}", file=sys.stderr)
        runs[ranks] = (out, done.returncode, wall)
    (o1, rc1, w1), (on, rcn, wn) = runs[1], runs[args.ranks]
    if rc1 != 0 or rcn != 0:
        rows.append([name, "-", "-", "-", "-", f"exit {rc1} / {rcn}", "FAIL"])
        failed += 1
        continue
    s1, sn = common.read_summary(o1), common.read_summary(on)
    a, b = common.read_last_snapshot(o1), common.read_last_snapshot(on)
    u_ref = s1["reference"]["velocity"]
    rho = tomllib.loads(case.read_text()).get("fluid", {}).get("rho", 1.0)
    du = max(np.abs(a["u"] - b["u"]).max(), np.abs(a["v"] - b["v"]).max()) / u_ref
    dp = np.abs(a["p"] - b["p"]).max() / (rho * u_ref ** 2)
    # K steps: both runs take exactly K. To the case's own stop (--steps 0):
    # both must stop for the same reason (steady, or the end time), after
    # however many steps each took (a loose Krylov stop changes the path).
    if args.steps > 0:
        same_stop = s1["steps"] == sn["steps"]
    else:
        same_stop = bool(s1.get("steady")) == bool(sn.get("steady"))
    ok = same_stop and du <= args.bound and dp <= args.bound and sn.get("mpi_ranks") == args.ranks
    failed += not ok
    rows.append([name, f"{s1['particles']['total']:,}", f"{s1['pressure_solver']['kind']} / {sn['pressure_solver']['kind']}",
                 f"{s1['steps']} / {sn['steps']}", f"{du:.1e}", f"{dp:.1e}", "pass" if ok else "FAIL"])
    print(" | ".join(rows[-1]), flush=True)

columns = ["case", "particles", "pressure solver (1 / N ranks)", "steps", "max abs(du), abs(dv) / U", "max abs(dp) / rho U^2",
           f"within {args.bound:g}"]
tolerance = "the case's" if args.momentum_tolerance == "case" else args.momentum_tolerance
steps = f"the first {args.steps} steps" if args.steps > 0 else "to their stop"
title = (f"The shipped cases ({args.cases}), {steps} on 1 and {args.ranks} MPI ranks, momentum tolerance "
         f"{tolerance} (validation/mpi_cases.py {' '.join(sys.argv[1:])})")
stem = args.stem or ("mpi_cases" if args.momentum_tolerance != "case" else "mpi_cases_case_tolerance")
notes = ["The last snapshot of each run, over every particle; the case files as shipped."]
common.report_table(Path(args.results) / stem, title, columns, rows, notes)
sys.exit(1 if failed else 0)
