#!/usr/bin/python3
"""Vortex shedding behind the channel cylinder at Re_D = 100: convergence with dt and dx.

Runs cases/cylinder/shedding_re100.toml (cases.md section 4's channel, nu = 2e-4,
transient BDF2 with the CFL step, a spin pulse of the cylinder as the start-up
perturbation) with

    time.cfl = 2, 1, 0.5          at dx = 0.01       (convergence with dt)
    dx = 0.01, 0.005, 0.0025      at time.cfl = 1    (convergence with resolution)

and two checks at dx = 0.01: CFL 2 with backward Euler (time.scheme = "euler"), and
the channel twice as long (geometry.x_max = 2, the outlet 18.5 D behind the cylinder
instead of 8.5 D). It tabulates, from each run's summary.json "shedding" entry (the periodic-signal
analysis of the settled part of the Cl history, src/analysis/periodic_signal.hpp):
the Strouhal number St = f D / U, Cd mean and amplitude, Cl amplitude and rms, the
periods analysed, steps and CPU seconds per shedding period, particle counts. Each
run goes through /usr/bin/time (CPU = user + sys) under `nice -n 5`, waiting while
/tmp/eisph_quiet exists; the load average (uptime) is recorded with the cost. A
finer run's CPU time is first estimated from the next coarser run at the same CFL
(x 8 per halving of dx: 4 times the particles, twice the steps; times the ratio of
end times) and the run skipped with a message when that is over the budget
(environment EISPH_SHEDDING_BUDGET, CPU seconds, default 2400).

Writes <out>/shedding.{csv,md} and <out>/shedding_history.png (Cl(t) and Cd(t) of the
finest run, the analysed window shaded), and copies them to validation/results/.

Run with Debian's interpreter:  /usr/bin/python3 validation/shedding.py --run
"""

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

CASE_FILE = "cylinder/shedding_re100.toml"
BODY = "cylinder"
D, U = 0.1, 0.2
# case -> (dx, cfl); END: time.end where it differs from the case file's 60 s (the finest
# run stops at 40 s: at dx = 0.01 and 0.005 the window of settled periods starts near 16 s)
CASES = {"shed_dx0p01_cfl2": (0.01, 2.0),
         "shed_dx0p01_cfl1": (0.01, 1.0),
         "shed_dx0p01_cfl0p5": (0.01, 0.5),
         "shed_dx0p005_cfl1": (0.005, 1.0),
         "shed_dx0p0025_cfl1": (0.0025, 1.0),
         # checks: CFL 2 with backward Euler (is the CFL-2 oscillation BDF2's?), and the outlet
         # 18.5 D instead of 8.5 D behind the cylinder (does the short channel's outlet matter?)
         "shed_dx0p01_cfl2_euler": (0.01, 2.0),
         "shed_dx0p01_cfl1_long": (0.01, 1.0)}
EXTRA = {"shed_dx0p01_cfl2_euler": ["time.scheme=euler"],
         "shed_dx0p01_cfl1_long": ["geometry.x_max=2.0"]}
CONVERGENCE = [c for c in CASES if c not in EXTRA]
END = {"shed_dx0p0025_cfl1": 40.0}
CASE_END = 60.0
QUIET = Path("/tmp/eisph_quiet")


def load():
    return os.getloadavg()[0]


def wait_quiet():
    while QUIET.exists():
        time.sleep(30)


def run_timed(args, case, dx, cfl):
    """Runs eisph for `case` under nice and /usr/bin/time; writes <run>/cost.json. Returns True on success."""
    run_dir = Path(args.out) / case
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / "summary.json").unlink(missing_ok=True)
    sets = [f"geometry.dx={dx}", f"time.cfl={cfl}"] + ([f"time.end={END[case]}"] if case in END else []) + EXTRA.get(case, []) + list(args.set)
    cmd = ["nice", "-n", "5", "/usr/bin/time", "-f", "%U %S", "-o", str(run_dir / "time.txt"),
           str(args.eisph), "run", str(common.REPO_ROOT / "cases" / CASE_FILE), "--out", str(run_dir)]
    for kv in sets:
        cmd += ["--set", kv]
    wait_quiet()
    log_path = Path(args.out) / "logs" / f"{case}.log"
    log_path.parent.mkdir(parents=True, exist_ok=True)
    load_before = load()
    print("$ " + " ".join(cmd), flush=True)
    with open(log_path, "wb") as log:
        rc = subprocess.call(cmd, stdout=log)
    load_after = load()
    user, sys_ = (float(x) for x in (run_dir / "time.txt").read_text().split()[-2:])
    cost = {"cpu_seconds": user + sys_, "user": user, "sys": sys_, "load_before": load_before,
            "load_after": load_after, "command": " ".join(cmd), "status": rc}
    (run_dir / "cost.json").write_text(json.dumps(cost, indent=1))
    print(open(log_path).read().strip().splitlines()[-1] if log_path.stat().st_size else "", flush=True)
    if rc != 0:
        print(f"error: {case} exited with status {rc} (log: {log_path})", file=sys.stderr)
    return rc == 0


