#!/usr/bin/env bash
# The whole test suite on a fresh machine: install what is missing (HDF5 for the sweep
# crate; munge and Slurm for the cluster integration test, which starts its own one-node
# cluster; Chromium, which the report test runs headless to render report.html), then
# every test of the workspace. Long stress forms are behind --ignored.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/slurm-local.sh install
# About 40 s from Debian's mirror here. As root the browser check is part of the suite:
# a failed install fails the script, and SEDIMENT_REQUIRE_BROWSER makes the report test
# fail rather than skip. Not root and without it, the check skips (said on stderr).
if ! command -v chromium >/dev/null; then
    if [ "$(id -u)" = 0 ]; then
        export DEBIAN_FRONTEND=noninteractive
        apt-get install -y -qq --no-install-recommends chromium >/dev/null \
            || { apt-get update -qq && apt-get install -y -qq --no-install-recommends chromium >/dev/null; } \
            || { echo "test.sh: chromium did not install; the report's browser check cannot run" >&2; exit 1; }
    else
        echo "test.sh: not root, chromium not installed; the report's browser check will skip" >&2
    fi
fi
if command -v chromium >/dev/null; then
    export SEDIMENT_REQUIRE_BROWSER=1
fi
cargo fmt --all -- --check
# With the harness (sweep bench, sweep diagnose and their tests), which the binary a user
# installs leaves out: one build that tests everything.
cargo test --workspace --features sweep/harness
