#!/usr/bin/env bash
# hydestoc-ga over MPI (Open MPI on this host: shared memory and lo only):
# `mpirun -np 3` gives the search `--jobs 2` gives, file for file, with and
# without the hyper-parameter genes; a rank killed (SIGKILL) mid-search
# aborts the job, and `mpirun ... --resume` finishes it with the same files,
# losing no finished evaluation. Skipped, saying so, where hydestoc-ga was
# built without MPI or mpirun is missing.
#   ga_mpi_test.sh BUILD_DIR
set -uo pipefail
ga="$1/tuning/hydestoc-ga"
work="$(mktemp -d)"
pids=()
# mpirun is stopped with TERM, so that it takes its ranks down with it.
trap 'for p in "${pids[@]}"; do kill -TERM "$p" 2> /dev/null; wait "$p" 2> /dev/null; done
  rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
if ! command -v mpirun > /dev/null || ! ldd "$ga" | grep -q libmpi; then
  echo "SKIP: hydestoc-ga has no MPI here (libopenmpi-dev and openmpi-bin, then rebuild)"
  exit 0
fi
# As root in CI; more ranks than cores; never any interface but lo.
mpi=(mpirun --allow-run-as-root --oversubscribe --mca btl self,vader
  --mca oob_tcp_if_include lo --mca btl_tcp_if_include lo)
files=(individuals.csv phases.csv mapping.csv best_rsf.yaml best_policy.json)
common=(--preset tiny --population 5 --generations 3 --episodes 30 --seed 3 --log-level warn)
for hyper in false true; do
  "$ga" "${common[@]}" --search-hyperparameters $hyper --jobs 2 --out "$work/jobs-$hyper" \
    > /dev/null || fail "--jobs 2"
  "${mpi[@]}" -np 3 "$ga" "${common[@]}" --search-hyperparameters $hyper --out "$work/mpi-$hyper" \
    > /dev/null 2> "$work/mpi.err" || fail "mpirun -np 3 exited $?: $(tail -5 "$work/mpi.err")"
  for f in "${files[@]}"; do
    cmp "$work/jobs-$hyper/$f" "$work/mpi-$hyper/$f" || fail "hyper $hyper: $f differs from --jobs 2's"
  done
done
echo "ok: mpirun -np 3 = --jobs 2, with and without the hyper-parameter genes"

# A rank lost: the job aborts; resumed, it ends as the uninterrupted one.
long=(--preset tiny --population 5 --generations 4 --episodes 60 --seed 5 --log-level info)
"$ga" "${long[@]}" --out "$work/whole" > /dev/null 2>&1 || fail "the uninterrupted search"
"${mpi[@]}" -np 3 "$ga" "${long[@]}" --out "$work/killed" > /dev/null 2> "$work/killed.err" &
pids+=($!)
victim=""
for _ in $(seq 600); do  # after two finished evaluations, a serving rank goes
  if [ -f "$work/killed.partial/evaluations.csv" ] &&
    [ "$(wc -l < "$work/killed.partial/evaluations.csv")" -ge 3 ]; then
    victim=$(pgrep -f "hydestoc-ga .*--out $work/killed" | while read -r p; do
      grep -q "OMPI_COMM_WORLD_RANK=[12]" <(tr '\0' '\n' < /proc/"$p"/environ 2> /dev/null) && echo "$p"
    done | head -n 1)
    break
  fi
  sleep 0.05
done
[ -n "$victim" ] || fail "found no serving rank to kill"
kill -KILL "$victim"
wait "${pids[0]}" && fail "the job went on after losing a rank"
pids=()
[ -e "$work/killed" ] && fail "the search finished before the kill; make it longer"
logged=$(($(wc -l < "$work/killed.partial/evaluations.csv") - 1))
"${mpi[@]}" -np 3 "$ga" "${long[@]}" --out "$work/killed" --resume > /dev/null 2> "$work/resume.err" ||
  fail "the resumed job exited $?: $(tail -5 "$work/resume.err")"
for f in "${files[@]}"; do
  cmp "$work/whole/$f" "$work/killed/$f" || fail "after a lost rank and --resume: $f differs"
done
echo "ok: a rank lost after $logged logged evaluations aborts the job; --resume ends as uninterrupted"
