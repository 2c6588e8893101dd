#!/usr/bin/env bash
# hydestoc-train killed (SIGKILL) after a checkpoint and resumed gives the
# same files, bit for bit, as an uninterrupted run; a resume with other
# options, a corrupted checkpoint, and a fresh start over an interrupted run
# are refused (exit 2) without touching the interrupted run.
#   train_resume_test.sh BUILD_DIR
# shellcheck source=tests/cli/resume_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/resume_lib.sh"
train="$1/tuning/hydestoc-train"
common=(--episodes 160 --max-steps 150 --validate-every 4 --validation-episodes 2
        --log-level warn --out run)
args=("${common[@]}" --seed 3)

checkpointed() { [ -f run.partial/checkpoint.bin ]; }
run_whole_then_kill checkpointed "$train" "${args[@]}"
[ -f run.partial/checkpoint.bin ] || fail "no checkpoint was written"
[ -e run ] && fail "the run finished before the kill; make it longer"
cp run.partial/checkpoint.bin "$work/checkpoint.good"

expect_refused() {  # expect_refused "message fragment" args...
  local fragment="$1"; shift
  "$train" "$@" > /dev/null 2> "$work/stderr"
  local status=$?
  [ $status -eq 2 ] || fail "exit $status, expected 2: $*"
  grep -qF -- "$fragment" "$work/stderr" || { cat "$work/stderr"; fail "no '$fragment': $*"; }
  cmp -s run.partial/checkpoint.bin "$work/checkpoint.good" || fail "checkpoint changed: $*"
  echo "ok: $fragment"
}
expect_refused "pass --resume to go on with it" "${args[@]}"
expect_refused "written by another training configuration" "${common[@]}" --seed 4 --resume
head -c 5000 "$work/checkpoint.good" > run.partial/checkpoint.bin
"$train" "${args[@]}" --resume > /dev/null 2> "$work/stderr"
[ $? -eq 2 ] && grep -qF "checksum mismatch" "$work/stderr" || fail "a cut checkpoint was not refused"
echo "ok: a cut checkpoint is refused"
cp "$work/checkpoint.good" run.partial/checkpoint.bin

"$train" "${args[@]}" --resume > /dev/null 2> "$work/stderr" || { cat "$work/stderr"; fail "resume"; }
same_as_whole policy.json train.csv validation.csv
[ -e run.partial ] && fail "run.partial left behind"
[ -f run/learning_curve.png ] || fail "no learning curve"
echo "ok: killed and resumed = uninterrupted, bit for bit"
