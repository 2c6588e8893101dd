#!/usr/bin/env bash
# Trainings per hour of hydestoc-ga over MPI on this host, for np = 1, 2, 3
# (rank 0 evaluates too), on the same search each time (a generation of
# POPULATION individuals, one training each of EPISODES episodes), and that
# every np gives the same individuals.
#   tests/bench/ga_mpi_bench.sh [POPULATION [EPISODES]]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ga="$root/build/tuning/hydestoc-ga"
population="${1:-6}"; episodes="${2:-100}"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mpi=(mpirun --allow-run-as-root --oversubscribe --mca btl self,vader
  --mca oob_tcp_if_include lo --mca btl_tcp_if_include lo)
for np in 1 2 3; do
  start=$(date +%s.%N)
  "${mpi[@]}" -np "$np" "$ga" --preset small --population "$population" --generations 1 \
    --trainings 1 --episodes "$episodes" --seed 11 --log-level warn --out "$work/np$np" > /dev/null
  end=$(date +%s.%N)
  echo "np $np: $population trainings of $episodes episodes in $(printf '%.1f' "$(echo "$end - $start" | bc)") s:" \
    "$(echo "3600 * $population / ($end - $start)" | bc) trainings/hour"
  [ "$np" -eq 1 ] || cmp "$work/np1/individuals.csv" "$work/np$np/individuals.csv" ||
    { echo "np $np: another search than np 1" >&2; exit 1; }
done
