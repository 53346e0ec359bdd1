#!/usr/bin/python3
"""Helpers of bench/vs_openfoam.sh (eisph against OpenFOAM v1912 on the Re = 1000 cavity).

Subcommands (the shell script calls them; each can be run by hand):

  case KIND --n N --dir DIR       write an OpenFOAM case: KIND = ico (icoFoam, stopped
                                  by the steady criterion), simple (simpleFoam, SIMPLEC),
                                  probe (one icoFoam step from --from CASE's final
                                  fields), ico-plain (icoFoam without function objects,
                                  --steps K: the overhead measurement)
  sample --dir CASE               centreline profiles of an OpenFOAM case's final time,
                                  CASE/profiles/{vertical,horizontal}_centerline.csv in
                                  eisph's format (x,y,u,v,p,in_fluid)
  record --dir DIR --code CODE ...  one run's record DIR/run.json: CPU and wall seconds
                                  (from /usr/bin/time), load before and after, steps or
                                  iterations and how the run ended (from its log / summary)
  report --out OUT --n 60,110     the table: OUT/vs_openfoam.{md,json}, printed

The l2 norms are those of cases.md, computed with validation/common.py against the
256 x 256 FV reference in $EISPH_SHARED/reference/fv (default ../shared).
"""

import argparse
import json
import re
import sys
from pathlib import Path

import numpy as np

BENCH = Path(__file__).resolve().parent
sys.path.insert(0, str(BENCH.parent / "validation"))
sys.path.insert(0, str(BENCH / "openfoam"))
import common  # noqa: E402  (validation/common.py: CSV reading, l2 norm, reference directory)
import foam_cases  # noqa: E402

CODES = ("eisph", "icoFoam", "simpleFoam")


# --- OpenFOAM fields -------------------------------------------------------------

def time_dirs(case):
    """The time directories of a case, as (time, path), sorted by time."""
    out = []
    for p in Path(case).iterdir():
        if p.is_dir():
            try:
                out.append((float(p.name), p))
            except ValueError:
                pass
    return sorted(out)


def latest_time(case):
    times = [t for t in time_dirs(case) if t[0] > 0]
    if not times:
        raise FileNotFoundError(f"{case}: no time directory after 0 (did the run write its fields?)")
    return times[-1]


def read_internal_field(path):
    """internalField of an ascii OpenFOAM volScalarField / volVectorField: (ncells,) or (ncells, 3)."""
    text = Path(path).read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", text)
    if not m:
        raise ValueError(f"{path}: no nonuniform ascii internalField")
    kind, n = m.group(1), int(m.group(2))
    body = text[m.end():]
    if kind == "scalar":
        vals = np.array(body[:body.index(")")].split(), dtype=float)
    else:
        end = body.index(")\n;") if ")\n;" in body else body.rindex(")")
        vals = np.array(body[:end].replace("(", " ").replace(")", " ").split(), dtype=float).reshape(-1, 3)
    if len(vals) != n:
        raise ValueError(f"{path}: {len(vals)} values, the header says {n}")
    return vals


