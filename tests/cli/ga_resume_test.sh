#!/usr/bin/env bash
# hydestoc-ga killed (SIGKILL) after some finished evaluations and resumed
# reaches the same final population as an uninterrupted run, bit for bit;
# a resume with other options and a fresh start over the interrupted search
# are refused (exit 2).
#   ga_resume_test.sh BUILD_DIR
# shellcheck source=tests/cli/resume_lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/resume_lib.sh"
ga="$1/tuning/hydestoc-ga"
common=(--preset tiny --population 5 --generations 4 --episodes 30 --log-level warn --out run)
args=("${common[@]}" --seed 3)

three_logged() {  # at least three evaluations
  [ -f run.partial/evaluations.csv ] && [ "$(wc -l < run.partial/evaluations.csv)" -ge 4 ]
}
run_whole_then_kill three_logged "$ga" "${args[@]}"
[ -f run.partial/evaluations.csv ] || fail "no evaluation was logged"
[ -e run ] && fail "the search finished before the kill; make it longer"
done_before=$(($(wc -l < run.partial/evaluations.csv) - 1))

"$ga" "${args[@]}" > /dev/null 2> "$work/stderr"
[ $? -eq 2 ] && grep -qF "pass --resume" "$work/stderr" || fail "a fresh start over it was not refused"
"$ga" "${common[@]}" --seed 4 --resume > /dev/null 2> "$work/stderr"
[ $? -eq 2 ] && grep -qF "another search configuration" "$work/stderr" || fail "other options resumed"
echo "ok: refusals"

"$ga" "${args[@]}" --resume > /dev/null 2> "$work/stderr" || { cat "$work/stderr"; fail "resume"; }
same_as_whole individuals.csv best_rsf.yaml best_policy.json
echo "ok: killed after $done_before evaluations and resumed = uninterrupted, bit for bit"
