#!/usr/bin/python3
"""Duct: mass conservation measured on the particles of a run's last snapshot.

    /usr/bin/python3 validation/duct_flux.py RUN_DIR [RUN_DIR ...]

For each run directory (an `eisph run cases/duct/uniform.toml` output):

  column flux   Q(x_i): trapezoid rule of u over the lattice column x = x_i
                (its fluid / inlet / outlet particles, closed by u = 0 at the
                lower wall y_w(x_i) and at the upper wall y = D), over U D
  sum u V/dx    the plain column sum sum_a u_a V_a / dx over the same column
  profile       the trapezoid integral of the MLS profile lines x3D, x4D, x10D
                (profiles/*.csv, in-fluid points), over U D
  divergence    for the fluid particles between two sections (particles on a
                section weighted 1/2), in units of U D:
                  dQ          Q(x2) - Q(x1), the net outflow of the region
                              through its two sections
                  V D u       sum V (D u): the solver's divergence (difference
                              form, eq. 17, plain kernel gradient), what the
                              stabilised projection drives to tau/rho Q p
                  V D_c u     the same with the Bonet-Lok corrected gradient
                              (exact for linear fields)
                  near        the part of the sum from the particles within
                              2 dx of the lower wall
The kernel is eisph's quartic (h = 1.2 dx, support 2.5 h); the pairs are
rebuilt from the snapshot over all particles (dummies included, with the
velocities their wall rule gave them).
"""

import sys
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, str(Path(__file__).resolve().parent))
import common  # noqa: E402

D, U = 0.1, 0.3
H_OVER_DX = 1.2
SECTIONS = [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 6, 7, 8, 9, 9.5]  # x / D


def lower_wall(x):
    x = np.asarray(x, float)
    return np.where(np.abs(x - 3 * D) <= D, 0.25 * D * (1 + np.cos(2 * np.pi * (x - 3 * D) / (2 * D))), 0.0)


def dwdr(r, h):
    """dW/dr of the quartic kernel (kernel/quartic_kernel.hpp)."""
    q = r / h
    alpha = 96.0 / (1199.0 * np.pi * h * h)
    d = -4 * np.clip(2.5 - q, 0, None) ** 3 + 20 * np.clip(1.5 - q, 0, None) ** 3 - 40 * np.clip(0.5 - q, 0, None) ** 3
    return alpha / h * d


def pairs(snap, dx):
    h = H_OVER_DX * dx
    pts = np.column_stack([snap["x"], snap["y"]])
    ij = cKDTree(pts).query_pairs(2.5 * h * (1 - 1e-12), output_type="ndarray")
    a = np.concatenate([ij[:, 0], ij[:, 1]])
    b = np.concatenate([ij[:, 1], ij[:, 0]])
    rx, ry = snap["x"][a] - snap["x"][b], snap["y"][a] - snap["y"][b]
    r = np.hypot(rx, ry)
    f = dwdr(r, h) / r
    return a, b, rx, ry, f * rx, f * ry  # grad_a W_ab


def divergences(snap, dx):
    n = len(snap["x"])
    a, b, rx, ry, gx, gy = pairs(snap, dx)
    V, u, v = snap["volume"], snap["u"], snap["v"]
    du, dv = u[b] - u[a], v[b] - v[a]
    div = np.bincount(a, V[b] * (du * gx + dv * gy), n)
    # Bonet-Lok: M = sum_b V_b grad_a W_ab (x) (x_b - x_a), g' = M^-1 g
    mxx = np.bincount(a, -V[b] * gx * rx, n)
    mxy = np.bincount(a, -V[b] * gx * ry, n)
    myx = np.bincount(a, -V[b] * gy * rx, n)
    myy = np.bincount(a, -V[b] * gy * ry, n)
    det = mxx * myy - mxy * myx
    det[det == 0] = np.nan
    lxx, lxy, lyx, lyy = myy / det, -mxy / det, -myx / det, mxx / det
    cgx = lxx[a] * gx + lxy[a] * gy
    cgy = lyx[a] * gx + lyy[a] * gy
    divc = np.bincount(a, V[b] * (du * cgx + dv * cgy), n)
    return div, divc


