#!/usr/bin/env bash
# Whether this machine and build reproduce a policy file bit for bit: re-runs
# the hydestoc-train command recorded in its trained_by (in a temporary
# folder) and compares the actor, the standardisation and every other field.
# A version-1 file was written by the trainer before the critic's Huber loss
# and the state clip: its command is re-run with --huber 0 --state-clip 0
# (and without the --out it recorded). Exit 0: the same bits; 1: they differ
# (the first differing field is named); 2: refused. Flags after -- are added
# to the command (e.g. --vehicle FILE: the vehicle file it was trained on).
# A policy trained on another instruction set (HYDESTOC_ISA, recorded in
# its build) is re-trained by a hydestoc-train built for that set, in
# build-ISA/ of the source tree (built once, a few minutes).
#   launch/reproduce_policy.sh POLICY.json [-- hydestoc-train flags]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
[ $# -ge 1 ] || die "usage: reproduce_policy.sh POLICY.json [-- hydestoc-train flags]"
policy="$1"; shift
extra=()
if [ $# -gt 0 ]; then
  [ "$1" = -- ] || die "unknown argument '$1' (hydestoc-train's flags go after --)"
  shift; extra=("$@")
fi
[ -f "$policy" ] || die "$policy: no such file"
"$tuning/hydestoc-policy" show "$policy" > /dev/null 2>&1 ||
  die "$policy: not a usable policy file (hydestoc-policy show refuses it)"
recorded=$(grep -o '"trained_by": *"[^"]*"' "$policy" | sed 's/^"trained_by": *"//; s/"$//')
read -r -a words <<< "$recorded"
[ "${words[0]:-}" = hydestoc-train ] ||
  die "$policy: trained_by is '$recorded', not a hydestoc-train command"
version=$(grep -o '"version": *[0-9]*' "$policy" | grep -o '[0-9]*$')
args=()
[ "$version" = 1 ] && args+=(--huber 0 --state-clip 0)
for ((i = 1; i < ${#words[@]}; i++)); do
  case "${words[i]}" in
    --out) i=$((i + 1)) ;;  # a version-1 file recorded where it was written
    --log-level) i=$((i + 1)) ;;  # set below; it does not bear on the bits
    --out=*|--log-level=*|--resume) ;;
    *) args+=("${words[i]}") ;;
  esac
done
args+=(${extra[@]+"${extra[@]}"})
field() { tr -d '\n' < "$1" | grep -o "\"$2\": *\"[^\"]*\"" | sed 's/.*: *"//; s/"$//'; }
# A build as "COMPILER VERSION TYPE isa=LEVEL"; files written before the
# default became x86-64-v3 write "isa=" for the baseline, and version 1
# wrote no build (the baseline's).
build_of() {
  local b
  b=$(field "$1" build)
  b=${b:-isa=}
  [ "${b%isa=}" = "$b" ] || b="${b}x86-64"
  echo "$b"
}
work=$(mktemp -d /tmp/hydestoc-reproduce-XXXXXX)
trap 'rm -rf "$work"' EXIT
trainer="$tuning/hydestoc-train"
wanted=$(build_of "$policy")
here=$("$trainer" --version | sed 's/^[^(]*(//; s/)$//')
if [ "${wanted##*isa=}" != "${here##*isa=}" ] && in_source_tree; then
  isa=${wanted##*isa=}
  read -r _ _ type _ <<< "$wanted"
  [[ "${type:-isa=}" != isa=* ]] || type=Release
  [[ "$isa" =~ ^x86-64(-v[234])?$ ]] || die "$policy: build '$wanted': no instruction set this script can build"
  echo "reproduce: trained on $isa, this build is ${here##*isa=}: building hydestoc-train for $isa in build-$isa/" >&2
  { cmake -S "$root" -B "$root/build-$isa" -DCMAKE_BUILD_TYPE="$type" -DHYDESTOC_ISA="$isa" \
      -DHYDESTOC_BUILD_TESTS=OFF && cmake --build "$root/build-$isa" -j2 --target hydestoc-train; } \
    > "$work/build.log" 2>&1 || { tail -20 "$work/build.log" >&2; die "building build-$isa/ failed"; }
  trainer="$root/build-$isa/tuning/hydestoc-train"
fi
echo "reproduce: hydestoc-train ${args[*]}" >&2
"$trainer" "${args[@]}" --log-level warn --out "$work/run" > /dev/null
# The fields in order, one per line, the recorded command set aside, and
# the defaults that earlier versions do not write (no clip, every step's
# action, the engine off below its minimum, the first action held like the
# others); the configuration digest and the build are compared first, by
# name.
fields() {
  tr -d ' \n' < "$1" | sed 's/,"/\n"/g' |
    grep -Ev '^"(trained_by|checksum_fnv1a64|version|config_digest|build)"|^"state_clip":0(\.0)?$|^"action_repeat":1$|^"below_minimum":"off"$|^"first_hold":0$'
}
fresh="$work/run/policy.json"
status=0
if [ "$version" != 1 ]; then
  if [ "$(field "$policy" config_digest)" != "$(field "$fresh" config_digest)" ]; then
    echo "reproduce: the vehicle or scenarios file differs from the one $policy was trained on" \
      "(config_digest $(field "$policy" config_digest), here $(field "$fresh" config_digest))"
    status=1
  fi
  if [ "$wanted" != "$(build_of "$fresh")" ]; then
    echo "reproduce: another build (trained: $wanted; here: $(build_of "$fresh"))"
    status=1
  fi
fi
if diff <(fields "$policy") <(fields "$fresh") > "$work/diff"; then
  echo "reproduce: $policy: the same bits on this machine and build"
  exit "$status"
fi
first=$(grep -m 1 '^[<>]' "$work/diff" | cut -c3- | cut -c1-80 || true)
echo "reproduce: $policy: differs on this machine and build; first differing field: $first..."
[ "$version" = 1 ] && echo "reproduce: a version-1 file records no configuration digest: it may" \
  "have been trained on other vehicle or scenario files (give them after --)"
exit 1
