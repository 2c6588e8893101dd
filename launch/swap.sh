#!/usr/bin/env bash
# Changes guidance live on a running rig.
#   launch/swap.sh --rig N --change rule=pid+tvc=off [--at-step K | --from-episode E] [--run-dir DIR]
#       the arbiter's mode, h_switch or TVC: at the next step boundary (and
#       from then on), at step K of every episode, or from episode E on;
#   launch/swap.sh --rig N --replace SOURCE [--run-dir DIR] [-- member flags]
#       starts a new guidance process for SOURCE (hydestoc-SOURCE); the clock
#       hands the source over at a step boundary and the old one retires.
# A rig that runs secured (its DIR/credentials, default DIR runs/rig-N) is
# joined with its credentials.
# Prints what the clock answered; exit 0 when it took effect.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
rig=0; dir=""; replace=""; ctl=(); extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --rig) rig="$2"; shift 2 ;;
    --run-dir) dir="$2"; shift 2 ;;
    --replace) replace="$2"; shift 2 ;;
    --change|--at-step|--from-episode|--timeout) ctl+=("$1" "$2"); shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) die "unknown argument '$1'" ;;
  esac
done
dir="${dir:-$runs/rig-$rig}"
join_rig "$dir"  # the rig's own credentials, if it runs secured
if [ -z "$replace" ]; then
  [ ${#ctl[@]} -gt 0 ] || die "expected --change or --replace"
  role_uri ctl
  CYCLONEDDS_URI="$uri" exec "$bin/hydestoc-ctl" --rig "$rig" "${ctl[@]}"
fi
[ -x "$bin/hydestoc-$replace" ] || die "--replace: no guidance component hydestoc-$replace"
mkdir -p "$dir/logs"
role_uri "$replace"
CYCLONEDDS_URI="$uri" "$bin/hydestoc-$replace" --rig "$rig" --log-file "$dir/logs/$replace-new.log" "${extra[@]}" \
  > /dev/null 2>> "$dir/logs/$replace-new.stderr" &
new=$!
echo "$new $replace" >> "$dir/pids"
role_uri ctl
CYCLONEDDS_URI="$uri" "$bin/hydestoc-ctl" --rig "$rig" --roster --wait-member "$replace-$new" --timeout 20