def column_flux(snap, dx, xc):
    k = snap["kind"]
    kinds = [common.PARTICLE_KINDS[s] for s in ("fluid", "inlet", "outlet")]
    sel = np.isin(k, kinds) & (np.abs(snap["x"] - xc) < 1e-3 * dx)
    y, u = snap["y"][sel], snap["u"][sel]
    o = np.argsort(y)
    y, u = y[o], u[o]
    yw = float(lower_wall(xc))
    yy = np.concatenate([[yw], y, [D]])
    uu = np.concatenate([[0.0], u, [0.0]])
    trap = float(np.trapz(uu, yy))
    plain = float(np.sum(u * snap["volume"][sel][o]) / dx)
    return trap, plain, len(y), (y[0] - yw) / dx if len(y) else np.nan


def profile_flux(run_dir, name):
    p = common.read_profile(run_dir, name, "y", fluid_only=True)
    return float(np.trapz(p["u"], p["y"]))


def analyse(run_dir):
    snap = common.read_last_snapshot(run_dir)
    dx = common.snapshot_spacing(snap)
    s = common.read_summary(run_dir)
    mb = s.get("mass_balance", {})
    print(f"== {run_dir}  (t = {snap['time']:g}, dx = {dx:g}; inflow {mb.get('inflow', np.nan) / (U * D):.5f}, "
          f"outflow {mb.get('outflow', np.nan) / (U * D):.5f} U D)")
    print(f"{'x/D':>6} {'Q trap':>8} {'sum uV/dx':>9} {'nodes':>5} {'gap/dx':>6}")
    nx = int(round(1.0 / dx))
    Q = {}
    for i in range(0, nx + 1):
        xc = i * dx
        t, pl, m, gap = column_flux(snap, dx, xc)
        Q[i] = t
        xd = xc / D
        if abs(xd * 4 - round(xd * 4)) < 1e-9 or i in (1, nx - 1):
            print(f"{xd:6.2f} {t / (U * D):8.5f} {pl / (U * D):9.5f} {m:5d} {gap:6.3f}")
    for name, xd in (("x3D", 3), ("x4D", 4), ("x10D", 10)):
        try:
            print(f"profile {name}: trapezoid of the MLS line {profile_flux(run_dir, name) / (U * D):.5f} U D"
                  f" (column {Q[int(round(xd * D / dx))] / (U * D):.5f})")
        except FileNotFoundError:
            pass
    div, divc = divergences(snap, dx)
    k, x, y, V = snap["kind"], snap["x"], snap["y"], snap["volume"]
    fluid = k == common.PARTICLE_KINDS["fluid"]
    near = fluid & (y - lower_wall(x) < 2 * dx + 1e-9)
    print(f"whole fluid: sum V D u {np.nansum(V[fluid] * div[fluid]) / (U * D):+.5f}, "
          f"sum V D_c u {np.nansum(V[fluid] * divc[fluid]) / (U * D):+.5f} U D")
    print(f"{'region x/D':>12} {'dQ':>9} {'V D u':>9} {'near':>9} {'V D_c u':>9} {'near':>9}")
    cols = [int(round(xs * D / dx)) for xs in [0] + SECTIONS + [10]]
    for i1, i2 in zip(cols[:-1], cols[1:]):
        w = np.where((x > i1 * dx + 1e-3 * dx) & (x < i2 * dx - 1e-3 * dx), 1.0, 0.0)
        w[(np.abs(x - i1 * dx) < 1e-3 * dx) | (np.abs(x - i2 * dx) < 1e-3 * dx)] = 0.5
        w *= fluid
        sn = lambda f, m: np.nansum((w * V * f)[m]) / (U * D)  # noqa: E731
        print(f"{i1 * dx / D:5.2f}-{i2 * dx / D:5.2f} {(Q[i2] - Q[i1]) / (U * D):+9.5f} {sn(div, fluid):+9.5f} "
              f"{sn(div, near):+9.5f} {sn(divc, fluid):+9.5f} {sn(divc, near):+9.5f}")


if __name__ == "__main__":
    for d in sys.argv[1:] or ["out/duct_uniform"]:
        analyse(d)
