#!/usr/bin/python3
"""Run every validation script in validation/, passing all options through.

A validation script is a validation/*.py that takes the common options of
common.py (--run, --rerun, --out, --cases, --eisph, --set: it calls
common.parse_arguments or common.add_common_arguments); the tools with their
own command lines (duct_flux.py, duct_foam.py, mpi_cases.py, ...) are not run.
Each is run in turn with this interpreter and the same command-line options, e.g.

    /usr/bin/python3 validation/run_all.py --run --set time.courant=0.2

Exits non-zero if any script did.  --list prints the scripts and exits.
"""

import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
NOT_SCRIPTS = {"common.py", "run_all.py"}


def takes_common_options(path):
    text = path.read_text()
    return "common.parse_arguments(" in text or "common.add_common_arguments(" in text


def scripts():
    """The validation scripts, in name order."""
    return sorted(p for p in HERE.glob("*.py")
                  if p.name not in NOT_SCRIPTS and not p.name.startswith("_") and takes_common_options(p))


def main(argv):
    if argv[:1] in (["-h"], ["--help"]):
        print(__doc__.strip())
        return 0
    if argv[:1] == ["--list"]:
        print("\n".join(p.name for p in scripts()))
        return 0
    failed = []
    for script in scripts():
        print(f"\n=== {script.name} ===", flush=True)
        if subprocess.call([sys.executable, str(script), *argv]) != 0:
            failed.append(script.name)
    if failed:
        print(f"\nfailed: {', '.join(failed)}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