def estimate_cpu(args, case, dx, cfl):
    """CPU seconds of `case` from the coarser run at the same CFL: CPU per particle-step x particles x steps."""
    coarser = [(c, d) for c, (d, f) in CASES.items()
               if c not in EXTRA and f == cfl and d > dx and (Path(args.out) / c / "cost.json").is_file()]
    if not coarser:
        return None
    c, d = min(coarser, key=lambda x: x[1])
    s = common.read_summary(Path(args.out) / c)
    cost = json.loads((Path(args.out) / c / "cost.json").read_text())
    ratio = d / dx
    # particles ~ 1/dx^2, steps ~ 1/dx at a fixed CFL, and steps ~ the end time
    return cost["cpu_seconds"] * ratio ** 3 * END.get(case, CASE_END) / s["simulated_time"]


def spectral_strouhal(run_dir, t_from):
    """St of the highest peak of the Cl spectrum over t >= t_from (a cross-check of the crossing analysis).

    Cl resampled on 4096 uniform points, Hann window, zero-padded 16 times, the
    peak refined by a parabola through the log magnitudes around it.
    """
    f = common.read_forces(run_dir, BODY)
    t, cl = f["time"], f["Cl"]
    if t[-1] - t_from < 5:
        return None
    tu = np.linspace(t_from, t[-1], 4096)
    y = np.interp(tu, t, cl)
    y -= y.mean()
    n = 16 * len(tu)
    mag = np.abs(np.fft.rfft(y * np.hanning(len(y)), n))
    i = int(np.argmax(mag[1:])) + 1
    a, b, c = np.log(mag[i - 1:i + 2])
    peak = i + 0.5 * (a - c) / (a - 2 * b + c)
    return peak / (n * (tu[1] - tu[0])) * D / U


def high_frequency(run_dir, t_from):
    """rms of the second difference of Cd over t >= t_from, /4: ~ the amplitude of a step-to-step oscillation."""
    f = common.read_forces(run_dir, BODY)
    cd = f["Cd"][f["time"] >= t_from]
    return float(np.std(cd[2:] - 2 * cd[1:-1] + cd[:-2]) / 4)


def row_of(case, run_dir):
    s = common.read_summary(run_dir)
    cost = json.loads((run_dir / "cost.json").read_text()) if (run_dir / "cost.json").is_file() else {}
    shed = s.get("shedding", {}).get(BODY, {})
    dx, cfl = CASES[case]
    p = s["particles"]
    cpu = cost.get("cpu_seconds")
    steps = s["steps"]
    periodic = shed.get("periodic", False)
    spp = shed.get("steps_per_period") if periodic else None
    # CPU per period: the stepping's CPU (total less the set-up, which is serial) per step, times steps per period.
    cpu_pp = (cpu - s["setup_seconds"]) / steps * spp if (cpu is not None and spp) else None
    g = lambda k: shed.get(k) if periodic else None
    return {"case": case, "variant": " ".join(EXTRA.get(case, [])) or "-", "dx": dx, "cfl": cfl, "particles": p["total"], "fluid": p["fluid"], "steps": steps,
            "t_end": s["simulated_time"], "periodic": periodic, "St": g("strouhal"), "cd_mean": g("cd_mean"),
            "cd_amp": g("cd_amplitude"), "cl_amp": g("cl_amplitude"), "cl_rms": g("cl_rms"), "periods": g("periods"),
            "t_begin": g("t_begin"), "steps_pp": spp, "cpu": cpu, "cpu_pp": cpu_pp,
            "load": None if not cost else 0.5 * (cost["load_before"] + cost["load_after"]),
            "message": shed.get("message", "no shedding entry in summary.json"), "status": s.get("status"),
            "St_spectrum": spectral_strouhal(run_dir, 0.3 * s["simulated_time"]),
            "cd_step_noise": high_frequency(run_dir, 0.3 * s["simulated_time"])}


def plot(run_dir, case, row, out):
    f = common.read_forces(run_dir, BODY)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    a1.plot(f["time"], f["Cl"], color="tab:blue", lw=0.8)
    a2.plot(f["time"], f["Cd"], color="tab:red", lw=0.8)
    if row["periodic"]:
        s = common.read_summary(run_dir)["shedding"][BODY]
        for ax in (a1, a2):
            ax.axvspan(s["t_begin"], s["t_end"], color="0.9", zorder=0, label="analysed window")
        a2.set_ylim(max(0, row["cd_mean"] - 6 * row["cd_amp"]), row["cd_mean"] + 6 * row["cd_amp"])
    a1.set_ylabel("Cl")
    a2.set_ylabel("Cd")
    a2.set_xlabel("t (s)")
    for ax in (a1, a2):
        ax.grid(alpha=0.3)
    a1.legend(fontsize=8, loc="upper right")
    a1.set_title(f"Cylinder, Re_D = 100: {case} (dx = {row['dx']}, CFL {row['cfl']:g})"
                 + (f", St = {row['St']:.4f}" if row["periodic"] else ""))
    return common.save_figure(fig, out / "shedding_history.png")


