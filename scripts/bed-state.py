#!/usr/bin/env python3
"""Why one run's error is short of the seed scatter: each aged bed holds its own q.

    python3 scripts/bed-state.py DIR PROFILE U_STAR FROM

For each job of DIR/jobs/*.h5 (README layout) at PROFILE and U_STAR: its mean q (`flux/q`)
over the samples after FROM t0, the error of that mean from q's integrated autocorrelation
time (Sokal window c = 4, as sediment_core::stationarity; no detrending), the mean bed
surface y_s (`regimes/bed_surface`) over the same samples, and the window means of q over
the thirds of (FROM, t_end] (a bed that holds its q holds it in every third). Then the seed
scatter of the means against the mean per-run error, and the correlation of q with y_s and
the least-squares slope dq/dy_s. Reads only; needs python3 with h5py and numpy. Used by
docs/notes/stationarity.md, *Why one run's error is short of the seed scatter*.
"""
import glob
import sys

import h5py
import numpy as np


def text(v):
    return v.decode() if isinstance(v, bytes) else v


def iat_error(x, c=4.0):
    """Error of the mean of x from tau_int, Sokal's window M >= c tau(M)."""
    n = len(x)
    r = x - x.mean()
    g0 = np.dot(r, r) / n
    tau = 0.5
    for t in range(1, n // 4):
        tau += np.dot(r[: n - t], r[t:]) / (n - t) / g0
        if t >= c * tau:
            break
    return np.sqrt(2 * tau * g0 / n)


def main():
    d, profile, u_star, start = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    rows = []
    for path in sorted(glob.glob(f"{d}/jobs/*.h5")):
        with h5py.File(path, "r") as f:
            if text(f.attrs["profile"]) != profile or float(f.attrs["u_star"]) != u_star:
                continue
            t, q = f["flux/t"][:], f["flux/q"][:]
            ys = f["regimes/bed_surface"][:]
            m = t > start
            thirds = [x.mean() for x in np.array_split(q[m], 3)]
            rows.append((int(f.attrs["seed_index"]), q[m].mean(), iat_error(q[m]), ys[m].mean(), thirds))
    rows.sort()
    for s, qm, e, y, th in rows:
        print(f"seed {s}: q = {qm:8.3f} +- {e:.3f} (tau_int), y_s = {y:.4f}, thirds " + " ".join(f"{x:.2f}" for x in th))
    q = np.array([r[1] for r in rows])
    e = np.array([r[2] for r in rows])
    y = np.array([r[3] for r in rows])
    sd = q.std(ddof=1)
    print(f"{profile} u* = {u_star} after t = {start}: {len(rows)} seeds, seed sd of q {sd:.3f}, "
          f"mean per-run error {e.mean():.3f} (ratio {e.mean() / sd:.2f})")
    if y.std() > 0:
        slope = np.polyfit(y, q, 1)[0]
        print(f"corr(q, y_s) = {np.corrcoef(q, y)[0, 1]:+.2f}, dq/dy_s = {slope:.1f} l0/t0^2 per l0, "
              f"y_s spread (sd) {y.std(ddof=1):.4f} l0")


main()
