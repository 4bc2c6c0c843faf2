#!/usr/bin/env bash
# Unpacks Box2D 2.4.1's sources from Debian's source package (apt-get source box2d, with
# Debian's patches) into deps/box2d, if they are not there: every build compiles them
# (cmake/box2d.cmake), so the desktop and the web run the same Box2D with the same trig.
# Called by install-deps.sh and install-web-deps.sh; needs dpkg-dev (both install it).
set -euo pipefail
cd "$(dirname "$0")/.."

box2d=deps/box2d
if [ -f "$box2d/include/box2d/box2d.h" ]; then
  exit 0
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
# apt-get source needs a deb-src line: one for bookworm's main is added beside the machine's
# sources if apt knows no source package of box2d 2.4.
if ! apt-cache showsrc box2d 2>/dev/null | grep -q '^Version: 2\.4\.'; then
  echo "sandfall: adding Debian's bookworm sources (deb-src) to apt, for box2d's" >&2
  printf '%s\n' 'Types: deb-src' 'URIs: http://deb.debian.org/debian' 'Suites: bookworm' \
    'Components: main' 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg' |
    $sudo tee /etc/apt/sources.list.d/sandfall-src.sources >/dev/null
  $sudo apt-get update -qq
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -qq box2d >/dev/null 2>&1) ||
  { echo "sandfall: apt-get source box2d failed" >&2; exit 1; }
source_dir=$(find "$work" -maxdepth 1 -type d -name 'box2d-2.4.*' | head -n 1)
[ -n "$source_dir" ] && [ -f "$source_dir/include/box2d/box2d.h" ] ||
  { echo "sandfall: box2d's source package has no include/box2d/box2d.h" >&2; exit 1; }
mkdir -p deps
rm -rf "$box2d"
mv "$source_dir" "$box2d"
echo "sandfall: Box2D's sources unpacked into $box2d" >&2
