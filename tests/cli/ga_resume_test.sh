#!/usr/bin/env bash
# hydestoc-ga killed (SIGKILL) after some finished evaluations and resumed
# reaches the same final population as an uninterrupted run, bit for bit;
# a resume with other options and a fresh start over the interrupted search
# are refused (exit 2).
#   ga_resume_test.sh BUILD_DIR
set -uo pipefail
ga="$1/tuning/hydestoc-ga"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/whole" "$work/killed"
common=(--preset tiny --population 5 --generations 4 --episodes 30 --log-level warn --out run)
args=("${common[@]}" --seed 3)
fail() { echo "FAIL: $*"; exit 1; }

(cd "$work/whole" && "$ga" "${args[@]}" > /dev/null) || fail "uninterrupted run"

cd "$work/killed"
"$ga" "${args[@]}" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do  # until at least three evaluations are logged
  [ -f run.partial/evaluations.csv ] && [ "$(wc -l < run.partial/evaluations.csv)" -ge 4 ] && break
  sleep 0.05
done
kill -KILL $pid 2> /dev/null
wait $pid 2> /dev/null
[ -f run.partial/evaluations.csv ] || fail "no evaluation was logged"
[ -e run ] && fail "the search finished before the kill; make it longer"
done_before=$(($(wc -l < run.partial/evaluations.csv) - 1))

"$ga" "${args[@]}" > /dev/null 2> "$work/stderr"
[ $? -eq 2 ] && grep -qF "pass --resume" "$work/stderr" || fail "a fresh start over it was not refused"
"$ga" "${common[@]}" --seed 4 --resume > /dev/null 2> "$work/stderr"
[ $? -eq 2 ] && grep -qF "another search configuration" "$work/stderr" || fail "other options resumed"
echo "ok: refusals"

"$ga" "${args[@]}" --resume > /dev/null 2> "$work/stderr" || { cat "$work/stderr"; fail "resume"; }
for f in individuals.csv best_rsf.yaml best_policy.json; do
  cmp "$work/whole/run/$f" "run/$f" || fail "$f differs after kill and resume"
done
echo "ok: killed after $done_before evaluations and resumed = uninterrupted, bit for bit"
