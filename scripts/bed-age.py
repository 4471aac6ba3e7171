#!/usr/bin/env python3
"""q, segregation and packing by bed age for one point, from fresh runs and their
continuations, with three decay forms fitted to the windows' means (issue #37, item 4).

    python3 scripts/bed-age.py FRESH_DIR PROFILE U_STAR CONT_DIR T0 EDGE0 EDGE1 [EDGE2 ...]

FRESH_DIR/jobs/*.h5 are fresh runs (README layout), of which those of PROFILE and U_STAR
are read (one per seed); CONT_DIR/seed<i>.h5 the runs `sweep single --start-from`
continued from the final bed of the fresh run of seed index i, whose time axis starts at
T0 (the fresh runs' t_end): a sample at t of a continuation is at bed age T0 + t. CONT_DIR
`-`: no continuations, every fresh run is read alone (T0 is then ignored). For each window
(EDGE_i, EDGE_i+1] of bed age: the mean over the seeds read of each seed's mean q (`flux/q`), segregation index
(`segregation/index`) and packing fraction of the bed, phi = sum of grain areas / (width *
bed surface), from `regimes/bed_surface` and `final_state/radius` (all grains, the moving
ones included: a bulk proxy), each with its standard error over the seeds, and how many
seeds move (mean q in the window above 0.01 l0^2/t0). Then the
window means of q, at each window's mean age, are fitted by weighted least squares
(weights 1/sem^2) with exponential q_inf + A exp(-t/T), power A t^-p and logarithmic
a - b ln t (nonlinear parameters by a scan), with chi2 and dof. Reads only; needs python3
with h5py and numpy. Used by docs/notes/bed-age.md. For fresh runs alone, a definition's
`bed_age` section makes `sweep aggregate` compute the same windows (docs/definitions.md);
this script remains for continuations (CONT_DIR).
"""
import glob
import sys

import h5py
import numpy as np


# A seed moves in a window if its mean q there exceeds this (l0^2/t0): five times the
# largest |mean q| of the beds at rest of docs/notes/bed-age.md's aged-bed table (0.002).
MOVING = 0.01


def text(v):
    return v.decode() if isinstance(v, bytes) else v


def point(path):
    with h5py.File(path, "r") as f:
        return text(f.attrs["profile"]), float(f.attrs["u_star"])


def series(path, t_offset):
    with h5py.File(path, "r") as f:
        t = f["flux/t"][:] + t_offset
        q = f["flux/q"][:]
        seg = f["segregation/index"][:]
        ys = f["regimes/bed_surface"][:]
        r = f["final_state/radius"][:]
        width = f["final_state"].attrs["width"]
        phi = np.pi * (r**2).sum() / (width * ys)
        return int(f.attrs["seed_index"]), t, q, seg, phi


def wls_linear(X, y, s):
    w = 1 / s
    beta, *_ = np.linalg.lstsq(X * w[:, None], y * w, rcond=None)
    chi2 = (((X @ beta - y) * w) ** 2).sum()
    cov = np.linalg.inv((X * w[:, None] ** 2).T @ X)
    return beta, np.sqrt(np.diag(cov)), chi2


def scan(make, grid, y, s):
    best = None
    for g in grid:
        beta, err, chi2 = wls_linear(make(g), y, s)
        if best is None or chi2 < best[3]:
            best = (g, beta, err, chi2)
    return best


def main():
    if len(sys.argv) < 9:
        sys.exit(__doc__)
    fresh, profile, u_star = sys.argv[1], sys.argv[2], float(sys.argv[3])
    cont, t0 = sys.argv[4], float(sys.argv[5])
    edges = [float(e) for e in sys.argv[6:]]
    runs = {}
    for p in sorted(glob.glob(f"{fresh}/jobs/*.h5")):
        if point(p) != (profile, u_star):
            continue
        i, t, q, seg, phi = series(p, 0.0)
        runs[i] = [(t, q, seg, phi)]
    if cont == "-":
        seeds = sorted(runs)
        print(f"{profile} u* = {u_star:g}: {len(seeds)} fresh runs: seeds {seeds}")
    else:
        for p in sorted(glob.glob(f"{cont}/seed*.h5")):
            i = int(p.rsplit("seed", 1)[1].split(".")[0])
            _, t, q, seg, phi = series(p, t0)
            runs[i].append((t, q, seg, phi))
        seeds = sorted(i for i in runs if len(runs[i]) == 2)
        print(f"{profile} u* = {u_star:g}: {len(seeds)} seeds with a continuation: {seeds}")
    ages, qm, qs = [], [], []
    for lo, hi in zip(edges, edges[1:]):
        per = {"q": [], "seg": [], "phi": [], "age": []}
        for i in seeds:
            t = np.concatenate([r[0] for r in runs[i]])
            m = (t > lo) & (t <= hi)
            for k, idx in (("q", 1), ("seg", 2), ("phi", 3)):
                v = np.concatenate([r[idx] for r in runs[i]])[m]
                per[k].append(np.nanmean(v))
            per["age"].append(t[m].mean())
        out = []
        for k in ("q", "seg", "phi"):
            v = np.array(per[k])
            out.append((v.mean(), v.std(ddof=1) / np.sqrt(len(v))))
        ages.append(np.mean(per["age"]))
        qm.append(out[0][0])
        qs.append(out[0][1])
        moving = sum(1 for v in per["q"] if v > MOVING)
        print(
            f"  ({lo:g}, {hi:g}] t0: {moving}/{len(seeds)} moving, q = {out[0][0]:.3f} +- {out[0][1]:.3f}, "
            f"segregation {out[1][0]:.3f} +- {out[1][1]:.3f}, phi {out[2][0]:.4f} +- {out[2][1]:.4f}"
        )
    t, y, s = np.array(ages), np.array(qm), np.array(qs)
    dof = len(t) - 3
    g, b, e, c = scan(lambda T: np.column_stack([np.ones_like(t), np.exp(-t / T)]),
                      np.geomspace(5, 5000, 400), y, s)
    print(f"exponential q_inf + A exp(-t/T): q_inf = {b[0]:.3f} +- {e[0]:.3f}, A = {b[1]:.3f}, "
          f"T = {g:.0f} t0; chi2 = {c:.2f} for {dof} dof")
    g, b, e, c = scan(lambda p: np.column_stack([t**-p]), np.linspace(0.0, 2.0, 401), y, s)
    print(f"power A t^-p: A = {b[0]:.3f} +- {e[0]:.3f}, p = {g:.3f}; chi2 = {c:.2f} for {len(t) - 2} dof")
    b, e, c = wls_linear(np.column_stack([np.ones_like(t), -np.log(t)]), y, s)
    print(f"logarithmic a - b ln t: a = {b[0]:.3f} +- {e[0]:.3f}, b = {b[1]:.3f} +- {e[1]:.3f}; "
          f"chi2 = {c:.2f} for {len(t) - 2} dof (q = 0 at t = {np.exp(b[0] / b[1]):.3g} t0)")


if __name__ == "__main__":
    main()
