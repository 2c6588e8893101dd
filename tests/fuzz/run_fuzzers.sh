#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14 with ASan and UBSan; tests/fuzz)
# into build-fuzz/ and runs each from a seed corpus of the shipped files of
# its kind: the five YAML file parsers, the policy file, the wire
# conversion and a recording's samples (tests/fuzz/seeds/recording: one
# sample of each stepped type, from a recorded rig).
#   tests/fuzz/run_fuzzers.sh                 # short and bounded: 10000 inputs each, seed 1 (a test)
#   tests/fuzz/run_fuzzers.sh --seconds 600   # longer: that long each, a fresh seed
#   tests/fuzz/run_fuzzers.sh --seconds 600 --targets scenarios,policy   # those alone
# A finding (a crash, a sanitizer report, an exception other than the
# suite's InputError) stops it with exit 1 and leaves the input that caused
# it under build-fuzz/findings/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../launch/common.sh"
usage_on_help "$@"
budget=(-runs=10000 -seed=1)
all_targets="vehicle scenarios gains mpc rsf policy wire recording"
targets=$all_targets
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds)
      [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || die "--seconds: expected a whole number of seconds, got '${2:-}'"
      budget=(-max_total_time="$2"); shift 2 ;;
    --targets)
      targets=${2:-}; targets=${targets//,/ }
      for t in $targets; do
        [[ " $all_targets " == *" $t "* ]] || die "--targets: expected some of ${all_targets// /,}, got '$t'"
      done
      [ -n "$targets" ] || die "--targets: expected some of ${all_targets// /,}, got nothing"
      shift 2 ;;
    *) die "unknown argument '$1' (--help: usage)" ;;
  esac
done
command -v clang++-14 > /dev/null || die "clang++-14 is missing: run launch/deps.sh"
out="$root/build-fuzz"
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$out" -DHYDESTOC_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$out.configure.log" 2>&1 ||
  { cat "$out.configure.log" >&2; exit 1; }
rm -f "$out.configure.log"
cmake --build "$out" -j2 --target fuzzers > "$out.build.log" 2>&1 ||
  { tail -30 "$out.build.log" >&2; exit 1; }
rm -f "$out.build.log"
mkdir -p "$out/findings"
corpus=$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-fuzz-XXXXXX")
trap 'rm -rf "$corpus"' EXIT
declare -A seeds=(
  [vehicle]="config/vehicle.yaml" [scenarios]="config/scenarios.yaml"
  [gains]="config/pid_gains*.yaml" [mpc]="config/mpc.yaml" [rsf]="config/rsf/*.yaml"
  [policy]="config/policies/*.json" [wire]="" [recording]="tests/fuzz/seeds/recording/*")
cd "$root"
for target in $targets; do
  mkdir -p "$corpus/$target"
  for f in ${seeds[$target]}; do cp "$f" "$corpus/$target/"; done
  log="$out/findings/$target.log"
  if ! "$out/tests/fuzz/fuzz-$target" "${budget[@]}" -max_len=65536 -timeout=10 \
      -artifact_prefix="$out/findings/$target-" "$corpus/$target" > "$log" 2>&1; then
    echo "fuzz-$target: a finding (log: $log)" >&2
    grep -E "ERROR|SUMMARY|runtime error|terminate" "$log" | head -5 >&2
    exit 1
  fi
  echo "fuzz-$target: $(grep -o 'Done [0-9]* runs in [0-9]* second(s)' "$log"), no finding"
done
