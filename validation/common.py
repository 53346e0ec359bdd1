"""Shared parts of the validation scripts.

Finding the repository and the shared reference data, running ``eisph``,
reading its run summary and line profiles, the relative l2 error norm of
cases.md, and printing / writing result tables.  Each validation script
(cavity.py, later couette.py, duct.py, cylinder.py) builds on these.
"""

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO_ROOT = Path(__file__).resolve().parent.parent
"""The repository root: the parent of validation/."""


def shared_dir():
    """Directory of shared data: $EISPH_SHARED, else <repo>/../shared."""
    env = os.environ.get("EISPH_SHARED")
    return Path(env).expanduser().resolve() if env else (REPO_ROOT.parent / "shared").resolve()


def reference_dir(name):
    """A reference data set under shared/reference/ (e.g. "ghia1982", "fv")."""
    path = shared_dir() / "reference" / name
    if not path.is_dir():
        sys.exit(f"error: reference data {path} not found (set EISPH_SHARED to the shared/ directory)")
    return path


def read_csv(path):
    """Read a CSV file with a header line into {column: float array}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], [r for r in rows[1:] if r]
    data = np.array(body, dtype=float).reshape(len(body), len(header))
    return {name.strip(): data[:, i] for i, name in enumerate(header)}


def read_summary(run_dir):
    """The run summary DIR/summary.json as a dict."""
    with open(Path(run_dir) / "summary.json") as f:
        return json.load(f)


def read_profile(run_dir, name, along):
    """A line profile DIR/profiles/<name>.csv (header x,y,u,v,p).

    Returns {column: array} sorted by the coordinate `along` ("x" or "y"),
    so it can be passed to numpy.interp.
    """
    path = Path(run_dir) / "profiles" / f"{name}.csv"
    prof = read_csv(path)
    missing = {"x", "y", "u", "v", "p"} - prof.keys()
    if missing:
        raise ValueError(f"{path}: missing columns {sorted(missing)}")
    order = np.argsort(prof[along], kind="stable")
    return {k: v[order] for k, v in prof.items()}


def l2_relative(coord, values, ref_coord, ref_values):
    """Relative l2 error of a profile against a reference (cases.md).

    The profile (coord, values) is linearly interpolated to the reference
    stations, then l2 = sqrt(sum (X - X_ref)^2 / sum X_ref^2).
    """
    x = np.interp(ref_coord, coord, values)
    return float(np.sqrt(np.sum((x - ref_values) ** 2) / np.sum(ref_values ** 2)))


def add_common_arguments(parser, default_cases):
    """The options every validation script takes."""
    parser.add_argument("--out", type=Path, default=REPO_ROOT / "validation" / "out",
                        help="results directory: one sub-directory per case, plus tables and plots "
                             "(default: validation/out)")
    parser.add_argument("--cases", default=",".join(default_cases),
                        help="comma-separated case names (default: %(default)s)")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--run", action="store_true",
                      help="run the solver for cases that have no results yet")
    mode.add_argument("--rerun", action="store_true",
                      help="run the solver for every case, replacing existing results")
    parser.add_argument("--eisph", type=Path, default=REPO_ROOT / "build" / "eisph",
                        help="solver executable (default: build/eisph)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="case-file override passed through to 'eisph run' (repeatable)")


def parse_cases(parser, text, known):
    """Split --cases and check every name is known (else a usage error)."""
    names = [c.strip() for c in text.split(",") if c.strip()]
    unknown = [c for c in names if c not in known]
    if unknown or not names:
        parser.error(f"unknown case(s) {', '.join(unknown)}; known: {', '.join(known)}")
    return names


def run_eisph(eisph, case_file, out_dir, sets=()):
    """Run `eisph run CASE --out DIR [--set K=V ...]`, streaming its output.

    stdout is echoed and also saved to <out>/../logs/<case>.log; stderr (the
    live progress bar) goes straight to the terminal.  Returns True on success.
    """
    if not Path(eisph).is_file():
        print(f"error: solver {eisph} not found (build it: cmake -B build && cmake --build build, "
              "or pass --eisph)", file=sys.stderr)
        return False
    if not Path(case_file).is_file():
        print(f"error: case file {case_file} not found", file=sys.stderr)
        return False
    # A stale summary must not pass for the result of a run that fails.
    (Path(out_dir) / "summary.json").unlink(missing_ok=True)
    cmd = [str(eisph), "run", str(case_file), "--out", str(out_dir)]
    for kv in sets:
        cmd += ["--set", kv]
    log_path = Path(out_dir).parent / "logs" / f"{Path(out_dir).name}.log"
    log_path.parent.mkdir(parents=True, exist_ok=True)
    print("$ " + " ".join(cmd), flush=True)
    try:
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE)
    except OSError as e:
        print(f"error: cannot run {eisph}: {e}", file=sys.stderr)
        return False
    with open(log_path, "wb") as log:
        while chunk := os.read(proc.stdout.fileno(), 65536):
            sys.stdout.buffer.write(chunk)
            sys.stdout.buffer.flush()
            log.write(chunk)
    rc = proc.wait()
    if rc != 0:
        print(f"error: {' '.join(cmd)} exited with status {rc} (log: {log_path})", file=sys.stderr)
    return rc == 0


def obtain_run(args, case, case_file):
    """Results directory of a case, running the solver if asked to.

    Returns (run_dir or None, failed): None with failed=False means the
    results are missing and --run was not given (a hint is printed).
    """
    run_dir = Path(args.out) / case
    have = (run_dir / "summary.json").is_file()
    if args.rerun or (args.run and not have):
        if not run_eisph(args.eisph, case_file, run_dir, args.set):
            return None, True
        if not (run_dir / "summary.json").is_file():
            print(f"error: {run_dir}/summary.json not written by the run", file=sys.stderr)
            return None, True
    elif not have:
        print(f"skip {case}: no {run_dir}/summary.json; produce it with --run, or with\n"
              f"    {args.eisph} run {case_file} --out {run_dir}", file=sys.stderr)
        return None, False
    return run_dir, False


def fmt(value, spec=".3f"):
    """Format a table cell: '-' for None, yes/no for bools, `spec` for floats."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return format(value, spec)
    return str(value)


def format_table(columns, rows):
    """Plain-text table: columns is a list of headers, rows lists of cells (str)."""
    widths = [max(len(c), *(len(r[i]) for r in rows)) for i, c in enumerate(columns)]
    line = lambda cells: "  ".join(c.rjust(w) for c, w in zip(cells, widths))
    return "\n".join([line(columns), line(["-" * w for w in widths])] + [line(r) for r in rows])


def write_table(path_stem, columns, rows, title="", notes=()):
    """Write a table as <stem>.csv and <stem>.md (with title and notes); returns the two paths."""
    stem = Path(path_stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    csv_path, md_path = stem.with_suffix(".csv"), stem.with_suffix(".md")
    with open(csv_path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        writer.writerows(rows)
    with open(md_path, "w") as f:
        if title:
            f.write(f"{title}\n\n")
        f.write("| " + " | ".join(columns) + " |\n")
        f.write("|" + "|".join("---" for _ in columns) + "|\n")
        for r in rows:
            f.write("| " + " | ".join(r) + " |\n")
        for note in notes:
            f.write(f"\n{note}\n")
    return csv_path, md_path
