#!/usr/bin/env bash
# Installs what building the sweep binary needs on a fresh Debian machine, only what is
# missing: the HDF5 C library and headers (libhdf5-dev, found through pkg-config) and a C
# toolchain. Idempotent; safe to run before every build. Rust itself must already be there.
set -euo pipefail

need=()
dpkg -s libhdf5-dev >/dev/null 2>&1 || need+=(libhdf5-dev)
command -v pkg-config >/dev/null 2>&1 || need+=(pkg-config)
command -v cc >/dev/null 2>&1 || need+=(build-essential)

if ((${#need[@]})); then
    sudo=""
    if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
    echo "setup: installing ${need[*]} with apt-get" >&2
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get update -qq
    $sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

if ! command -v cargo >/dev/null 2>&1; then
    echo "setup: cargo not found: install Rust (https://rustup.rs) first" >&2
    exit 1
fi
pkg-config --exists hdf5 || { echo "setup: pkg-config cannot find hdf5 after install" >&2; exit 1; }
echo "setup: ok (HDF5 $(pkg-config --modversion hdf5), $(cargo --version))" >&2