def sample_centrelines(case):
    """u, v, p on x = 0.5 and y = 0.5 from the cell centres of the final time.

    The cells are put on their N x N grid by their centres (C, written by
    'postProcess -func writeCellCentres'). On x = 0.5 each row's value is the
    linear interpolation in x between the two cell columns either side (for
    even N, x = 0.5 is a grid line; for odd N, the middle column itself), and
    likewise in y on y = 0.5. The wall ends are the boundary values: u = 1, v = 0
    on the lid, u = v = 0 on the other walls, p of the wall's neighbour cell
    (the zeroGradient wall value). No OpenFOAM interpolation scheme is involved.
    Returns {"vertical": {x,y,u,v,p}, "horizontal": {...}} with the walls included.
    """
    t, tdir = latest_time(case)
    C = read_internal_field(tdir / "C")
    U = read_internal_field(tdir / "U")
    p = read_internal_field(tdir / "p")
    n = int(round(np.sqrt(len(C))))
    if n * n != len(C):
        raise ValueError(f"{case}: {len(C)} cells is not an N x N mesh")
    ix = np.rint(C[:, 0] * n - 0.5).astype(int)
    iy = np.rint(C[:, 1] * n - 0.5).astype(int)
    grid = {}
    for name, vals in (("u", U[:, 0]), ("v", U[:, 1]), ("p", p)):
        g = np.full((n, n), np.nan)
        g[iy, ix] = vals
        grid[name] = g
    if any(np.isnan(g).any() for g in grid.values()):
        raise ValueError(f"{case}: the cell centres do not fill a uniform N x N grid")
    xc = (np.arange(n) + 0.5) / n

    def at_half(a, axis):  # linear interpolation to 0.5 across `axis` of a (n, n) array
        j = np.searchsorted(xc, 0.5) - 1
        w = (0.5 - xc[j]) / (xc[j + 1] - xc[j])
        lo, hi = np.take(a, j, axis=axis), np.take(a, j + 1, axis=axis)
        return (1 - w) * lo + w * hi

    s = np.concatenate(([0.0], xc, [1.0]))
    # vertical centreline x = 0.5: along y (rows)
    uv, vv, pv = (at_half(grid[q], axis=1) for q in ("u", "v", "p"))
    vert = {"x": np.full_like(s, 0.5), "y": s,
            "u": np.concatenate(([0.0], uv, [foam_cases.LID_U])),
            "v": np.concatenate(([0.0], vv, [0.0])),
            "p": np.concatenate(([pv[0]], pv, [pv[-1]]))}
    uh, vh, ph = (at_half(grid[q], axis=0) for q in ("u", "v", "p"))
    hor = {"x": s, "y": np.full_like(s, 0.5),
           "u": np.concatenate(([0.0], uh, [0.0])),
           "v": np.concatenate(([0.0], vh, [0.0])),
           "p": np.concatenate(([ph[0]], ph, [ph[-1]]))}
    return t, {"vertical": vert, "horizontal": hor}


def write_profiles(case):
    t, lines = sample_centrelines(case)
    d = Path(case) / "profiles"
    d.mkdir(exist_ok=True)
    for name, prof in lines.items():
        with open(d / f"{name}_centerline.csv", "w") as f:
            f.write("x,y,u,v,p,in_fluid\n")
            for i in range(len(prof["x"])):
                f.write(",".join(f"{prof[k][i]:.12g}" for k in ("x", "y", "u", "v", "p")) + ",1\n")
    return t, d


# --- logs and run records --------------------------------------------------------

def parse_time_file(path):
    """user, sys, wall seconds from /usr/bin/time -f '%U %S %e' -o FILE (last line)."""
    lines = [ln for ln in Path(path).read_text().splitlines() if ln.strip()]
    user, sys_, wall = (float(x) for x in lines[-1].split()[:3])
    return user, sys_, wall


def parse_load(text):
    m = re.search(r"load averages?:\s*([\d.]+),?\s+([\d.]+),?\s+([\d.]+)", text or "")
    return [float(m.group(i)) for i in (1, 2, 3)] if m else None


