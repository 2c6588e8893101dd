#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with ctest
# (two at a time); exits non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch/deps.sh"
"$root/launch/build.sh"
cd "$root/build"
ctest --output-on-failure -j2 --timeout 600
