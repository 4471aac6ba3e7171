#!/usr/bin/env python3
"""The hop split's onsets per ensemble of an aggregated sweep (summary.h5, README layout):
by flux (saltation flux = creep flux; 90 % of q) and by number (half; 90 % of the moving
grains), each with its error over the seeds, from the `hop_*_u_star` attributes of
`ensemble/<e>`.

    python3 scripts/onsets.py DIR

Reads only; needs python3 with h5py. Used by docs/notes/onset-saltation-height.md.
"""
import sys

import h5py

KEYS = [
    ("onset by flux", "hop_saltation_onset_u_star"),
    ("90 % by flux", "hop_all_saltating_u_star"),
    ("half by number", "hop_saltation_onset_by_number_u_star"),
    ("90 % by number", "hop_all_saltating_by_number_u_star"),
]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with h5py.File(f"{sys.argv[1]}/summary.h5", "r") as f:
        print("| ensemble | " + " | ".join(k for k, _ in KEYS) + " |")
        for e in sorted(f["ensemble"].keys()):
            a = f["ensemble"][e].attrs
            cells = [f"{a[k]:.3f} ± {a[k + '_err']:.3f}" for _, k in KEYS]
            print(f"| {e} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
