#!/usr/bin/python3
"""Manufactured steady Navier-Stokes solution in a closed box with walls: a grid-convergence study.

The unit box [0, 1]^2 with no-slip walls at rest, and the exact steady flow

    psi = (U/pi) sin^2(pi x) sin^2(pi y),   u = psi_y = U sin^2(pi x) sin(2 pi y),
                                            v = -psi_x = -U sin(2 pi x) sin^2(pi y),
    p = P sin(pi x) sin(pi y)      (dp/dn = pi P sin(pi s) != 0 on every wall),

U = 1 m/s, L = 1 m, nu = 0.02 m^2/s (Re = U L/nu = 50), rho = 1, P = rho U^2. u and v vanish
on the walls and div u = 0; the body force that makes it a solution,
F = (u.grad) u - nu lap u + grad p / rho, is generated with sympy into the case files'
`fluid.body_force` expressions. Two kinds of particle sets at N = 20, 40, 80 (160 with
--resolutions): the lattice dx = 1/N ([geometry] with wall ends, cases/mms/lattice_n<N>.toml)
and a uniform triangle mesh of element size 1/N (gmsh, cases/mms/box_n<N>.geo and
mesh_n<N>.toml; Frontal-Delaunay). The script writes these files (they are committed too),
runs eisph in steady mode, reads the last snapshot and reports, over the fluid particles,
the volume-weighted relative l2 errors

    l2(f) = sqrt(sum V (f - f_exact)^2 / sum V f_exact^2)

and the max errors max |f - f_exact| / max |f_exact| of u, v and p (p and p_exact each
minus its volume-weighted mean first: the closed box fixes p only up to a constant), with
the observed orders log2(e_N / e_2N) between successive N. Writes <results>/mms<_tag>.md
(and .csv) and the log-log plot <results>/mms<_tag>.png.

Schemes (--schemes): "default" (the shipped settings) and "paper" (solver.projection =
nonincremental, solver.dummy_velocity = copy, as the README runs the paper's scheme); --set
options go to every run (to compare a change of the numerics, with --tag NAME to keep its
runs and tables apart from the baseline's).

Run with Debian's interpreter (nice, the machine is shared):
    nice -n 5 /usr/bin/python3 validation/mms.py --run
    nice -n 5 /usr/bin/python3 validation/mms.py --run --tag mine --set solver.pressure_stabilisation=0.05
"""

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

U, NU, RHO, P0 = 1.0, 0.02, 1.0, 1.0
CASE_DIR = common.REPO_ROOT / "cases" / "mms"
RESULTS = common.REPO_ROOT / "validation" / "results"
SCHEMES = {
    "default": (),
    # The paper's projection and dummy rule. Time marching (BDF2, the CFL rule) to the steady
    # stop, not the steady mode: that one's stop test takes the step's pressure change as a
    # rate, and the nonincremental projection's "change" is p itself, so it never stops.
    "paper": ("solver.projection=nonincremental", "solver.dummy_velocity=copy", "time.mode=transient",
              "time.end=500", "time.steady_tolerance=1e-5"),
}
KINDS = ("lattice", "mesh")
STEADY_TOLERANCE = 1e-7


# --- the manufactured solution -------------------------------------------------

def exact_numpy(x, y):
    """(u, v, p) of the manufactured solution at arrays x, y."""
    s = np.sin
    u = U * s(np.pi * x) ** 2 * s(2 * np.pi * y)
    v = -U * s(2 * np.pi * x) * s(np.pi * y) ** 2
    p = P0 * s(np.pi * x) * s(np.pi * y)
    return u, v, p


