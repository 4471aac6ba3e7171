#!/usr/bin/env bash
# The whole test suite on a fresh machine: install what is missing (HDF5 for the sweep
# crate; munge and Slurm for the cluster integration test, which starts its own one-node
# cluster), then every test of the workspace. Long stress forms are behind --ignored.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/slurm-local.sh install
cargo fmt --all -- --check
cargo test --workspace
