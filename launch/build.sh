#!/usr/bin/env bash
# Configures and builds hydestoc into build/ (Release, -j2). Used by demo.sh
# and tests/run.sh; safe to run again (incremental).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
[ $# -eq 0 ] || die "takes no arguments, got '$1' (--help: what it does)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release > "$root/build.configure.log" 2>&1 ||
  { cat "$root/build.configure.log" >&2; exit 1; }
rm -f "$root/build.configure.log"
cmake --build "$root/build" -j2