def force_expressions():
    """The body force (fx, fy) as muparser strings, from sympy; and a check that div u = 0."""
    import sympy as sp
    x, y = sp.symbols("x y")
    psi = U / sp.pi * sp.sin(sp.pi * x) ** 2 * sp.sin(sp.pi * y) ** 2
    u, v = sp.diff(psi, y), -sp.diff(psi, x)
    p = P0 * sp.sin(sp.pi * x) * sp.sin(sp.pi * y)
    assert sp.simplify(sp.diff(u, x) + sp.diff(v, y)) == 0
    lap = lambda f: sp.diff(f, x, 2) + sp.diff(f, y, 2)
    fx = u * sp.diff(u, x) + v * sp.diff(u, y) - NU * lap(u) + sp.diff(p, x) / RHO
    fy = u * sp.diff(v, x) + v * sp.diff(v, y) - NU * lap(v) + sp.diff(p, y) / RHO
    to_mu = lambda e: sp.sstr(sp.simplify(e)).replace("**", "^")
    # A check of the strings against numpy at a few points (muparser reads the same syntax, ^ for powers).
    fxs, fys = to_mu(fx), to_mu(fy)
    fnum = sp.lambdify((x, y), (fx, fy), "numpy")
    for a, b in ((0.3, 0.7), (0.11, 0.52)):
        env = {"x": a, "y": b, "pi": math.pi, "sin": math.sin, "cos": math.cos}
        got = (eval(fxs.replace("^", "**"), env), eval(fys.replace("^", "**"), env))
        want = fnum(a, b)
        assert all(abs(g - w) < 1e-12 * (1 + abs(w)) for g, w in zip(got, want)), (got, want)
    return fxs, fys


# --- case files ------------------------------------------------------------------

HEADER = """# Manufactured steady solution in the closed unit box (validation/mms.py, which writes
# this file): u = U sin^2(pi x) sin(2 pi y), v = -U sin(2 pi x) sin^2(pi y),
# p = P sin(pi x) sin(pi y), U = 1, nu = 0.02 (Re = 50), rho = 1, P = 1; the body force
# F = (u.grad) u - nu lap u + grad p / rho generated with sympy. Walls at rest on all four sides.
"""

COMMON_TAIL = """
[reference]
velocity = 1.0
length = 1.0

[fluid]
rho = 1.0
nu = 0.02
body_force = ["{fx}",
              "{fy}"]

[time]
mode = "steady"
steady_tolerance = {tol:g}
max_steps = 20000

[output]
log_every = 500
snapshot_interval = 1000.0
"""


def lattice_case(n, fx, fy):
    return (HEADER + f"# Lattice dx = 1/{n}: [geometry] with wall ends.\n\n[case]\nname = \"mms_lattice_n{n}\"\n\n"
            f"[geometry]\ndx = {1.0 / n!r}\nx_min = 0.0\nx_max = 1.0\n\n[geometry.lower]\ny = 0.0\n\n"
            "[geometry.upper]\ny = 1.0\n\n[geometry.left]\ntype = \"wall\"\n\n[geometry.right]\ntype = \"wall\"\n"
            + COMMON_TAIL.format(fx=fx, fy=fy, tol=STEADY_TOLERANCE))


def mesh_geo(n):
    return f"""// The closed unit box for validation/mms.py (which writes this file): a uniform
// triangle mesh of element size 1/{n} (Frontal-Delaunay), one physical curve "walls".
h = {1.0 / n!r};
Point(1) = {{0, 0, 0, h}};
Point(2) = {{1, 0, 0, h}};
Point(3) = {{1, 1, 0, h}};
Point(4) = {{0, 1, 0, h}};
Line(1) = {{1, 2}};
Line(2) = {{2, 3}};
Line(3) = {{3, 4}};
Line(4) = {{4, 1}};
Curve Loop(1) = {{1, 2, 3, 4}};
Plane Surface(1) = {{1}};
Physical Curve("walls") = {{1, 2, 3, 4}};
Physical Surface("fluid") = {{1}};
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
"""


def mesh_case(n, fx, fy):
    return (HEADER + f"# gmsh mesh of element size 1/{n} (box_n{n}.geo, next to this file).\n\n"
            f"[case]\nname = \"mms_mesh_n{n}\"\n\n[mesh]\nfile = \"box_n{n}.geo\"\n\n"
            "[[mesh.boundary]]\ngroup = \"walls\"\ntype = \"wall\"\nu = 0.0\nv = 0.0\n"
            + COMMON_TAIL.format(fx=fx, fy=fy, tol=STEADY_TOLERANCE))


