#!/usr/bin/python3
"""Lid-driven cavity validation (cases.md, case 1; the paper's Tables 1-2, Figs. 3-6).

For each case, reads the run in <out>/<case>/ (running `eisph` first with
--run or --rerun) and computes the relative l2 errors of the centreline
profiles

    u(0.5, y) and v(x, 0.5)  against Ghia, Ghia & Shin (1982), at its 17 stations,
    u, v and p(x, 0.5) - p(0.5, 0.5)  against the 256 x 256 finite-volume solution,

prints them in a table with the paper's published values, writes the table to
<out>/cavity_errors.{csv,md} and draws the profiles to <out>/cavity_*.png.

The cases:
    re{100,400,1000}_n{60,110}   the uniform lattices, cases/cavity/re*_n*.toml (Tables 1-2)
    re1000_nonuniform_{coarse,fine}   the gmsh distributions of about 5,500 and 13,800
                                 particles, finer near the walls (Fig. 11); their case files
                                 set the corrected gradient and the quadratic Laplacian
    re1000_nonuniform_coarse_plain   the coarse one with the paper's plain operators
(The Lagrangian methods on the same case file: validation/methods.py.)

Run with Debian's interpreter:  /usr/bin/python3 validation/cavity.py [--run]
"""

import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

REYNOLDS = (100, 400, 1000)
RESOLUTIONS = (60, 110)
# case -> (Re, distribution label, case file under cases/cavity/, the case's own --set overrides)
CASES = {f"re{re}_n{n}": (re, f"N = {n}", f"re{re}_n{n}.toml", ()) for re in REYNOLDS for n in RESOLUTIONS}
CASES.update({
    "re1000_nonuniform_coarse": (1000, "mesh coarse", "re1000_nonuniform_coarse.toml", ()),
    "re1000_nonuniform_fine": (1000, "mesh fine", "re1000_nonuniform_fine.toml", ()),
    "re1000_nonuniform_coarse_plain": (1000, "mesh coarse, plain operators", "re1000_nonuniform_coarse.toml",
                                       ("kernel.gradient_correction=none", "kernel.laplacian_correction=none")),
})

# The paper's l2 errors against Ghia, case -> (u, v), and against its fine
# reference for the pressure on the horizontal centreline, case -> p.
PAPER_L2 = {"re1000_n110": (0.169, 0.230), "re1000_n60": (0.189, 0.325)}
PAPER_L2_P = {}
PAPER_NOTE = ("The paper's l2 of p on the horizontal centreline at Re = 1000, EISPH 0.077 against 0.564 for "
              "Lagrangian ISPH (as issue 4 quotes them), is printed by validation/methods.py.")
STYLES = [dict(color="tab:blue", ls="--", lw=1.4), dict(color="tab:red", ls="-", lw=1.4),
          dict(color="tab:green", ls="-.", lw=1.3), dict(color="tab:purple", ls=":", lw=1.6),
          dict(color="tab:orange", ls="--", lw=1.2), dict(color="tab:brown", ls="-", lw=1.0)]

# Ghia stations that ghia1982/README.md flags as misprinted and does not
# correct; left out of the scoring: (quantity, Re) -> stations.
GHIA_EXCLUDED = {("v", 400): (0.9063,)}



def load_references():
    """Reference profiles per Re: {"ghia_u": (y, u), "ghia_v", "fv_u", "fv_v", "fv_p"}.

    The Ghia stations in GHIA_EXCLUDED are moved to "ghia_u_excluded" / "ghia_v_excluded".
    """
    ghia, fv = common.reference_dir("ghia1982"), common.reference_dir("fv")
    gu = common.read_csv(ghia / "u_vertical_centerline.csv")
    gv = common.read_csv(ghia / "v_horizontal_centerline.csv")
    refs = {}
    for re in REYNOLDS:
        r = {"ghia_u": (gu["y"], gu[f"Re{re}"]), "ghia_v": (gv["x"], gv[f"Re{re}"])}
        for q in ("u", "v"):
            bad = GHIA_EXCLUDED.get((q, re), ())
            s, val = r[f"ghia_{q}"]
            keep = ~np.isin(np.round(s, 4), bad)
            r[f"ghia_{q}"] = (s[keep], val[keep])
            r[f"ghia_{q}_excluded"] = (s[~keep], val[~keep])
        fu = common.read_csv(fv / f"cavity_re{re}_u_vertical_centerline.csv")
        fvv = common.read_csv(fv / f"cavity_re{re}_v_horizontal_centerline.csv")
        fp = common.read_csv(fv / f"cavity_re{re}_p_horizontal_centerline.csv")
        r["fv_u"] = (fu["y"], fu["u"])
        r["fv_v"] = (fvv["x"], fvv["v"])
        r["fv_p"] = (fp["x"], fp["p_minus_p_centre"])
        refs[re] = r
    return refs


