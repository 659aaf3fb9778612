#!/usr/bin/env bash
# Builds the browser playground into web/dist/: the wasm module
# (crates/minirt-web, release, for wasm32-unknown-unknown) and the page
# (web/, bundled with esbuild from the npm packages pinned in
# web/package-lock.json). Installs what a fresh machine lacks: the rustup
# target and the npm packages (`npm ci`). Then serve it with
# scripts/serve-web.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

for tool in cargo node npm; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        case "$tool" in
            cargo) echo "build-web: cargo not found: install Rust with rustup (https://rustup.rs) first" >&2 ;;
            *) echo "build-web: $tool not found: install Node.js 18 or later (with npm) first" >&2 ;;
        esac
        exit 1
    fi
done
if command -v rustup >/dev/null 2>&1; then
    rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
fi
if [[ ! -d web/node_modules ]] || [[ web/package-lock.json -nt web/node_modules/.package-lock.json ]]; then
    (cd web && npm ci --no-audit --no-fund)
fi

target_dir="$(cargo metadata --format-version 1 --no-deps \
    | node -e 'let s = ""; process.stdin.on("data", (d) => (s += d)).on("end", () => console.log(JSON.parse(s).target_directory))')"
# The wasm module: no debug info (the workspace's release profile keeps line
# tables for native profiling), stripped; SIMD128 for the packet code.
CARGO_PROFILE_RELEASE_DEBUG=0 CARGO_PROFILE_RELEASE_STRIP=true \
    CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="${MINIRT_WEB_RUSTFLAGS--C target-feature=+simd128}" \
    cargo build --release -p minirt-web --target wasm32-unknown-unknown
(cd web && node build.mjs "$target_dir/wasm32-unknown-unknown/release/minirt_web.wasm")
echo "build-web: built web/dist; serve it with scripts/serve-web.sh [PORT]"
