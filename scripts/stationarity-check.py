#!/usr/bin/env python3
"""The stationarity test's false-alarm rate or power, and the per-run errors against the seed
scatter, per (ensemble, u*) point of an aggregated sweep (summary.h5, README layout).

    python3 scripts/stationarity-check.py DIR [DIR ...]

Per point: the seeds, how many the test calls drifting (|z| > the threshold) with the
binomial (Wilson 68 %) interval of the rate, Stouffer's Z over the seeds, the seed
standard deviation of q_sat with its uncertainty (sd / sqrt(2 (n - 1))), and the ratios
of the mean per-run batch-means error (`q_sat_stderr`) and of the mean IAT error
(`q_sat_err_iat`) to it, each with the uncertainty the seed sd carries. Reads only;
needs python3 with h5py and numpy. Used by BENCHMARKS.md, *Stationarity test*.
"""
import sys

import h5py
import numpy as np


def text(v):
    return v.decode() if isinstance(v, bytes) else v


def wilson(k, n, z=1.0):
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return c - h, c + h


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for root in sys.argv[1:]:
        with h5py.File(f"{root}/summary.h5", "r") as f:
            thr = f.attrs["stationarity_z_threshold"]
            j = f["jobs"]
            ens = [text(e) for e in j["ensemble"][:]]
            u = j["u_star"][:]
            q = j["q_sat"][:]
            se = j["q_sat_stderr"][:]
            iat = j["q_sat_err_iat"][:]
            tau = j["tau_int"][:]
            z = j["stationarity_z"][:]
            print(f"{root} (threshold |z| > {thr})")
            for e, us in sorted(set(zip(ens, u))):
                m = np.array([a == e and b == us for a, b in zip(ens, u)])
                n = int(m.sum())
                zs = z[m]
                k = int((np.abs(zs) > thr).sum())
                lo, hi = wilson(k, n)
                sd = q[m].std(ddof=1)
                sd_err = sd / np.sqrt(2 * (n - 1))
                r_bm = se[m].mean() / sd
                r_iat = iat[m].mean() / sd
                print(
                    f"  {e} u*={us:g}: {n} seeds, drifting {k}/{n} = {k / n:.3f} "
                    f"(68 % {lo:.3f}-{hi:.3f}); mean z {zs.mean():+.2f}, sd z {zs.std(ddof=1):.2f}, "
                    f"Z = {zs.sum() / np.sqrt(n):+.2f}; q_sat {q[m].mean():.4g}, seed sd {sd:.3g} +- {sd_err:.2g}; "
                    f"mean batch-means err / sd = {r_bm:.2f} +- {r_bm * sd_err / sd:.2f}; "
                    f"mean IAT err / sd = {r_iat:.2f} +- {r_iat * sd_err / sd:.2f}; "
                    f"tau_int {np.median(tau[m]):.2f} t0 (median)"
                )
                for t in (2.0, 2.5):
                    kt = int((np.abs(zs) > t).sum())
                    a, b = wilson(kt, n)
                    print(f"    at |z| > {t}: {kt}/{n} = {kt / n:.3f} (68 % {a:.3f}-{b:.3f})")


if __name__ == "__main__":
    main()