def read_run(run_dir, suffix=""):
    """Our centreline profiles {"u": (y, u), "v": (x, v), "p": (x, p - p_centre)}.

    suffix: "_t<T>" for the profiles the run wrote at T (output.profile_times), "" for the last ones.
    """
    vert = common.read_profile(run_dir, f"vertical_centerline{suffix}", "y")
    hor = common.read_profile(run_dir, f"horizontal_centerline{suffix}", "x")
    for name, prof, s in (("vertical", vert, "y"), ("horizontal", hor, "x")):
        if len(prof[s]) < 2 or prof[s][0] > 1e-9 or prof[s][-1] < 1 - 1e-9:
            print(f"warning: {run_dir}: {name} centreline does not span 0..1 "
                  f"({len(prof[s])} points)", file=sys.stderr)
    p = hor["p"] - np.interp(0.5, hor["x"], hor["p"])
    return {"u": (vert["y"], vert["u"]), "v": (hor["x"], hor["v"]), "p": (hor["x"], p)}


def errors(profiles, ref):
    """The five l2 errors of one run, keyed like the references."""
    keys = ("ghia_u", "ghia_v", "fv_u", "fv_v", "fv_p")
    return {k: common.l2_relative(*profiles[k[-1]], *ref[k]) for k in keys}


def table(results):
    """Columns and formatted rows of the error table, in case order."""
    columns = ["case", "Re", "distribution", "method", "l2 u Ghia", "paper u", "l2 v Ghia", "paper v", "l2 u FV",
               "l2 v FV", "l2 p FV", "paper p", "particles", "lost", "steps", "t end", "steady", "wall s"]
    rows = []
    for case, res in results.items():
        e, s = res["errors"], res["summary"]
        re, label = CASES[case][:2]
        paper_u, paper_v = PAPER_L2.get(case, (None, None))
        rows.append([case, str(re), label, str(s.get("scheme", {}).get("method", "eisph")),
                     common.fmt(e["ghia_u"], ".4f"), common.fmt(paper_u),
                     common.fmt(e["ghia_v"], ".4f"), common.fmt(paper_v),
                     common.fmt(e["fv_u"], ".4f"), common.fmt(e["fv_v"], ".4f"),
                     common.fmt(e["fv_p"], ".4f"), common.fmt(PAPER_L2_P.get(case)),
                     common.fmt(s.get("particles", {}).get("total")),
                     common.fmt(s.get("particles_lost", {}).get("crossed_wall", 0)), common.fmt(s.get("steps")),
                     common.fmt(s.get("simulated_time"), ".1f"),
                     common.fmt(s.get("steady")), common.fmt(s.get("wall_seconds"), ".1f")])
    return columns, rows