def main():
    args, cases = common.parse_arguments(__doc__, CASES)
    parser_budget = float(os.environ.get("EISPH_SHEDDING_BUDGET", "2400"))
    failed, rows, written = False, [], []
    skipped = []
    for case in cases:
        dx, cfl = CASES[case]
        run_dir = Path(args.out) / case
        have = (run_dir / "summary.json").is_file()
        if args.rerun or (args.run and not have):
            estimate = estimate_cpu(args, case, dx, cfl)
            if estimate is not None and estimate > parser_budget:
                msg = (f"{case}: skipped, estimated {estimate:.0f} CPU s (from the coarser run, x 8 per halving of dx) "
                       f"is over the budget of {parser_budget:.0f} s (EISPH_SHEDDING_BUDGET)")
                print(msg, file=sys.stderr)
                skipped.append(msg)
                continue
            if estimate is not None:
                print(f"{case}: estimated {estimate:.0f} CPU s", flush=True)
            if not run_timed(args, case, dx, cfl):
                failed = True
                continue
        elif not have:
            print(f"skip {case}: no {run_dir}/summary.json; produce it with --run", file=sys.stderr)
            continue
        rows.append(row_of(case, run_dir))
    if not rows:
        return common.no_results("shedding")
    F = common.fmt
    columns = ["case", "variant", "dx (m)", "CFL", "particles (fluid)", "St", "St (spectrum)", "Cd mean", "Cd amplitude", "Cl amplitude",
               "Cl rms", "periods (from t)", "Cd step noise", "steps / period", "CPU s / period", "CPU s total", "load", "t_end (s)"]
    table = [[r["case"], r["variant"], F(r["dx"], "g"), F(r["cfl"], "g"), f"{r['particles']} ({r['fluid']})", F(r["St"], ".4f"),
              F(r["St_spectrum"], ".4f"), F(r["cd_mean"], ".4f"), F(r["cd_amp"], ".4f"), F(r["cl_amp"], ".4f"), F(r["cl_rms"], ".4f"),
              "-" if not r["periodic"] else f"{r['periods']} ({r['t_begin']:.1f} s)", F(r["cd_step_noise"], ".1e"),
              F(r["steps_pp"], ".1f"),
              F(r["cpu_pp"], ".2f"), F(r["cpu"], ".0f"), F(r["load"], ".2f"), F(r["t_end"], "g")] for r in rows]
    notes = ["St = f D / U from the upward zero crossings of Cl - mean (interpolated between samples) over the "
             "settled window: the trailing whole periods whose length and amplitude agree with the last one's "
             "within 2 %; Cd mean over that window, amplitudes half peak-to-peak per period, averaged.",
             "St (spectrum): the peak of the Cl spectrum over the last 70 % of the run (Hann window, zero-padded, "
             "the peak interpolated), a cross-check. Cd step noise: rms of the second difference of Cd over the same "
             "part, / 4, which measures an oscillation from one step to the next (a smooth shedding signal gives "
             "~1e-4 or less).",
             "CPU s: user + sys of /usr/bin/time (nice -n 5, 2 cores shared with other work); per period: "
             "(CPU - set-up) / steps x steps per period. load: the 1-min load average at the start and end of the run, "
             "averaged.",
             "Published, not the same flow: Schaefer & Turek (1996) benchmark 2D-2 (Re = 100 on the mean inflow "
             "velocity, a parabolic inflow peaking at 1.5 times it, H = 4.1 D: D/H = 0.244, the cylinder 0.05 D "
             "below the centre-line, outlet 20 D behind it): St 0.295-0.305, Cd max 3.22-3.24, Cl max 0.99-1.01. "
             "Ours: a uniform inflow, H = 5 D (D/H = 0.2), a centred cylinder, an outlet 8.5 D behind it. The "
             "cylinder of 2D-2 sits in the core of a parabola whose centre-line speed is 1.5 times the U of its "
             "Re and coefficients, and in a narrower channel: both raise its St, Cd and Cl above ours, so only the "
             "order of magnitude and the trend are comparable. Unconfined Re 100 for scale: St about 0.164-0.166, "
             "Cd about 1.33-1.35, Cl amplitude about 0.33 (Williamson 1996 and the usual 2-D computations)."]
    notes += [f"{r['case']}: {r['message']}" for r in rows if not r["periodic"]]
    notes += skipped
    written += common.report_table(Path(args.out) / "shedding", "Vortex shedding, cylinder in a channel, Re_D = 100",
                                   columns, table, notes)
    finest = min((r for r in rows if r["cfl"] == 1.0 and r["variant"] == "-"), key=lambda r: r["dx"], default=rows[0])
    written.append(plot(Path(args.out) / finest["case"], finest["case"], finest, Path(args.out)))
    results = common.REPO_ROOT / "validation" / "results"
    for name in ("shedding.md", "shedding_history.png"):
        shutil.copy(Path(args.out) / name, results / name)
        written.append(results / name)
    return common.report_written(written, failed)


if __name__ == "__main__":
    sys.exit(main())
