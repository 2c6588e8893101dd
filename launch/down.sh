#!/usr/bin/env bash
# Stops exactly the processes launch/up.sh started for a run folder.
#   launch/down.sh [--rig N | --run-dir DIR]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
rig=0; dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --rig) rig="$2"; shift 2 ;;
    --run-dir) dir="$2"; shift 2 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
dir="${dir:-$runs/rig-$rig}"
stop_pids "$dir/pids"
