#!/usr/bin/env python3
"""Mean flux per time window, per seed, of one (profile, u*) point of a sweep's job files.

    python3 scripts/window-q.py DIR PROFILE U_STAR EDGE0 EDGE1 [EDGE2 ...]

For each window (EDGE_i, EDGE_i+1] (t0) the mean of every job's `flux/q` samples at
instants t in it (docs/layout.md, job files), then the mean and standard error over the
jobs (seeds) of that point. Reads only; needs python3 with h5py and numpy
(`apt-get install python3-h5py`). Used by docs/notes/bed-age.md.
"""
import glob
import sys

import h5py
import numpy as np


def text(v):
    return v.decode() if isinstance(v, bytes) else v


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    root, profile, u_star = sys.argv[1], sys.argv[2], float(sys.argv[3])
    edges = [float(e) for e in sys.argv[4:]]
    means = [[] for _ in edges[1:]]
    for path in sorted(glob.glob(f"{root}/jobs/*.h5")):
        with h5py.File(path, "r") as f:
            a = f.attrs
            if text(a["profile"]) != profile or abs(a["u_star"] - u_star) > 1e-12:
                continue
            t, q = f["flux/t"][:], f["flux/q"][:]
        for k, (lo, hi) in enumerate(zip(edges, edges[1:])):
            inside = (t > lo) & (t <= hi)
            if inside.any():
                means[k].append(q[inside].mean())
    for (lo, hi), m in zip(zip(edges, edges[1:]), means):
        m = np.array(m)
        sem = m.std(ddof=1) / np.sqrt(len(m)) if len(m) > 1 else float("nan")
        print(f"{profile} u*={u_star:g} ({lo:g}, {hi:g}] t0: q = {m.mean():.4g} ± {sem:.2g} over {len(m)} seeds")


if __name__ == "__main__":
    main()
