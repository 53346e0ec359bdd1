#!/usr/bin/python3
"""Eigenvalues of A^-1 D~G, the stabilised projection's pressure matrix against
the divergence of its velocity correction (validation/README.md, "Why the
meshes need pressure_stabilisation = 0.5").

Runs build/eisph_pressure_operators (cmake -DEISPH_BUILD_DIAGNOSTICS=ON) on a
case, then with numpy a dense eigen-decomposition (n unknowns: n^3 work,
about 6 min for the 4,055 of the coarse cavity mesh on one core) and prints
how many eigenvalues have a negative real part (modes the correction -G q
moves the wrong way: in the increment's two-level recurrence they have a root
above 1 whatever tau/dt), the extremes, and where the most negative ones peak.

    /usr/bin/python3 validation/diagnostics/pressure_spectrum.py CASE [--set KEY=VALUE ...]
"""
import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import scipy.io

ROOT = Path(__file__).resolve().parent.parent.parent


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--tool", default=str(ROOT / "build" / "eisph_pressure_operators"))
    parser.add_argument("--show", type=int, default=3, help="most negative eigenvalues to locate")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        stem = str(Path(tmp) / "ops")
        subprocess.run([args.tool, args.case, stem, *args.set], check=True)
        A = scipy.io.mmread(stem + "_A.mtx").toarray()
        DG = scipy.io.mmread(stem + "_DG.mtx").toarray()
        pts = np.genfromtxt(stem + "_points.csv", delimiter=",", names=True)
        mean = np.loadtxt(stem + "_mean.csv", ndmin=1)
    n = A.shape[0]
    if mean.size:  # closed domain: A's constant null vector gets eigenvalue 0 (D~G of a constant is 0)
        A = A + np.outer(np.ones(n), mean)
    lam, vec = np.linalg.eig(np.linalg.solve(A, DG))
    re = lam.real
    print(f"{n} unknowns: Re lambda in [{re.min():.4g}, {re.max():.4g}], max |Im| {np.abs(lam.imag).max():.3g}")
    print(f"Re lambda < 0: {(re < -1e-9).sum()} (< -1e-4: {(re < -1e-4).sum()}, < -1e-3: {(re < -1e-3).sum()})")
    for k in np.argsort(re)[:args.show]:
        c = int(np.argmax(np.abs(vec[:, k])))
        print(f"  lambda {lam[k]:.4g}: peaks at ({pts['x'][c]:.3f}, {pts['y'][c]:.3f}), spacing {pts['spacing'][c]:.4g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
