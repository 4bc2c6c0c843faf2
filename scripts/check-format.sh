#!/usr/bin/env bash
# Fails if any C++ file differs from what the committed .clang-format makes of it.
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -z '*.cpp' '*.h' '*.cpp.in' | grep -zv '\.in$' | xargs -0 clang-format --dry-run -Werror
