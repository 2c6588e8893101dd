#!/usr/bin/env bash
# The rig's real time beside the machine's floor. In turn, each alone on the
# machine: cyclictest (Debian's rt-tests) at the rig's period and the
# clock's priority for as many periods as the rig's campaign has steps, and
# the paced HYDESTOC tuned set over DDS at 1x with --budget — idle, then
# under stress-ng loading every core; each with and without --rt (cyclictest
# always SCHED_FIFO). Prints release jitter and completion latency (p50,
# p99, p99.9, max, overruns) beside cyclictest's wake-up latency, then the
# headroom: per --realtime F the overruns of a step's slot, the highest F
# with none, and the overrun rate at 20x. Everything it starts is stopped.
#   tests/bench/real_time_bench.sh [--steps N] [--budget 4ms] [--factors 1,2,5,10,20] [--out DIR]
# N is rounded up to whole episodes (a reference episode is 300 to 350
# steps, so a run has N steps or somewhat more); the figures
# and each run's files are kept in DIR (default runs/real-time-TIME).
set -euo pipefail
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/launch/common.sh"
usage_on_help "$@"
steps=100000; budget=4ms; factors=1,2,5,10,20; out="$root/runs/real-time-$(date +%Y%m%d-%H%M%S)"
value_flags --steps=steps --budget=budget --factors=factors --out=out -- "$@"
no_rest
[[ "$steps" =~ ^[1-9][0-9]*$ ]] || die "--steps: expected a positive whole number, got '$steps'"
command -v cyclictest > /dev/null || die "cyclictest is missing: launch/deps.sh installs rt-tests"
command -v stress-ng > /dev/null || die "stress-ng is missing: launch/deps.sh installs it"
[ ! -e "$out" ] || die "--out: $out exists"
mkdir -p "$out"
stress=""
trap '[ -n "$stress" ] && kill "$stress" 2> /dev/null; wait 2> /dev/null || true' EXIT
policy="$root/config/policies/ddpg-reference.json"
episodes=$(( (steps + 299) / 300 ))
period_us=16667

# rig NAME F [FLAGS...]: the tuned HYDESTOC set paced at F; its run folder NAME.
rig() {
  local name="$1" factor="$2"; shift 2
  "$root/launch/montecarlo.sh" hydestoc --rule hydestoc --policy "$policy" --h-switch-m 8 \
    "${tuned_switches[@]}" --gains "$tuned_gains" --scenario reference --episodes "$episodes" \
    --seed 1 --realtime "$factor" "$@" --out "$out/$name" > "$out/$name.txt" 2>&1 ||
    die "$name: the campaign failed ($(tail -3 "$out/$name.txt"))"
}

# cyclic NAME: cyclictest for as many periods as the last rig run's steps.
cyclic() {
  local loops; loops=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['steps'])" \
    "$out/$2/timing.json")
  cyclictest -m -p "$((82))" -i "$period_us" -l "$loops" -q -h 20000 > "$out/$1.txt" 2>&1 ||
    die "$1: cyclictest failed ($(tail -3 "$out/$1.txt"))"
}

under_stress() { stress-ng --cpu "$(nproc)" --timeout 0 > /dev/null 2>&1 & stress=$!; sleep 1; }
no_stress() { kill "$stress"; wait "$stress" 2> /dev/null || true; stress=""; }

for load in idle stress; do
  [ "$load" = stress ] && under_stress
  rig "rig-$load" 1 --budget "$budget"
  rig "rig-rt-$load" 1 --budget "$budget" --rt
  cyclic "cyclictest-$load" "rig-rt-$load"
  [ "$load" = stress ] && no_stress
done
for f in ${factors//,/ }; do
  rig "headroom-${f}x" "$f"
  rig "headroom-rt-${f}x" "$f" --rt
done

python3 - "$out" "$budget" "$factors" <<'PY' | tee "$out/figures.txt"
import json, sys, pathlib
out, budget, factors = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3].split(",")

def timing(name):
    return json.load(open(out / name / "timing.json"))

def cyclic(name):
    counts, total = {}, 0
    for line in open(out / f"{name}.txt"):
        if line[:1].isdigit():
            us, n = (int(x) for x in line.split()[:2])
            counts[us] = n
            total += n
    def q(p):
        seen = 0
        for us in sorted(counts):
            seen += counts[us]
            if seen > p * total:
                return us
        return max(counts)
    mx = max((us for us, n in counts.items() if n), default=0)
    return total, q(0.5), q(0.99), q(0.999), mx

print(f"{'run':<24}{'steps':>8}{'p50 us':>9}{'p99 us':>9}{'p99.9 us':>10}{'max us':>9}{'overruns':>10}")
for load in ("idle", "stress"):
    for name, label in ((f"rig-{load}", "jitter"), (f"rig-rt-{load}", "jitter --rt")):
        t = timing(name)
        for key, what in (("release_jitter", label), ("completion_latency", "latency" + label[6:])):
            h = t[key]
            print(f"{load + ' ' + what:<24}{h['n']:>8}{h['p50_us']:>9.0f}{h['p99_us']:>9.0f}"
                  f"{h['p999_us']:>10.0f}{h['max_us']:>9.0f}{t['overruns'] if key == 'completion_latency' else '':>10}")
    n, p50, p99, p999, mx = cyclic(f"cyclictest-{load}")
    print(f"{load + ' cyclictest':<24}{n:>8}{p50:>9}{p99:>9}{p999:>10}{mx:>9}")
print(f"(budget {budget}; cyclictest -m -p 82 -i 16667; overruns of the budget)")
print()
print(f"{'headroom':<12}{'steps':>8}{'overruns':>10}{'overruns --rt':>15}")
best = {False: None, True: None}
for f in factors:
    plain, rt = timing(f"headroom-{f}x"), timing(f"headroom-rt-{f}x")
    print(f"{f + 'x':<12}{plain['steps']:>8}{plain['overruns']:>10}{rt['overruns']:>15}")
    for is_rt, t in ((False, plain), (True, rt)):
        if t["overruns"] == 0:
            best[is_rt] = f
def label(f):
    return f"{f}x" if f else "none"
print(f"highest F with 0 overruns of the slot: {label(best[False])}, with --rt {label(best[True])}")
if "20" in factors:
    for is_rt, name in ((False, "headroom-20x"), (True, "headroom-rt-20x")):
        t = timing(name)
        print(f"overrun rate at 20x{' --rt' if is_rt else ''}: {t['overruns'] / t['steps']:.2%}")
PY
