#!/usr/bin/env bash
# Installs what the web build and its tests need, if any of it is missing: Debian's
# emscripten and chromium, the npm packages of web/package.json (zstd's C sources and
# puppeteer-core; their install scripts are not run, so nothing is compiled or downloaded), and
# Box2D 2.4.1's sources from Debian's source package (libbox2d-dev is built for this machine,
# not for WebAssembly), unpacked with Debian's patches into web/deps/box2d.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(emscripten chromium fonts-dejavu-core libgtest-dev libtomlplusplus-dev nlohmann-json3-dev
  dpkg-dev)
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "sandfall: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# npm ci again only when the lockfile changed since the last install.
if ! cmp -s web/package-lock.json web/node_modules/.sandfall-lock 2>/dev/null; then
  (cd web && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
  cp web/package-lock.json web/node_modules/.sandfall-lock
fi

# Box2D's sources (apt-get source needs dpkg-dev, above, and a deb-src line: one for bookworm's
# main is added beside the machine's sources if apt knows no source package of box2d 2.4).
box2d=web/deps/box2d
if [ ! -f "$box2d/include/box2d/box2d.h" ]; then
  if ! apt-cache showsrc box2d 2>/dev/null | grep -q '^Version: 2\.4\.'; then
    echo "sandfall: adding Debian's bookworm sources (deb-src) to apt, for box2d's" >&2
    printf '%s\n' 'Types: deb-src' 'URIs: http://deb.debian.org/debian' 'Suites: bookworm' \
      'Components: main' 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg' |
      $sudo tee /etc/apt/sources.list.d/sandfall-src.sources >/dev/null
    $sudo apt-get update -qq
  fi
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  (cd "$work" && apt-get source -qq box2d >/dev/null) ||
    { echo "sandfall: apt-get source box2d failed" >&2; exit 1; }
  source_dir=$(find "$work" -maxdepth 1 -type d -name 'box2d-2.4.*' | head -n 1)
  [ -f "$source_dir/include/box2d/box2d.h" ] ||
    { echo "sandfall: box2d's source package has no include/box2d/box2d.h" >&2; exit 1; }
  mkdir -p web/deps
  rm -rf "$box2d"
  mv "$source_dir" "$box2d"
fi
