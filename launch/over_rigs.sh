# shellcheck shell=bash disable=SC2154  # root, bin: common.sh's
# Sourced by launch/montecarlo.sh for --rigs K (after common.sh): one
# campaign's episodes split into K contiguous parts, each flown by
# montecarlo.sh on a rig of its own (its own set, clock and free rig id),
# side by side; merged by hydestoc-merge into the bytes one rig writes.

# part_done LOG: the episodes a part's clock has reported done (its log).
part_done() {
  local n
  n=$(grep -o 'episodes: [0-9]*/' "$1" 2> /dev/null | tail -n 1 | tr -dc '0-9') || true
  echo "${n:-0}"
}

# stop_parts: each part is a session of its own (setsid), so stopping it
# stops its clock and its set; then the parts' folders go, unless the
# campaign failed (they hold its logs).
# shellcheck disable=SC2317  # run by the EXIT trap
stop_parts() {
  local p
  for p in "${pids[@]}"; do
    if [ -n "$p" ]; then kill -TERM -- "-$p" 2> /dev/null || true; fi
  done
  for p in "${pids[@]}"; do
    if [ -n "$p" ]; then while kill -0 "$p" 2> /dev/null; do sleep 0.1; done; fi
  done
  if [ "${parts_merged:-0}" = 1 ]; then rm -rf "$parts"; fi
}
# part_failed I WHY: stops everything, keeping the parts' folders, with the
# failing part's log tail on stderr.
part_failed() {
  echo "montecarlo: $2; its log ($parts/part-$1.log) ends:" >&2
  tail -n 5 "$parts/part-$1.log" >&2
  die "the parts' folders are kept in $parts; nothing merged"
}

