#!/usr/bin/env bash
# Reads the ensemble velocity PDFs of a results directory's summary.h5 and prints, per u*,
# the share of samples in the bin holding v_x = 0 and the speeds below which 50, 90 and 99 %
# of the in-range samples lie (bin centres, l0/t0). docs/results.md quotes it.
#
#   scripts/pdf-quantiles.sh results/parabolic parabolic
#
# Needs h5dump (Debian: apt-get install hdf5-tools) and python3.
set -euo pipefail
dir=${1:?usage: pdf-quantiles.sh DIR PROFILE}
profile=${2:?usage: pdf-quantiles.sh DIR PROFILE}
command -v h5dump >/dev/null || { echo "pdf-quantiles: h5dump not found (apt-get install hdf5-tools)" >&2; exit 1; }
data() { h5dump -d "/ensemble/$profile/$1" -y -w 0 "$dir/summary.h5"; }
python3 - <(data u_star) <(data pdf_edges) <(data pdf) <<'PY'
import re, sys
def numbers(path):
    text = open(path).read()
    body = text[text.index("DATA {") + 6:]
    return [float(x) for x in re.findall(r"[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?", body[: body.index("}")])]
u, edges, pdf = (numbers(p) for p in sys.argv[1:4])
bins = len(edges) - 1
centres = [(a + b) / 2 for a, b in zip(edges, edges[1:])]
zero = next(k for k in range(bins) if edges[k] <= 0 < edges[k + 1])
print(f"{'u*':>6} {'at rest':>8} {'50 %':>7} {'90 %':>7} {'99 %':>7}")
for k, us in enumerate(u):
    row = pdf[k * bins:(k + 1) * bins]
    total = sum(row)
    cuts = []
    for q in (0.5, 0.9, 0.99):
        acc = 0.0
        for b, x in enumerate(row):
            acc += x
            if acc >= q * total:
                cuts.append(centres[b])
                break
    print(f"{us:>6g} {row[zero] / total:>8.3f} " + " ".join(f"{c:>7g}" for c in cuts))
PY