def write_cases(resolutions):
    """Writes cases/mms/*.toml and *.geo for `resolutions` (unchanged files are left alone)."""
    fx, fy = force_expressions()
    CASE_DIR.mkdir(parents=True, exist_ok=True)
    files = {}
    for n in resolutions:
        files[f"lattice_n{n}.toml"] = lattice_case(n, fx, fy)
        files[f"box_n{n}.geo"] = mesh_geo(n)
        files[f"mesh_n{n}.toml"] = mesh_case(n, fx, fy)
    for name, text in files.items():
        path = CASE_DIR / name
        if not path.is_file() or path.read_text() != text:
            path.write_text(text)


# --- errors ------------------------------------------------------------------------

def errors(snap):
    """{"u": (l2, max), "v": ..., "p": ...} over the fluid particles of a snapshot."""
    fluid = snap["kind"] == common.PARTICLE_KINDS["fluid"]
    x, y, vol = snap["x"][fluid], snap["y"][fluid], snap["volume"][fluid]
    ue, ve, pe = exact_numpy(x, y)
    got = {"u": snap["u"][fluid], "v": snap["v"][fluid], "p": snap["p"][fluid]}
    want = {"u": ue, "v": ve, "p": pe}
    mean = lambda f: np.sum(vol * f) / np.sum(vol)
    got["p"] = got["p"] - mean(got["p"])
    want["p"] = want["p"] - mean(want["p"])
    out = {}
    for k in ("u", "v", "p"):
        d = got[k] - want[k]
        out[k] = (float(np.sqrt(np.sum(vol * d * d) / np.sum(vol * want[k] ** 2))),
                  float(np.max(np.abs(d)) / np.max(np.abs(want[k]))))
    return out


