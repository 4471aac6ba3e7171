#!/usr/bin/env bash
# Compares the job files of two results directories bit for bit, provenance attributes
# (git_commit, wall_seconds) aside. Used for issue #14: the quick sweep before and after a
# refactor must give identical job files.
#   scripts/compare-job-files.sh /work/baseline-quick results/quick [--ignore params_hash]
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: $0 DIR_A DIR_B [--ignore ATTR ...]" >&2; exit 2; }
cargo run --quiet --release -p sweep --example compare_job_files -- "$@"
