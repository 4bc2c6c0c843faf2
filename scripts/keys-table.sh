#!/bin/sh
# Prints the keymap's table of keys again into README.md, between its markers; the test
# Keymap.TheReadmesTableOfKeysIsTheKeymap fails until this is run after the keymap changes.
# Usage: scripts/keys-table.sh [BUILD_DIR]   (build/release by default)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
table=$("$build/tools/keys_table")
tmp=$(mktemp "$root/README.md.XXXXXX")
trap 'rm -f "$tmp"' EXIT
awk -v table="$table" '
  /^<!-- keys: scripts\/keys-table.sh -->$/ { print; print table; skip = 1; next }
  /^<!-- \/keys -->$/ { skip = 0 }
  !skip { print }
' "$root/README.md" > "$tmp"
mv "$tmp" "$root/README.md"
trap - EXIT
