#!/usr/bin/env bash
# The DDPG update against a libtorch yardstick (the same DDPG on libtorch),
# side by side in one run: ROUNDS rounds, each timing in turn this build's
# hydestoc-bench-ddpg, then (with --baseline DIR) another build's, then
# libtorch, all pinned to one core with one thread; prints updates/s per
# round, the ratios within each round and their medians.
#   tests/bench/ddpg_vs_libtorch.sh [--rounds 4] [--core 1] [--baseline BUILD_DIR]
#       [--yardstick DIR] [--yardstick-source DIR] [--blas DIR]
# --baseline: a build folder of another configuration (e.g. one configured
# with -DHYDESTOC_ISA=x86-64, `--target hydestoc-bench-ddpg`). --yardstick:
# where the libtorch benchmark is built (default /tmp/hydestoc-libtorch-bench,
# built there from --yardstick-source, the libtorch benchmark's CMake folder
# holding ddpg_bench.cpp, when missing; needs Debian's libtorch-dev). --blas: a folder
# holding the libblas.so.3 libtorch is to load for the run alone (e.g. an
# unpacked libopenblas0-openmp), never the system's alternative.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../../launch/common.sh"
usage_on_help "$@"
rounds=4 core=1 baseline="" yardstick=/tmp/hydestoc-libtorch-bench source_dir="" blas=""
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || die "--rounds: expected a whole number, got '${2:-}'"
      rounds=$2; shift 2 ;;
    --core) [[ "${2:-}" =~ ^[0-9]+$ ]] || die "--core: expected a core number, got '${2:-}'"
      core=$2; shift 2 ;;
    --baseline) [ -x "${2:-}/tests/bench/hydestoc-bench-ddpg" ] ||
        die "--baseline: expected a build folder with tests/bench/hydestoc-bench-ddpg, got '${2:-}'"
      baseline=$2; shift 2 ;;
    --yardstick) [ -n "${2:-}" ] || die "--yardstick: expected a folder"; yardstick=$2; shift 2 ;;
    --yardstick-source) [ -f "${2:-}/ddpg_bench.cpp" ] ||
        die "--yardstick-source: expected the libtorch benchmark's folder (with ddpg_bench.cpp), got '${2:-}'"
      source_dir=$2; shift 2 ;;
    --blas) [ -f "${2:-}/libblas.so.3" ] || die "--blas: expected a folder with libblas.so.3, got '${2:-}'"
      blas=$2; shift 2 ;;
    *) die "unknown argument '$1' (--help: usage)" ;;
  esac
done
ours="$root/build/tests/bench/hydestoc-bench-ddpg"
[ -x "$ours" ] || die "$ours is missing: run launch/build.sh"
if [ ! -x "$yardstick/ddpg_bench" ]; then
  [ -n "$source_dir" ] ||
    die "$yardstick holds no built yardstick: give --yardstick-source DIR to build it there"
  [ -d /usr/include/torch ] || [ -d /usr/lib/x86_64-linux-gnu/cmake/Torch ] ||
    die "libtorch is missing: apt-get install libtorch-dev"
  echo "building the libtorch yardstick into $yardstick" >&2
  { cmake -S "$source_dir" -B "$yardstick" -DCMAKE_BUILD_TYPE=Release &&
    cmake --build "$yardstick" -j2; } > "$yardstick.log" 2>&1 ||
    { tail -20 "$yardstick.log" >&2; die "building the libtorch yardstick failed ($yardstick.log)"; }
  rm -f "$yardstick.log"
fi
pin=(taskset -c "$core")
# updates/s of one of our builds, by wall time as libtorch's: "SMALL PAPER"
# for batch 100 (csv: name, iterations, real_time, cpu_time, time_unit, ...).
ours_rate() {
  local rates
  rates=$("${pin[@]}" "$1" --benchmark_filter='BM_DdpgUpdate/(small|paper)/100$' \
    --benchmark_min_time=2 --benchmark_format=csv 2> /dev/null |
    awk -F, 'BEGIN { per["ns"] = 1e9; per["us"] = 1e6; per["ms"] = 1e3; per["s"] = 1 }
      /small/ { s = per[$5] / $3 } /paper/ { p = per[$5] / $3 }
      END { if (s > 0 && p > 0) printf "%.0f %.1f\n", s, p }') || true
  [ -n "$rates" ] || die "$1 printed no BM_DdpgUpdate/small/100 and paper/100 timings"
  echo "$rates"
}
torch_rate() {  # hidden sizes and steps: updates/s from its RESULT line
  local env=(OMP_NUM_THREADS=1) rate
  [ -z "$blas" ] || env+=(LD_LIBRARY_PATH="$blas")
  rate=$(env "${env[@]}" "${pin[@]}" "$yardstick/ddpg_bench" train "$1" "$2" 100 1 "$3" "$4" |
    grep '^RESULT' | grep -o 'updates_per_s=[0-9.]*' | cut -d= -f2) || true
  [ -n "$rate" ] || die "$yardstick/ddpg_bench train $1 $2 printed no RESULT line"
  echo "$rate"
}
echo "round  ours 64-64  ours 400-300${baseline:+  base 64-64  base 400-300}  torch 64-64  torch 400-300  ours/torch 64-64  400-300"
ratios_small=() ratios_paper=()
for ((r = 1; r <= rounds; r++)); do
  rates=$(ours_rate "$ours"); read -r os op <<< "$rates"
  line="$r  $os  $op"
  if [ -n "$baseline" ]; then
    rates=$(ours_rate "$baseline/tests/bench/hydestoc-bench-ddpg"); read -r bs bp <<< "$rates"
    line+="  $bs  $bp"
  fi
  ts=$(torch_rate 64 64 5000 500)
  tp=$(torch_rate 400 300 600 100)
  rs=$(awk -v a="$os" -v b="$ts" 'BEGIN { printf "%.2f", a / b }')
  rp=$(awk -v a="$op" -v b="$tp" 'BEGIN { printf "%.2f", a / b }')
  ratios_small+=("$rs") ratios_paper+=("$rp")
  echo "$line  $ts  $tp  ${rs}x  ${rp}x"
done
echo "median ours/libtorch: 64-64 $(printf '%s\n' "${ratios_small[@]}" | median)x," \
  "400-300 $(printf '%s\n' "${ratios_paper[@]}" | median)x"