# run_over_rigs SET K ARGS...: ARGS as montecarlo.sh's (--rigs among them).
run_over_rigs() {
  local set_name="$1" k="$2"; shift 2
  # What campaign.json records of the command: without where it wrote.
  local given="" skip=0 a
  for a in "$@"; do
    if [ $skip -eq 1 ]; then skip=0; continue; fi
    case "$a" in
      --out) skip=1 ;;
      --replace) ;;
      *) given+=" $(printf '%q' "$a")" ;;
    esac
  done
  [[ "$k" =~ ^[1-9][0-9]*$ ]] || die "--rigs: expected a whole number of rigs >= 1, got '$k'"
  local episodes=100 first=0 out="" replace=() part_flags=()
  while [ $# -gt 0 ]; do
    a="$1"
    case "$a" in
      --rigs) shift 2 ;;
      --rig) die "--rig: not with --rigs (each part takes a free rig id of its own)" ;;
      --campaign) die "--campaign: not with --rigs (give the campaign as flags)" ;;
      --episodes) episodes="$2"; shift 2 ;;
      --first-episode) first="$2"; shift 2 ;;
      --out) out="$2"; shift 2 ;;
      --replace) replace=(--replace); shift ;;
      --log-level | --log-file) shift 2 ;;  # each part logs to its own file
      --*=*) die "$a: give it as two words (${a%%=*} VALUE) with --rigs" ;;
      *) part_flags+=("$a"); shift ;;
    esac
  done
  [ -n "$out" ] || die "--out DIR is required"
  [[ "$episodes" =~ ^[1-9][0-9]*$ ]] || die "--episodes: expected a whole number >= 1, got '$episodes'"
  [[ "$first" =~ ^[0-9]+$ ]] || die "--first-episode: expected a whole number, got '$first'"
  [ "$k" -le "$episodes" ] || die "--rigs $k: more rigs than the $episodes episodes"
  [ ${#replace[@]} -eq 0 ] && [ -e "$out" ] && die "$out: exists already (--replace to replace it)"
  ensure_built
  # Globals: the EXIT trap (stop_parts) runs after this function returns.
  parts=$(mktemp -d "${out%/}.parts-XXXXXX"); parts_merged=0
  pids=()
  local -a firsts=() counts=() tries=()
  trap stop_parts EXIT
  start_part() {  # start_part I
    local i="$1"
    tries[i]=$((${tries[i]:-0} + 1))
    rm -rf "$parts/part-$i"
    setsid "$root/launch/montecarlo.sh" "$set_name" "${part_flags[@]}" \
      --first-episode "${firsts[i]}" --episodes "${counts[i]}" --out "$parts/part-$i" \
      > "$parts/part-$i.out" 2> "$parts/part-$i.log" &
    pids[i]=$!
  }
  local i base=$((episodes / k)) extra=$((episodes % k)) at="$first"
  for ((i = 0; i < k; i++)); do
    firsts[i]=$at; counts[i]=$((base + (i < extra ? 1 : 0))); at=$((at + counts[i]))
    start_part "$i"
  done
  local started running done_total status note="" last=0
  started=$(date +%s)
  while :; do
    running=0; done_total=0
    for ((i = 0; i < k; i++)); do
      if [ -n "${pids[i]}" ] && ! kill -0 "${pids[i]}" 2> /dev/null; then
        status=0; wait "${pids[i]}" || status=$?
        pids[i]=""
        # A rig fault row (a member lost and readmitted within the part) is
        # the rig's, not the episode's: the part is flown again like a lost rig.
        local why=""
        if [ $status -ne 0 ]; then
          why="montecarlo.sh exited $status: $(grep -m 1 -o 'missing.*' "$parts/part-$i.log" || echo 'see its log')"
        elif grep -q ",rig_fault," "$parts/part-$i/episodes.csv"; then
          why="$(grep -c ",rig_fault," "$parts/part-$i/episodes.csv") rig fault(s)"
        fi
        if [ -n "$why" ]; then
          local range="episodes ${firsts[i]}..$((firsts[i] + counts[i] - 1))"
          # Exit 2 is a refusal (bad input): another rig would refuse it too.
          [ $status -ne 2 ] || part_failed "$i" "$range were refused (exit 2)"
          [ "${tries[i]}" -lt 3 ] || part_failed "$i" "$range failed on ${tries[i]} rigs"
          note+="$range: its rig was lost ($why); flown again on another rig"$'\n'
          echo "montecarlo: $range: its rig was lost ($why); flying them again on another rig" >&2
          start_part "$i"
        fi
      fi
      [ -n "${pids[i]}" ] && running=$((running + 1))
      if [ -n "${pids[i]}" ]; then done_total=$((done_total + $(part_done "$parts/part-$i.log")))
      else done_total=$((done_total + counts[i])); fi
    done
    local now elapsed
    now=$(date +%s); elapsed=$((now - started))
    if [ $running -eq 0 ] || [ $((now - last)) -ge 5 ]; then
      last=$now
      local left="?"
      [ "$done_total" -gt 0 ] && left=$(( elapsed * (episodes - done_total) / done_total ))
      echo "montecarlo: episodes: $done_total/$episodes over $k rigs, ${elapsed} s, about $left s left" >&2
    fi
    [ $running -eq 0 ] && break
    sleep 1
  done
  local dirs=()
  for ((i = 0; i < k; i++)); do dirs+=("$parts/part-$i"); done
  "$bin/hydestoc-merge" --out "$out" ${replace[@]+"${replace[@]}"} --log-level warn \
    --command "launch/montecarlo.sh $set_name$given" \
    "${dirs[@]}" || die "hydestoc-merge failed; the parts are kept in $parts"
  {
    echo "episodes $first..$((first + episodes - 1)) flown over $k rigs:"
    for ((i = 0; i < k; i++)); do
      echo "  part $i: episodes ${firsts[i]}..$((firsts[i] + counts[i] - 1)) ($(grep -o 'over DDS, rig [0-9]*' "$parts/part-$i.out" | head -n 1 | sed 's/over DDS, //'), ${tries[i]} tr$([ "${tries[i]}" -eq 1 ] && echo y || echo ies))"
    done
    printf '%s' "$note"
  } > "$out/rigs.txt"
  parts_merged=1
  cat "$out/summary.txt"
  echo "montecarlo: $out (the parts' rigs in $out/rigs.txt)" >&2
}
