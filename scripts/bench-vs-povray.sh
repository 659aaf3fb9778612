#!/usr/bin/env bash
# Builds minirt in release mode, installs POV-Ray 3.7 if it is missing, and
# times both on the benchmark scenes (see scripts/bench_vs_povray.py).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v povray >/dev/null 2>&1; then
    sudo_prefix=""; [ "$(id -u)" -ne 0 ] && sudo_prefix="sudo"
    $sudo_prefix apt-get install -y povray
fi
cargo build --release -p minirt-cli
exec python3 scripts/bench_vs_povray.py "$@"
