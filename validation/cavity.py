#!/usr/bin/python3
"""Lid-driven cavity validation (cases.md, case 1; the paper's Tables 1-2, Figs. 3-6).

For each case cases/cavity/re{100,400,1000}_n{60,110}.toml, reads the run in
<out>/<case>/ (running `eisph` first with --run or --rerun) and computes the
relative l2 errors of the centreline profiles

    u(0.5, y) and v(x, 0.5)  against Ghia, Ghia & Shin (1982), at its 17 stations,
    u, v and p(x, 0.5) - p(0.5, 0.5)  against the 256 x 256 finite-volume solution,

prints them in a table with the paper's published values, writes the table to
<out>/cavity_errors.{csv,md} and draws the profiles to <out>/cavity_*.png.

Run with Debian's interpreter:  /usr/bin/python3 validation/cavity.py [--run]
"""

import argparse
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import common  # noqa: E402

REYNOLDS = (100, 400, 1000)
RESOLUTIONS = (60, 110)
CASES = {f"re{re}_n{n}": (re, n) for re in REYNOLDS for n in RESOLUTIONS}

# The paper's (Eulerian ISPH) l2 errors against Ghia, (Re, N) -> (u, v).
PAPER_L2 = {(1000, 110): (0.169, 0.230), (1000, 60): (0.189, 0.325)}

# Ghia stations that ghia1982/README.md flags as misprinted and does not
# correct; left out of the scoring: (quantity, Re) -> stations.
GHIA_EXCLUDED = {("v", 400): (0.9063,)}

STYLE = {60: dict(color="tab:blue", ls="--", lw=1.4), 110: dict(color="tab:red", ls="-", lw=1.4)}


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


def read_run(run_dir):
    """Our centreline profiles {"u": (y, u), "v": (x, v), "p": (x, p - p_centre)}."""
    vert = common.read_profile(run_dir, "vertical_centerline", "y")
    hor = common.read_profile(run_dir, "horizontal_centerline", "x")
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
    columns = ["Re", "N", "l2 u Ghia", "paper u", "l2 v Ghia", "paper v", "l2 u FV", "l2 v FV",
               "l2 p FV", "particles", "steps", "steady", "wall s"]
    rows = []
    for (re, n), res in sorted(results.items()):
        e, s = res["errors"], res["summary"]
        paper_u, paper_v = PAPER_L2.get((re, n), (None, None))
        rows.append([str(re), str(n),
                     common.fmt(e["ghia_u"], ".4f"), common.fmt(paper_u),
                     common.fmt(e["ghia_v"], ".4f"), common.fmt(paper_v),
                     common.fmt(e["fv_u"], ".4f"), common.fmt(e["fv_v"], ".4f"),
                     common.fmt(e["fv_p"], ".4f"),
                     common.fmt(s.get("particles", {}).get("total")), common.fmt(s.get("steps")),
                     common.fmt(s.get("steady")), common.fmt(s.get("wall_seconds"), ".1f")])
    return columns, rows


def plot_velocity(out, re, q, ref, results):
    """u(0.5, y) against y (q = "u") or v(x, 0.5) against x (q = "v") for one Re."""
    s = "y" if q == "u" else "x"
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(*ref[f"fv_{q}"], color="0.45", lw=0.8, zorder=3, label="FV 256 x 256")
    for n in RESOLUTIONS:
        if (re, n) in results:
            ax.plot(*results[(re, n)]["profiles"][q], **STYLE[n], label=f"eisph N = {n}")
    ax.plot(*ref[f"ghia_{q}"], "o", mfc="none", mec="k", ms=6, label="Ghia et al. (1982)")
    if ref[f"ghia_{q}_excluded"][0].size:
        ax.plot(*ref[f"ghia_{q}_excluded"], "x", color="0.4", ms=6, label="Ghia, misprint (not scored)")
    ax.set_xlabel(s)
    ax.set_ylabel("u(0.5, y)" if q == "u" else "v(x, 0.5)")
    ax.set_title(f"Lid-driven cavity, Re = {re}: {q} on the {'vertical' if q == 'u' else 'horizontal'} centreline")
    ax.grid(alpha=0.3)
    ax.legend()
    path = out / f"cavity_re{re}_{q}.png"
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def plot_pressure(out, refs, results):
    """p(x, 0.5) - p(0.5, 0.5) against x for every Re, with the FV reference."""
    fig, ax = plt.subplots(figsize=(6.5, 5))
    colours = dict(zip(REYNOLDS, ("tab:blue", "tab:green", "tab:red")))
    fv_labelled = False
    for re in REYNOLDS:
        runs = [n for n in RESOLUTIONS if (re, n) in results]
        if not runs:
            continue
        ax.plot(*refs[re]["fv_p"], color="0.3", lw=0.8, zorder=3,
                label=None if fv_labelled else "FV 256 x 256")
        fv_labelled = True
        for n in runs:
            ax.plot(*results[(re, n)]["profiles"]["p"], color=colours[re],
                    ls=STYLE[n]["ls"], lw=1.3, label=f"eisph Re = {re}, N = {n}")
    ax.set_xlabel("x")
    ax.set_ylabel(r"$(p(x, 0.5) - p(0.5, 0.5)) / \rho U^2$")
    ax.set_title("Lid-driven cavity: pressure on the horizontal centreline")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    path = out / "cavity_p_centerline.png"
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    common.add_common_arguments(parser, CASES)
    args = parser.parse_args(argv)
    cases = common.parse_cases(parser, args.cases, CASES)
    refs = load_references()

    results, failed = {}, False
    for case in cases:
        re, n = CASES[case]
        case_file = common.REPO_ROOT / "cases" / "cavity" / f"{case}.toml"
        run_dir, run_failed = common.obtain_run(args, case, case_file)
        failed |= run_failed
        if run_dir is None:
            continue
        try:
            summary = common.read_summary(run_dir)
            profiles = read_run(run_dir)
        except (OSError, ValueError, KeyError) as e:
            print(f"skip {case}: cannot read results in {run_dir}: {e}", file=sys.stderr)
            continue
        results[(re, n)] = dict(summary=summary, profiles=profiles, errors=errors(profiles, refs[re]))

    if not results:
        print("error: no cavity case could be evaluated", file=sys.stderr)
        return 1

    columns, rows = table(results)
    title = "Lid-driven cavity: relative l2 errors of the centreline profiles"
    print(f"\n{title}\n")
    print(common.format_table(columns, rows))
    notes = ["paper u, paper v: the paper's (Eulerian ISPH) l2 against Ghia; '-' where it gives none."]
    notes += [f"Ghia {q} at Re = {re}, x = {', '.join(map(str, st))}: misprinted in the paper "
              "(ghia1982/README.md), left out." for (q, re), st in GHIA_EXCLUDED.items()]
    print("\n" + "\n".join(notes))

    out = args.out
    written = list(common.write_table(out / "cavity_errors", columns, rows, title=f"# {title}", notes=notes))
    for re in REYNOLDS:
        if any(k[0] == re for k in results):
            written += [plot_velocity(out, re, q, refs[re], results) for q in ("u", "v")]
    written.append(plot_pressure(out, refs, results))
    print("\nwrote " + "\n      ".join(str(p) for p in written))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
