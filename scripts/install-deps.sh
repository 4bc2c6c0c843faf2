#!/usr/bin/env bash
# Installs the Debian 12 packages sandfall needs to build and test, if any are missing, and
# unpacks Box2D's sources from Debian's source package (scripts/fetch-box2d.sh).
set -euo pipefail

packages=(
  build-essential cmake pkg-config clang-format clang libclang-rt-14-dev
  libgtest-dev libbenchmark-dev
  libpng-dev libzstd-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libgif-dev
  libsdl2-dev libimgui-dev
  dpkg-dev
  xvfb xdotool x11-utils imagemagick openbox
)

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

# Box2D 2.4.1, compiled by every build from Debian's source package (not libbox2d-dev: the same
# code and trig on the desktop as in the web build).
"$(dirname "$0")/fetch-box2d.sh"
