#!/usr/bin/env bash
# Serves the built playground (web/dist, made by scripts/build-web.sh) on
# http://127.0.0.1:PORT/ (default 8000) with Python's standard HTTP server,
# `.wasm` sent as application/wasm. Builds it first when web/dist is missing.
# Usage: scripts/serve-web.sh [PORT]
set -euo pipefail
cd "$(dirname "$0")/.."
port="${1:-8000}"
if ! [[ "$port" =~ ^[0-9]+$ ]] || ((port < 1 || port > 65535)); then
    echo "usage: scripts/serve-web.sh [PORT]   (PORT: 1-65535, default 8000)" >&2
    exit 2
fi
if [[ ! -f web/dist/index.html ]]; then
    echo "serve-web: web/dist is not built yet; running scripts/build-web.sh first"
    bash scripts/build-web.sh
fi
if ! command -v python3 >/dev/null 2>&1; then
    echo "serve-web: python3 not found: install it (apt-get install python3) or serve web/dist with any static server" >&2
    exit 1
fi
echo "serve-web: the playground is at http://127.0.0.1:$port/ (Ctrl-C stops)"
exec python3 - "$port" <<'PY'
import functools, http.server, sys
handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory="web/dist")
handler.func.extensions_map = {**handler.func.extensions_map, ".wasm": "application/wasm", ".js": "text/javascript", ".mjs": "text/javascript"}
with http.server.ThreadingHTTPServer(("127.0.0.1", int(sys.argv[1])), handler) as server:
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
PY