def plot_velocity(out, re, q, ref, results, group, suffix):
    """u(0.5, y) against y (q = "u") or v(x, 0.5) against x (q = "v") for the cases of one Re and group."""
    s = "y" if q == "u" else "x"
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(*ref[f"fv_{q}"], color="0.45", lw=0.8, zorder=3, label="FV 256 x 256")
    for style, case in zip(STYLES, group):
        ax.plot(*results[case]["profiles"][q], **style, label=f"eisph {CASES[case][1]}")
    ax.plot(*ref[f"ghia_{q}"], "o", mfc="none", mec="k", ms=6, label="Ghia et al. (1982)")
    if ref[f"ghia_{q}_excluded"][0].size:
        ax.plot(*ref[f"ghia_{q}_excluded"], "x", color="0.4", ms=6, label="Ghia, misprint (not scored)")
    return common.save_plot(fig, ax, out / f"cavity_re{re}_{q}{suffix}.png", s, "u(0.5, y)" if q == "u" else "v(x, 0.5)",
                            f"Lid-driven cavity, Re = {re}: {q} on the "
                            f"{'vertical' if q == 'u' else 'horizontal'} centreline", legend=True)


def plot_pressure(out, refs, results, group, suffix):
    """p(x, 0.5) - p(0.5, 0.5) against x for the cases of a group, with the FV reference."""
    fig, ax = plt.subplots(figsize=(6.5, 5))
    colours = dict(zip(REYNOLDS, ("tab:blue", "tab:green", "tab:red")))
    for re in REYNOLDS:
        runs = [c for c in group if CASES[c][0] == re]
        if not runs:
            continue
        ax.plot(*refs[re]["fv_p"], color="0.3", lw=0.8, zorder=3, label=f"FV 256 x 256, Re = {re}")
        for style, case in zip(STYLES, runs):
            colour = colours[re] if not suffix else style["color"]
            ax.plot(*results[case]["profiles"]["p"], color=colour, ls=style["ls"], lw=1.3,
                    label=f"eisph Re = {re}, {CASES[case][1]}")
    return common.save_plot(fig, ax, out / f"cavity_p_centerline{suffix}.png", "x",
                            r"$(p(x, 0.5) - p(0.5, 0.5)) / \rho U^2$",
                            "Lid-driven cavity: pressure on the horizontal centreline")


# The figures: one set per group of cases compared with each other.
UNIFORM = [f"re{re}_n{n}" for re in REYNOLDS for n in RESOLUTIONS]
NONUNIFORM = ["re1000_n60", "re1000_n110", "re1000_nonuniform_coarse", "re1000_nonuniform_fine",
              "re1000_nonuniform_coarse_plain"]                                                  # Fig. 11
GROUPS = {"": UNIFORM, "_nonuniform": NONUNIFORM}  # figure-name suffix -> cases


def main(argv=None):
    args, cases = common.parse_arguments(__doc__, CASES, argv)
    refs = load_references()

    case_files = {case: (f"cavity/{file}", case_sets) for case, (_, _, file, case_sets) in CASES.items()}
    runs, failed = common.collect_runs(args, cases, case_files, read_run)
    results = {case: dict(summary=summary, profiles=profiles, errors=errors(profiles, refs[CASES[case][0]]))
               for case, (summary, profiles) in runs.items()}

    if not results:
        return common.no_results("cavity")

    columns, rows = table(results)
    title = "Lid-driven cavity: relative l2 errors of the centreline profiles"
    notes = ["paper u, paper v: the paper's (Eulerian ISPH) l2 against Ghia; '-' where it gives none.", PAPER_NOTE,
             "lost: fluid particles that crossed a wall (Lagrangian methods). t end: the simulated time reached; "
             "steady: whether the steady tolerance was met before the case's end time."]
    notes += [f"Ghia {q} at Re = {re}, x = {', '.join(map(str, st))}: misprinted in the paper "
              "(ghia1982/README.md), left out." for (q, re), st in GHIA_EXCLUDED.items()]
    out = args.out
    written = common.report_table(out / "cavity_errors", title, columns, rows, notes)
    for suffix, group in GROUPS.items():
        have = [c for c in group if c in results]
        if len(have) < (1 if not suffix else 2):
            continue
        for re in REYNOLDS:
            of_re = [c for c in have if CASES[c][0] == re]
            if of_re:
                written += [plot_velocity(out, re, q, refs[re], results, of_re, suffix) for q in ("u", "v")]
        written.append(plot_pressure(out, refs, results, have, suffix))
    return common.report_written(written, failed)


if __name__ == "__main__":
    sys.exit(main())