def last_float(path, column):
    """Last data line of a postProcessing .dat file, the given column (0 = time)."""
    rows = [ln.split() for ln in Path(path).read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    return float(rows[-1][column]) if rows else None


def criterion_history(case):
    """(time, max |dU/dt|) per step from the maxDdtU function object, or None."""
    f = Path(case) / "postProcessing" / "maxDdtU" / "0" / "fieldMinMax.dat"
    if not f.is_file():
        return None
    rows = [ln.split() for ln in f.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    return [(float(r[0]), float(r[2])) for r in rows]


def profiling_seconds(case):
    """From OpenFOAM's profiler (<final time>/uniform/profiling): (seconds in the function objects, seconds of main).

    The function objects' share is the total of the top-level entries functionObjects.start()
    (loading and construction), .execute() (every step: execute and write of each object)
    and .end(); the profiler's times are elapsed (clock) seconds. None when there is no profile.
    """
    try:
        _, tdir = latest_time(case)
    except FileNotFoundError:
        return None
    f = tdir / "uniform" / "profiling"
    if not f.is_file():
        return None
    entries = re.findall(r'description\s+"([^"]*)";\s*calls\s+(\d+);\s*totalTime\s+([-+\d.eE]+);', f.read_text())
    tot = {}
    for desc, _calls, t in entries:
        tot[desc] = tot.get(desc, 0.0) + float(t)
    fo = sum(tot.get(k, 0.0) for k in ("functionObjects.start()", "functionObjects.execute()", "functionObjects.end()"))
    main = tot.get("application::main")
    return {"function_objects_seconds": fo, "main_seconds": main,
            "function_objects_execute_calls": next((int(c) for d, c, _ in entries if d == "functionObjects.execute()"), 0)}


def parse_ico_log(log, case):
    text = Path(log).read_text(errors="replace")
    times = re.findall(r"^Time = (\S+)", text, re.M)
    rec = {"steps": len(times), "end_time": float(times[-1]) if times else 0.0,
           "steady": "steady condition satisfied" in text, "finished": re.search(r"^End\s*$", text, re.M) is not None}
    hist = criterion_history(case)
    if hist:
        rec["criterion_final"] = hist[-1][1]
    rec["stopped_by"] = "steady criterion 1e-5" if rec["steady"] else "end time"
    prof = profiling_seconds(case)
    if prof:
        rec["profiling"] = prof
    return rec


def parse_simple_log(log):
    text = Path(log).read_text(errors="replace")
    iters = re.findall(r"^Time = (\S+)", text, re.M)
    m = re.search(r"SIMPLE solution converged in (\d+) iterations", text)
    # converged: the fields of the last iteration counted are written; the log has one more "Time =" line
    rec = {"iterations": int(m.group(1)) if m else len(iters), "steady": m is not None,
           "finished": re.search(r"^End\s*$", text, re.M) is not None}
    res = {}
    for field in ("Ux", "Uy", "p"):
        found = re.findall(rf"Solving for {field}, Initial residual = (\S+?),", text)
        if found:
            res[field] = float(found[-1])
    rec["final_initial_residuals"] = res
    rec["stopped_by"] = "residualControl p, U 1e-6" if rec["steady"] else "iteration limit"
    return rec


def eisph_provenance(a):
    """Which eisph was run: build/eisph's sha256 and time stamp when the run started (from the shell script),
    whether it was replaced during the run (a rebuild; the run keeps the file it started with), the
    repository's commit and how many files under src/ had uncommitted changes."""
    import datetime
    import hashlib
    import subprocess
    repo = BENCH.parent
    out = {}
    try:
        out["git_head"] = subprocess.run(["git", "-C", str(repo), "rev-parse", "--short", "HEAD"], capture_output=True,
                                         text=True, check=True).stdout.strip()
        changed = subprocess.run(["git", "-C", str(repo), "status", "--porcelain", "--", "src", "CMakeLists.txt"],
                                 capture_output=True, text=True, check=True).stdout.splitlines()
        out["src_uncommitted_files"] = len(changed)
    except (OSError, subprocess.CalledProcessError):
        pass
    if a.binary_sha256:
        out["binary_sha256"] = a.binary_sha256[:16]
    if a.binary_mtime:
        out["binary_mtime"] = datetime.datetime.fromtimestamp(float(a.binary_mtime)).isoformat(timespec="seconds")
    exe = repo / "build" / "eisph"
    if a.binary_sha256 and exe.is_file():
        now = hashlib.sha256(exe.read_bytes()).hexdigest()
        out["binary_replaced_during_run"] = now[:16] != a.binary_sha256[:16]
    return out


def cmd_record(a):
    d = Path(a.dir)
    rec = {"code": a.code, "n": a.n, "rc": a.rc, "command": a.command, "nproc": a.nproc,
           "load_before": a.load_before.strip(), "load_after": a.load_after.strip(),
           "loadavg_before": parse_load(a.load_before), "loadavg_after": parse_load(a.load_after),
           "sets": a.set}
    try:
        user, sys_, wall = parse_time_file(a.time_file)
        rec.update(cpu_user=user, cpu_sys=sys_, cpu_seconds=user + sys_, wall_seconds=wall)
    except (OSError, ValueError, IndexError) as e:
        rec["time_error"] = str(e)
    try:
        if a.code == "icoFoam" or a.code == "probe" or a.code == "icoFoam-plain":
            rec.update(parse_ico_log(a.log, d))
        elif a.code == "simpleFoam":
            rec.update(parse_simple_log(a.log))
        elif a.code == "eisph":
            rec.update(eisph_provenance(a))
            s = common.read_summary(d)
            rec.update(steps=s.get("steps"), status=s.get("status"), steady=bool(s.get("steady")),
                       steady_time=s.get("steady_time"), steady_step=s.get("steady_step"),
                       criterion_final=s.get("steady_residual"), simulated_time=s.get("simulated_time"),
                       eisph_wall_seconds=s.get("wall_seconds"), dt=s.get("dt"),
                       particles=s.get("particles", {}).get("total"),
                       stopped_by="steady criterion 1e-5" if s.get("steady") else str(s.get("status")))
    except (OSError, ValueError, KeyError) as e:
        rec["log_error"] = str(e)
    with open(d / "run.json", "w") as f:
        json.dump(rec, f, indent=2)
    return 0


# --- errors and the table ----------------------------------------------------------

def load_reference():
    fv = common.reference_dir("fv")
    fu = common.read_csv(fv / "cavity_re1000_u_vertical_centerline.csv")
    fvv = common.read_csv(fv / "cavity_re1000_v_horizontal_centerline.csv")
    fp = common.read_csv(fv / "cavity_re1000_p_horizontal_centerline.csv")
    return {"u": (fu["y"], fu["u"]), "v": (fvv["x"], fvv["v"]), "p": (fp["x"], fp["p_minus_p_centre"]), "dir": fv}


def errors(run_dir, ref):
    """l2 of u(0.5, y), v(x, 0.5) and p(x, 0.5) - p(0.5, 0.5) against the FV reference (cases.md).

    The same convention as validation/cavity.py: the profile is read with
    common.read_profile, p(0.5, 0.5) is the profile's p linearly interpolated
    to x = 0.5, and common.l2_relative interpolates the profile linearly to
    the reference's 257 stations.
    """
    vert = common.read_profile(run_dir, "vertical_centerline", "y")
    hor = common.read_profile(run_dir, "horizontal_centerline", "x")
    p = hor["p"] - np.interp(0.5, hor["x"], hor["p"])
    return {"u": common.l2_relative(vert["y"], vert["u"], *ref["u"]),
            "v": common.l2_relative(hor["x"], hor["v"], *ref["v"]),
            "p": common.l2_relative(hor["x"], p, *ref["p"])}


def run_dir(out, code, n):
    return Path(out) / f"{code}_n{n}"


def read_record(out, code, n):
    f = run_dir(out, code, n) / "run.json"
    if not f.is_file():
        return None
    with open(f) as fh:
        return json.load(fh)


def fmt_load(rec):
    b, a = rec.get("loadavg_before"), rec.get("loadavg_after")
    if not b or not a:
        return "-"
    return f"{b[0]:.2f} -> {a[0]:.2f}"


def field_difference(case_a, case_b):
    """max over cells of |U_a - U_b| between two OpenFOAM cases' final fields (same mesh)."""
    ua = read_internal_field(latest_time(case_a)[1] / "U")
    ub = read_internal_field(latest_time(case_b)[1] / "U")
    return float(np.max(np.linalg.norm(ua - ub, axis=1)))


def cmd_report(a):
    out = Path(a.out)
    ref = load_reference()
    ns = [int(x) for x in a.n.split(",") if x.strip()]
    results, rows, missing, simple_notes = [], [], [], []
    for n in ns:
        recs = {c: read_record(out, c, n) for c in CODES}
        eis = recs["eisph"]
        for code in CODES:
            rec = recs[code]
            if rec is None:
                missing.append(f"{code} N = {n}")
                continue
            res = dict(rec)
            d = run_dir(out, code, n)
            try:
                res["l2"] = errors(d, ref) if rec.get("rc") == 0 else None
            except (OSError, ValueError, KeyError) as e:
                res["l2"], res["l2_error"] = None, str(e)
            if code == "simpleFoam":
                probe = read_record(out, "probe_simpleFoam", n)
                res["probe_criterion"] = probe.get("criterion_final") if probe else None
                ico_dir = run_dir(out, "icoFoam", n)
                if recs["icoFoam"] and recs["icoFoam"].get("rc") == 0 and rec.get("rc") == 0:
                    try:
                        res["max_abs_U_minus_icoFoam"] = field_difference(d, ico_dir)
                    except (OSError, ValueError) as e:
                        res["max_abs_U_minus_icoFoam_error"] = str(e)
            ratio = None
            if eis and eis.get("cpu_seconds") and rec.get("cpu_seconds"):
                ratio = eis["cpu_seconds"] / rec["cpu_seconds"]
            res["eisph_cpu_ratio"] = ratio
            results.append(res)
            steps = rec.get("steps") if code != "simpleFoam" else rec.get("iterations")
            if code == "simpleFoam":
                crit = res.get("probe_criterion")
                crit = f"probe {crit:.2e}" if crit is not None else "-"
                ended = "residuals < 1e-6" if rec.get("steady") else rec.get("stopped_by", "-")
                r = rec.get("final_initial_residuals", {})
                simple_notes.append(
                    f"simpleFoam N = {n}: final initial residuals Ux {r.get('Ux', float('nan')):.2e}, "
                    f"Uy {r.get('Uy', float('nan')):.2e}, p {r.get('p', float('nan')):.2e}"
                    + (f"; one icoFoam step from its solution gives max |dU/dt| = {res['probe_criterion']:.2e}"
                       if res.get("probe_criterion") is not None else "")
                    + (f"; max over cells |U_simpleFoam - U_icoFoam| = {res['max_abs_U_minus_icoFoam']:.2e}"
                       if res.get("max_abs_U_minus_icoFoam") is not None else "") + ".")
            else:
                crit = common.fmt(rec.get("criterion_final"), ".2e")
                if code == "eisph":
                    t_end = rec.get("steady_time") if rec.get("steady") else rec.get("simulated_time")
                    ended = ("steady 1e-5" if rec.get("steady") else f"{rec.get('status')} (not steady)")
                else:
                    t_end = rec.get("end_time")
                    ended = "steady 1e-5" if rec.get("steady") else "end time (not steady)"
                if t_end is not None:
                    ended += f", t = {t_end:.2f} s"
            if rec.get("rc") not in (0, None):
                ended = f"FAILED (exit {rec.get('rc')})"
            l2 = res.get("l2") or {}
            rows.append([code, str(n), common.fmt(rec.get("cpu_seconds"), ".1f"), common.fmt(rec.get("wall_seconds"), ".1f"),
                         f"{steps:,}" if isinstance(steps, int) else "-",
                         common.fmt(ratio, ".2f") if code != "eisph" else "1",
                         common.fmt(l2.get("u"), ".4f"), common.fmt(l2.get("v"), ".4f"), common.fmt(l2.get("p"), ".4f"),
                         crit, ended, fmt_load(rec)])
    columns = ["code", "N", "CPU s", "wall s", "steps / iter.", "eisph CPU / this", "l2 u FV", "l2 v FV", "l2 p FV",
               "criterion at end", "ended by", "load before -> after"]
    nproc = next((r.get("nproc") for r in results if r.get("nproc")), None)
    sets = next((r.get("sets") for r in results if r["code"] == "eisph" and r.get("sets")), None)
    notes = [
        "CPU s = user + sys of the solver process (/usr/bin/time), wall s its elapsed time; runs one after the other, "
        f"never in parallel, on a machine with nproc = {nproc}; the load is the 1-minute load average (uptime) just "
        "before and after the run (other users' jobs included).",
        "steps / iter.: eisph and icoFoam time steps to the steady criterion max over particles / cells of "
        "|U^{n+1} - U^n| / dt * L / U^2 < 1e-5 (icoFoam: dt = 1/N, stopped by ddt2 + fieldMinMax + runTimeControl); "
        "simpleFoam: SIMPLEC iterations to initial residuals of p and U below 1e-6.",
        "criterion at end: max |U^{n+1} - U^n| / dt at the last step (eisph: summary.json steady_residual; icoFoam: the "
        "last fieldMinMax value). simpleFoam has no time step: 'probe' is the same quantity from one icoFoam step "
        "(dt = 1/N) started from the simpleFoam solution (U, p, phi); it is large because icoFoam's discrete steady state "
        "differs from simpleFoam's in the cells next to the lid corners (the face-flux interpolation of PISO depends on dt, "
        "SIMPLEC's on the relaxation), not because simpleFoam is unconverged (see the residuals below).",
        "l2: relative l2 norm (cases.md) against the 256 x 256 FV solution "
        f"({ref['dir']}) at its 257 stations, our profile linearly interpolated to them; p is p(x, 0.5) - p(0.5, 0.5). "
        "OpenFOAM profiles from the final cell-centre fields (linear interpolation between the two cell rows or columns "
        "either side of the centreline, wall values from the boundary conditions).",
        "eisph runs its shipped case files cases/cavity/re1000_n{N}.toml"
        + (f" with --set {' --set '.join(sets)}." if sets else " unchanged."),
    ]
    for res in results:
        if res["code"] == "eisph" and res.get("git_head"):
            notes.append(f"eisph N = {res['n']}: build/eisph sha256 {res.get('binary_sha256', '?')} "
                         f"(built {res.get('binary_mtime', '?')}), repository at {res['git_head']} with "
                         f"{res.get('src_uncommitted_files', '?')} uncommitted files under src/"
                         + ("; the binary was rebuilt during the run (the run kept the one it started with)"
                            if res.get("binary_replaced_during_run") else "") + ".")
    notes += simple_notes
    for res in results:
        prof = res.get("profiling") if res["code"] == "icoFoam" else None
        if prof and prof.get("main_seconds"):
            notes.append(f"icoFoam N = {res['n']}: the stopping function objects took {prof['function_objects_seconds']:.2f} s "
                         f"of the run's {prof['main_seconds']:.1f} s ({100 * prof['function_objects_seconds'] / prof['main_seconds']:.1f} %, "
                         "elapsed time, OpenFOAM's profiler); included in its CPU s.")
    ovh = out / "overhead.json"
    if ovh.is_file():
        o = json.loads(ovh.read_text())
        spread = lambda v: 100 * (max(v) / min(v) - 1)
        notes.append(f"Whole runs with and without the stopping function objects (--overhead: icoFoam N = {o['n']}, "
                     f"{o['steps']} steps, {o.get('repeats', 1)} alternating pairs): with "
                     f"{', '.join(f'{x:.2f}' for x in o['cpu_with_all'])} CPU s, without "
                     f"{', '.join(f'{x:.2f}' for x in o['cpu_without_all'])} s; fastest {o['overhead_percent']:+.1f} %, "
                     f"but identical runs spread by up to {max(spread(o['cpu_with_all']), spread(o['cpu_without_all'])):.0f} %, "
                     "so the profiler's figure above is the measure.")
    if missing:
        notes.append("No results for: " + ", ".join(missing) + ".")
    title = "eisph against OpenFOAM v1912: lid-driven cavity, Re = 1000"
    written = common.report_table(out / "vs_openfoam", title, columns, rows, notes)
    with open(out / "vs_openfoam.json", "w") as f:
        json.dump({"title": title, "columns": columns, "rows": rows, "notes": notes, "runs": results}, f, indent=2)
    written.append(out / "vs_openfoam.json")
    print("\nwrote " + "\n      ".join(str(p) for p in written))
    failed = [f"{r['code']} N = {r['n']}" for r in results if r.get("rc") not in (0, None)]
    return 1 if failed else 0


def cmd_overhead(a):
    """Summarise the overhead runs: every repeat, and the fastest of each kind (the least disturbed)."""
    def runs(kind):
        d = run_dir(a.out, kind, a.n)
        recs = [json.loads(f.read_text()) for f in sorted(d.glob("run_*.json"))]
        if not recs:
            raise SystemExit(f"error: no runs in {d}")
        return recs
    w, wo = runs("overhead_with"), runs("overhead_without")
    best_w, best_wo = min(r["cpu_seconds"] for r in w), min(r["cpu_seconds"] for r in wo)
    steps = w[0].get("steps")
    o = {"n": a.n, "steps": steps, "repeats": len(w), "cpu_with": best_w, "cpu_without": best_wo,
         "cpu_with_all": [r["cpu_seconds"] for r in w], "cpu_without_all": [r["cpu_seconds"] for r in wo],
         "wall_with_all": [r["wall_seconds"] for r in w], "wall_without_all": [r["wall_seconds"] for r in wo],
         "load_with": [r.get("loadavg_before") for r in w], "load_without": [r.get("loadavg_before") for r in wo],
         "overhead_percent": 100 * (best_w / best_wo - 1),
         "overhead_ms_per_step": 1e3 * (best_w - best_wo) / max(steps or 1, 1)}
    with open(Path(a.out) / "overhead.json", "w") as f:
        json.dump(o, f, indent=2)
    print(f"overhead of ddt2 + fieldMinMax + runTimeControl, icoFoam N = {a.n}, {steps} steps, fastest of "
          f"{len(w)}: {best_w:.2f} CPU s with, {best_wo:.2f} s without ({o['overhead_percent']:+.1f} %, "
          f"{o['overhead_ms_per_step']:.3f} ms per step); all runs: with {o['cpu_with_all']}, "
          f"without {o['cpu_without_all']}")
    return 0


# --- command line ------------------------------------------------------------------

def cmd_case(a):
    d = Path(a.dir)
    if a.kind == "ico":
        foam_cases.write_ico(d, a.n)
    elif a.kind == "ico-plain":
        foam_cases.write_ico(d, a.n, end_time=a.steps / a.n, functions=False)
    elif a.kind == "ico-steps":
        foam_cases.write_ico(d, a.n, end_time=a.steps / a.n)
    elif a.kind == "simple":
        foam_cases.write_simple(d, a.n)
    elif a.kind == "probe":
        src = Path(a.source)
        foam_cases.write_probe(d, a.n)
        _, tdir = latest_time(src)
        for name in ("U", "p", "phi"):
            text = (tdir / name).read_text()
            text = re.sub(r'(location\s+)"[^"]*"', r'\1"0"', text, count=1)
            (d / "0" / name).write_text(text)
    return 0


def cmd_sample(a):
    t, d = write_profiles(a.dir)
    print(f"sampled {a.dir} at t = {t:g}: {d}/vertical_centerline.csv, horizontal_centerline.csv")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("case", help="write an OpenFOAM case")
    c.add_argument("kind", choices=["ico", "ico-steps", "ico-plain", "simple", "probe"])
    c.add_argument("--n", type=int, required=True)
    c.add_argument("--dir", required=True)
    c.add_argument("--steps", type=int, default=1000, help="ico-steps / ico-plain: number of time steps")
    c.add_argument("--from", dest="source", help="probe: the converged case whose final U, p, phi start the step")
    s = sub.add_parser("sample", help="centreline profiles of an OpenFOAM case")
    s.add_argument("--dir", required=True)
    r = sub.add_parser("record", help="write DIR/run.json for one run")
    r.add_argument("--dir", required=True)
    r.add_argument("--code", required=True, choices=["eisph", "icoFoam", "simpleFoam", "probe", "icoFoam-plain"])
    r.add_argument("--n", type=int, required=True)
    r.add_argument("--time-file", required=True)
    r.add_argument("--log", required=True)
    r.add_argument("--rc", type=int, required=True)
    r.add_argument("--load-before", default="")
    r.add_argument("--load-after", default="")
    r.add_argument("--nproc", type=int)
    r.add_argument("--command", default="")
    r.add_argument("--set", action="append", default=[])
    r.add_argument("--binary-sha256", default="", help="eisph: sha256 of build/eisph when the run started")
    r.add_argument("--binary-mtime", default="", help="eisph: its modification time (seconds since the epoch)")
    p = sub.add_parser("report", help="the comparison table")
    p.add_argument("--out", required=True)
    p.add_argument("--n", default="60,110")
    o = sub.add_parser("overhead", help="summarise the function-object overhead runs")
    o.add_argument("--out", required=True)
    o.add_argument("--n", type=int, required=True)
    a = ap.parse_args(argv)
    return {"case": cmd_case, "sample": cmd_sample, "record": cmd_record, "report": cmd_report,
            "overhead": cmd_overhead}[a.cmd](a)


if __name__ == "__main__":
    sys.exit(main())
