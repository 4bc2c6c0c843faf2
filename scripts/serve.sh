#!/usr/bin/env bash
# Builds the web version (the web preset) and serves it on 127.0.0.1 with the headers for
# cross-origin isolation, printing the URL to open. Usage: scripts/serve.sh [PORT] (8080).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-web-deps.sh
cmake --preset web >/dev/null
cmake --build --preset web -j"$(nproc)" --target sandfall_web
exec node web/tools/serve.mjs build/web/site "${1:-8080}"
