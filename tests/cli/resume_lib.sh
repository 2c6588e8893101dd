# Shared by the kill-and-resume tests (ga_resume_test.sh,
# train_resume_test.sh): a scratch $work removed on exit, with whole/ and
# killed/ in it, fail(), and the run they both make and then compare.
set -uo pipefail
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/whole" "$work/killed"
fail() { echo "FAIL: $*"; exit 1; }

# run_whole_then_kill READY COMMAND...: COMMAND to its end in $work/whole,
# then again in $work/killed (the current folder from then on), SIGKILLed
# as soon as the function READY succeeds there (after 30 s at the most).
run_whole_then_kill() {
  local ready="$1" pid; shift
  (cd "$work/whole" && "$@" > /dev/null) || fail "uninterrupted run"
  cd "$work/killed" || fail "no $work/killed"
  "$@" > /dev/null 2>&1 &
  pid=$!
  for _ in $(seq 600); do
    "$ready" && break
    sleep 0.05
  done
  kill -KILL $pid 2> /dev/null
  wait $pid 2> /dev/null
}

# same_as_whole FILE...: each FILE of the resumed run/ is the uninterrupted
# run's, byte for byte.
same_as_whole() {
  local f
  for f in "$@"; do
    cmp "$work/whole/run/$f" "run/$f" || fail "$f differs after kill and resume"
  done
}
