#!/usr/bin/env bash
# Which flux law fits where: refits every law of a finished sweep over a list of u* ranges
# and prints one line per (range, law) with its parameters and chi2_red. Works on a scratch
# copy (summary.h5, sweep.json, job files are only read), so DIR is left as it was.
#
#   scripts/fit-ranges.sh results/log sweeps/log.json "1:3 1:5 1:10 1:30 3:30 5:30 10:30"
#
# Each range is MIN:MAX (inclusive); an empty end is open ("5:" = u* >= 5).
set -euo pipefail
dir=${1:?usage: fit-ranges.sh DIR DEFINITION "MIN:MAX ..."}
def=${2:?definition}
ranges=${3:?ranges}
S=${SWEEP:-target/release/sweep}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cp "$dir/sweep.json" "$scratch/"
ln -s "$(realpath "$dir/jobs")" "$scratch/jobs"
for r in $ranges; do
  lo=${r%%:*}
  hi=${r##*:}
  python3 - "$def" "$scratch/def.json" "$lo" "$hi" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
rng = {}
if sys.argv[3]: rng["u_star_min"] = float(sys.argv[3])
if sys.argv[4]: rng["u_star_max"] = float(sys.argv[4])
laws = ["quadratic", "quadratic_shifted", "cubic", "bagnold", "power"]
d["fits"] = {law: rng for law in laws}
for g in d["profiles"].values():
    g.pop("fits", None)
json.dump(d, open(sys.argv[2], "w"))
PY
  "$S" prepare "$scratch/def.json" --out "$scratch" --extend > /dev/null
  echo "== u* in [$lo, $hi]"
  "$S" aggregate "$scratch" | sed -n '/^fits/,/^$/p' | grep -v '^fits' | grep -v "^$" | grep -v "^wrote" || true
done