def order(e_coarse, e_fine, h_coarse, h_fine):
    if not (e_coarse > 0 and e_fine > 0):
        return None
    return math.log(e_coarse / e_fine) / math.log(h_coarse / h_fine)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    common.add_common_arguments(parser, [])
    parser.add_argument("--resolutions", default="20,40,80", help="N values (default: %(default)s)")
    parser.add_argument("--kinds", default="lattice,mesh", help="lattice, mesh or both (default: %(default)s)")
    parser.add_argument("--schemes", default="default,paper", help="default, paper (default: %(default)s)")
    parser.add_argument("--tag", default="", help="suffix of the run directories and of the result files")
    parser.add_argument("--results", type=Path, default=RESULTS,
                        help="where mms<_tag>.md, .csv, .png go (default: validation/results)")
    args = parser.parse_args(argv)
    resolutions = [int(n) for n in args.resolutions.split(",") if n.strip()]
    kinds = [k.strip() for k in args.kinds.split(",") if k.strip()]
    schemes = [s.strip() for s in args.schemes.split(",") if s.strip()]
    if set(kinds) - set(KINDS) or set(schemes) - set(SCHEMES) or not resolutions:
        parser.error(f"kinds from {KINDS}, schemes from {tuple(SCHEMES)}")
    write_cases(resolutions)
    suffix = f"_{args.tag}" if args.tag else ""

    results, failed = {}, False  # (scheme, kind, n) -> (errors, summary, seconds)
    for scheme in schemes:
        for kind in kinds:
            for n in resolutions:
                case = f"mms_{kind}_n{n}_{scheme}{suffix}"
                start = time.time()
                run_dir, run_failed = common.obtain_run(args, case, CASE_DIR / f"{kind}_n{n}.toml", SCHEMES[scheme])
                failed |= run_failed
                if run_dir is None:
                    continue
                try:
                    summary = common.read_summary(run_dir)
                    results[(scheme, kind, n)] = (errors(common.read_last_snapshot(run_dir)), summary,
                                                  time.time() - start)
                except (OSError, ValueError, KeyError) as e:
                    print(f"skip {case}: cannot read results in {run_dir}: {e}", file=sys.stderr)
    if not results:
        return common.no_results("mms")

    columns = ["scheme", "set", "N", "fluid", "steps", "steady",
               "l2 u", "ord", "l2 v", "ord", "l2 p", "ord", "max u", "ord", "max v", "ord", "max p", "ord"]
    rows = []
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    colour_index = 0
    for scheme in schemes:
        for kind in kinds:
            ns = [n for n in resolutions if (scheme, kind, n) in results]
            prev = None
            series = {(k, norm): [] for k in "uvp" for norm in (0, 1)}
            for n in ns:
                err, summary, _ = results[(scheme, kind, n)]
                counts = summary.get("particles", {})
                row = [scheme, kind, str(n), str(counts.get("fluid", "-")), str(summary.get("steps", "-")),
                       common.fmt(bool(summary.get("steady", False)))]
                for norm in (0, 1):
                    for k in "uvp":
                        e = err[k][norm]
                        series[(k, norm)].append(e)
                        o = order(prev[k][norm], e, 1.0 / prev_n, 1.0 / n) if prev else None
                        row += [f"{e:.3e}", common.fmt(o, ".2f")]
                rows.append(row)
                prev, prev_n = err, n
            color = f"C{colour_index}"
            colour_index += 1
            for ax, k in zip(axes, "uvp"):
                for norm, style in ((0, "-o"), (1, "--s")):
                    ax.loglog([1.0 / n for n in ns], series[(k, norm)], style, color=color,
                              label=f"{scheme}, {kind}, {'l2' if norm == 0 else 'max'}")
    for ax, k in zip(axes, "uvp"):
        h = np.array([1.0 / n for n in resolutions])
        ref = max(max(r[0][k][0] for key, r in results.items()), 1e-12)
        ax.loglog(h, ref * (h / h[0]) ** 2, ":", color="grey", label="order 2")
        ax.loglog(h, ref * (h / h[0]), "-.", color="grey", label="order 1")
        ax.set_xlabel("dx = 1/N")
        ax.set_ylabel(f"error of {k}")
        ax.set_title(f"{k}")
        ax.grid(alpha=0.3, which="both")
    axes[0].legend(fontsize=6)
    args.results.mkdir(parents=True, exist_ok=True)
    png = common.save_figure(fig, args.results / f"mms{suffix}.png")
    sets = " ".join(f"--set {kv}" for kv in args.set) or "none"
    notes = [
        "Manufactured steady solution in the closed unit box, walls at rest (validation/mms.py): "
        "u = U sin^2(pi x) sin(2 pi y), v = -U sin(2 pi x) sin^2(pi y), p = P sin(pi x) sin(pi y), "
        "Re = 50; body force from sympy. Lattice dx = 1/N; mesh: uniform gmsh triangles of size 1/N.",
        "l2: volume-weighted relative l2 over the fluid particles; max: max |f - f_exact| / max |f_exact|; "
        "p and p_exact each minus its volume-weighted mean. ord: log2 of the error ratio to the previous N.",
        f"Schemes: default = the shipped settings; paper = {' '.join('--set ' + s for s in SCHEMES['paper'])}. "
        f"Extra --set for every run: {sets}. default: steady mode to a residual of {STEADY_TOLERANCE:g}; paper: "
        "BDF2 time marching to the steady stop of 1e-5.",
    ]
    missing = [f"{scheme} {kind} N = {n}" for scheme in schemes for kind in kinds for n in resolutions
               if (scheme, kind, n) not in results]
    if missing:
        where = Path(args.out).resolve()
        where = where.relative_to(common.REPO_ROOT) if where.is_relative_to(common.REPO_ROOT) else where
        notes.append(f"Not run (no results in {where}): {', '.join(missing)}.")
    written = common.report_table(args.results / f"mms{suffix}", "Manufactured solution: errors and observed orders",
                                  columns, rows, notes)
    return common.report_written(written + [png], failed)


if __name__ == "__main__":
    sys.exit(main())
