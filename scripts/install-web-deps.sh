#!/usr/bin/env bash
# Installs what the web build and its tests need, if any of it is missing: Debian's
# emscripten and chromium, the npm packages of web/package.json (zstd's C sources and
# puppeteer-core; their install scripts are not run, so nothing is compiled or downloaded), and
# Box2D 2.4.1's sources from Debian's source package (scripts/fetch-box2d.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(emscripten chromium fonts-dejavu-core libgtest-dev libtomlplusplus-dev nlohmann-json3-dev
  dpkg-dev)
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "sandfall: installing ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# npm ci again only when the lockfile changed since the last install.
if ! cmp -s web/package-lock.json web/node_modules/.sandfall-lock 2>/dev/null; then
  (cd web && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
  cp web/package-lock.json web/node_modules/.sandfall-lock
fi

# Box2D's sources, compiled by the web build as by the desktop's.
scripts/fetch-box2d.sh
