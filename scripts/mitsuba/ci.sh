#!/usr/bin/env bash
# CI step for the Mitsuba 3 reference (scripts/mitsuba, issue 23): a fresh
# virtual environment with the pinned packages of requirements.txt, an LLVM
# library for Mitsuba's llvm_ad_rgb variant (Debian's libllvm19, installed
# with apt-get when missing), then the pytest tests in scripts/mitsuba/tests
# against the given `minirt` binary. Where pip cannot install Mitsuba 3 at
# all, the step is skipped with a banner; any other failure fails CI.
#
# Usage: scripts/mitsuba/ci.sh PATH/TO/minirt
set -euo pipefail
cd "$(dirname "$0")/../.."
minirt="${1:?usage: scripts/mitsuba/ci.sh PATH/TO/minirt}"

banner() {
    echo "==========================================================================" >&2
    for line in "$@"; do echo "$line" >&2; done
    echo "==========================================================================" >&2
}

env_dir="$(mktemp -d)"
trap 'rm -rf "$env_dir"' EXIT
python3 -m venv "$env_dir"
if ! "$env_dir/bin/python" -m pip install --quiet -r scripts/mitsuba/requirements.txt; then
    banner "WARNING: pip could not install Mitsuba 3 (scripts/mitsuba/requirements.txt) here;" \
           "SKIPPING ONLY the comparison of minirt's path mode with Mitsuba 3."
    exit 0
fi

# llvm_ad_rgb compiles its kernels with LLVM; Dr.Jit loads the library
# named by DRJIT_LIBLLVM_PATH. Without one the tests fall back to the far
# slower scalar_rgb variant (and say so).
find_llvm() { ls /usr/lib/*/libLLVM.so.19* /usr/lib/*/libLLVM-19.so* 2>/dev/null | head -n 1; }
llvm="$(find_llvm || true)"
if [ -z "$llvm" ] && command -v apt-get >/dev/null 2>&1; then
    echo "installing Debian's libllvm19 for Mitsuba's llvm_ad_rgb variant"
    export DEBIAN_FRONTEND=noninteractive
    { apt-get update -qq && apt-get install -y -qq libllvm19; } >/dev/null || true
    llvm="$(find_llvm || true)"
fi
if [ -n "$llvm" ]; then
    export DRJIT_LIBLLVM_PATH="$llvm"
else
    banner "NOTE: no libLLVM 19 here; Mitsuba uses whatever LLVM Dr.Jit finds, else scalar_rgb (slow)."
fi

status=0
MINIRT_CLI="$minirt" "$env_dir/bin/python" -m pytest -p no:cacheprovider -rA scripts/mitsuba/tests || status=$?
if [ "$status" -eq 5 ]; then
    echo "pytest collected no tests in scripts/mitsuba/tests: that is a failure" >&2
    exit 1
fi
exit "$status"
