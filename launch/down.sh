#!/usr/bin/env bash
# Stops exactly the processes launch/up.sh started for a run folder.
#   launch/down.sh [--rig N | --run-dir DIR]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
rig=0; dir=""
value_flags --rig=rig --run-dir=dir -- "$@"
no_rest
dir="${dir:-$runs/rig-$rig}"
stop_pids "$dir/pids"
