#!/usr/bin/env bash
# Bad command-line input to the executables: each refused with a message
# naming the argument, exit status 2, and no run folder left behind.
#   bad_arguments_test.sh BUILD_DIR
set -uo pipefail
bin="$1/components"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0

expect_refused() {  # expect_refused "message fragment" command...
  local fragment="$1"; shift
  local out="$work/run"
  rm -rf "$out"
  local out_flag=(--out "$out")
  case "$(basename "$1")" in hydestoc-mc|hydestoc-sim|hydestoc-clock|hydestoc-train|hydestoc-pidfit|hydestoc-ga|hydestoc-hswitch) ;; *) out_flag=() ;; esac
  "$@" "${out_flag[@]}" > "$work/stdout" 2> "$work/stderr"
  local status=$?
  if [ $status -ne 2 ]; then
    echo "FAIL: exit $status, expected 2: $*"; failures=$((failures + 1))
  elif ! grep -qF -- "$fragment" "$work/stderr"; then
    echo "FAIL: message lacks '$fragment': $*"; cat "$work/stderr"; failures=$((failures + 1))
  elif ls "$work" | grep -q "^run"; then
    echo "FAIL: left a run folder behind: $*"; failures=$((failures + 1))
  else
    echo "ok: $fragment"
  fi
}

mc="$bin/hydestoc-mc"
expect_refused "--rule: unknown guidance source 'lqr' (expected one of pid, ddpg, mpc)" "$mc" --rule lqr --episodes 1
expect_refused "--rule: expected a source" "$mc" --rule pid/pid --episodes 1
sed 's/^  x: [0-9.]*/  x: -4.0/' "$(dirname "$0")/../../config/mpc.yaml" > "$work/bad_mpc.yaml"
expect_refused "bad_mpc.yaml: weights.x: expected a number in [0, 1000000], got '-4.0'" "$mc" \
  --rule mpc --mpc "$work/bad_mpc.yaml" --episodes 1
sed 's/^  disturbance_memory_s: [0-9.]*/  disturbance_memory_s: 0/' "$(dirname "$0")/../../config/mpc.yaml" > "$work/bad_memory.yaml"
expect_refused "bad_memory.yaml: robustness.disturbance_memory_s: expected a number in [0.01, 100], got '0'" "$mc" \
  --rule mpc --mpc "$work/bad_memory.yaml" --episodes 1
expect_refused "--scenario: expected one of" "$mc" --scenario windy --episodes 1
expect_refused "--wind: expected one of" "$mc" --wind gale --episodes 1
expect_refused "--tvc: expected on or off" "$mc" --tvc maybe --episodes 1
expect_refused "--blend-steps" "$mc" --blend-steps 700 --episodes 1
expect_refused "--side-modulation: expected off or sigma-delta, got 'pwm'" "$mc" --side-modulation pwm --episodes 1
expect_refused "--episodes: expected a number in [1, 10000000], got '0'" "$mc" --episodes 0
expect_refused "--jobs" "$mc" --jobs 0 --episodes 1
expect_refused "--switch-at: expected STEP:CHANGE" "$mc" --switch-at soon --episodes 1
expect_refused "/no/such/vehicle.yaml: cannot open the file" "$mc" --vehicle /no/such/vehicle.yaml --episodes 1
expect_refused "--episodes" "$mc" --episodes many
expect_refused "--open-loop: expected fe=F,fs=S,psi=P" "$bin/hydestoc-sim" --open-loop thrust=1

printf 'gravity_mps2: [1\n' > "$work/broken.yaml"
expect_refused "broken.yaml: malformed YAML" "$mc" --vehicle "$work/broken.yaml" --episodes 1

clock="$bin/hydestoc-clock"
printf 'rule: pid\nepisodez: 3\n' > "$work/campaign.yaml"
expect_refused "campaign.yaml: episodez: unknown field" "$clock" --campaign "$work/campaign.yaml"
expect_refused "--trajectories: the clock writes none; record the rig" "$clock" --trajectories 1
printf 'rule: lqr\n' > "$work/campaign.yaml"
expect_refused "campaign.yaml: rule: unknown guidance source 'lqr' (expected one of pid, ddpg, mpc)" "$clock" --campaign "$work/campaign.yaml"
printf 'scenario: windy\n' > "$work/campaign.yaml"
expect_refused "campaign.yaml: scenario: expected one of" "$clock" --campaign "$work/campaign.yaml"
printf 'switch_at: {10: "rule=lqr"}\n' > "$work/campaign.yaml"
expect_refused "campaign.yaml: switch_at rule: unknown guidance source 'lqr'" "$clock" --campaign "$work/campaign.yaml"
printf 'side_modulation: pwm\n' > "$work/campaign.yaml"
expect_refused "campaign.yaml: side_modulation: expected one of" "$clock" --campaign "$work/campaign.yaml"
expect_refused "--change: expected rule=..." "$bin/hydestoc-ctl" --change speed=3

expect_refused "needs the DDPG policy: give --policy FILE" "$mc" --rule hydestoc --episodes 1
printf '{"format": "hydestoc-policy", "version": 1' > "$work/cut.json"
expect_refused "cut.json: not a usable policy: truncated" "$mc" --rule ddpg --policy "$work/cut.json" --episodes 1
expect_refused "--rig" "$bin/hydestoc-sensor" --rig 300
expect_refused "/no/such/gains.yaml: cannot open the file" "$bin/hydestoc-pid" --gains /no/such/gains.yaml

train="$1/tuning/hydestoc-train"
expect_refused "--profile: expected small or paper, got 'huge'" "$train" --profile huge
expect_refused "--tau: expected a value in (0, 1], got 0" "$train" --tau 0
expect_refused "--episodes, --max-steps" "$train" --episodes 0
expect_refused "--tvc: expected on or off" "$train" --tvc sometimes
expect_refused "--exploration: expected ou or original, got 'gauss'" "$train" --exploration gauss
printf 'name: x\nweights: {pos: 1}\n' > "$work/rsf.yaml"
expect_refused "rsf.yaml: weights.x: expected a number" "$train" --rsf "$work/rsf.yaml"
expect_refused "--gamma: expected a value in [0, 1), got 1" "$train" --gamma 1
expect_refused "--huber: expected 0 (squared loss) or a positive value" "$train" --huber -1
expect_refused "--state-clip: expected 0 (none) or a positive value" "$train" --state-clip -2
expect_refused "--n-step: expected 1 to 100 and at most the agent's 500 steps per episode (--max-steps / --action-repeat), got 0" "$train" --n-step 0
expect_refused "--n-step: expected 1 to 100 and at most the agent's 10 steps per episode (--max-steps / --action-repeat), got 20" "$train" --n-step 20 --max-steps 10
expect_refused "--n-step: expected 1 to 100 and at most the agent's 3 steps per episode (--max-steps / --action-repeat), got 4" "$train" --n-step 4 --max-steps 10 --action-repeat 4
expect_refused "--action-repeat: expected 1 to 60, got 0" "$train" --action-repeat 0
expect_refused "--action-repeat: expected 1 to 60, got 61" "$train" --action-repeat 61
expect_refused "--action-repeat: expected 1 to 60, got 0" "$1/tuning/hydestoc-policy" init --seed 1 --action-repeat 0 --out "$work/p.json"
expect_refused "--below-minimum: expected off or pulses, got 'on'" "$train" --below-minimum on
expect_refused "--below-minimum: expected off or pulses, got 'on'" "$1/tuning/hydestoc-policy" init --seed 1 --below-minimum on --out "$work/p.json"
expect_refused "--keep: sloppy not in {fitness,precise}" "$train" --keep sloppy
learncheck="$1/tuning/hydestoc-learncheck"
expect_refused "--seeds: expected at least 1, got 0" "$learncheck" --seeds 0
expect_refused "--jobs: expected at least 1, got 0" "$learncheck" --jobs 0
expect_refused "--gamma: expected a value in [0, 1), got 2" "$learncheck" --gamma 2
launch="$(dirname "$0")/../../launch"
expect_refused "--out DIR is required" "$launch/tables.sh"
expect_refused "unknown argument '--episodez'" "$launch/tables.sh" --episodez 3
expect_refused "--laws: unknown law 'pdi'" "$launch/tables.sh" --out "$work/run" --laws "pid pdi"
expect_refused "--seeds: expected a positive whole number, got 'x'" "$launch/train_seeds.sh" --out "$work/seeds" --seeds x
expect_refused "takes no arguments, got '--fast'" "$launch/build.sh" --fast
expect_refused "takes no arguments, got 'all'" "$launch/deps.sh" all
expect_refused "--data: expected encrypt or sign, got 'plain'" "$launch/credentials.sh" --out "$work/cred" --data plain
expect_refused "--metadata: expected none, sign or encrypt, got ''" "$launch/credentials.sh" --out "$work/cred" --metadata
expect_refused "HYDESTOC_CREDENTIALS: no $work/nocred/clock.xml" env HYDESTOC_CREDENTIALS="$work/nocred" \
  "$launch/montecarlo.sh" pid --rule pid --episodes 1 --out "$work/mc"
expect_refused "--rigs: expected a whole number of rigs >= 1, got 'two'" \
  "$launch/montecarlo.sh" pid --rigs two --rule pid --episodes 4 --out "$work/mc"
expect_refused "--rig: not with --rigs" "$launch/montecarlo.sh" pid --rigs 2 --rig 229 --out "$work/mc"
expect_refused "--rigs 5: more rigs than the 4 episodes" \
  "$launch/montecarlo.sh" pid --rigs 5 --episodes 4 --out "$work/mc"
expect_refused "--peers: give --address too" "$launch/up.sh" pid --rig 229 --peers 10.0.0.2
expect_refused "--peers: expected the other hosts' IPv4 addresses" \
  "$launch/up.sh" pid --rig 229 --address 10.0.0.1 --peers host-b
expect_refused "--only: 'ddpg' is not a member of set 'pid'" "$launch/up.sh" pid --rig 229 --only dynamics,ddpg
# A role without credentials stops the script before its process runs on
# Cyclone's defaults.
expect_refused "HYDESTOC_CREDENTIALS: no $work/nocred/ctl.xml" env HYDESTOC_CREDENTIALS="$work/nocred" \
  "$launch/swap.sh" --rig 229 --change tvc=off --timeout 1
# Every tool answers --version with its name, version and build.
for tool in "$bin"/hydestoc-* "$bin"/../tuning/hydestoc-*; do
  name=$(basename "$tool")
  if ! "$tool" --version 2>&1 | grep -q "^$name [0-9][0-9.]* (g++ "; then
    echo "FAIL: $name --version: $("$tool" --version 2>&1 | head -2)"; failures=$((failures + 1))
  fi
done
# Every launch script answers --help with its usage, and starts nothing.
for script in "$launch"/*.sh; do
  case "$(basename "$script")" in common.sh | over_rigs.sh) continue ;; esac  # sourced helpers
  if ! "$script" --help > "$work/help" 2>&1 || ! grep -q "[a-z]" "$work/help" ||
    grep -q "^train_seeds:\|^up.sh:\|^montecarlo:" "$work/help"; then
    echo "FAIL: $script --help"; cat "$work/help"; failures=$((failures + 1))
  fi
done
expect_refused "usage: reproduce_policy.sh POLICY.json" "$launch/reproduce_policy.sh"
expect_refused "cut.json: not a usable policy file" "$launch/reproduce_policy.sh" "$work/cut.json"
expect_refused "unknown argument '--vehicle' (hydestoc-train's flags go after --)" "$launch/reproduce_policy.sh" "$launch/../config/policies/ddpg-reference.json" --vehicle x.yaml
expect_refused "--targets: expected some of vehicle,scenarios,gains,mpc,rsf,policy,wire,recording, got 'yaml'" "$launch/../tests/fuzz/run_fuzzers.sh" --targets policy,yaml
expect_refused "--seconds: expected a whole number of seconds, got '1.5'" "$launch/../tests/fuzz/run_fuzzers.sh" --seconds 1.5
expect_refused "--rounds: expected a whole number, got '0'" "$launch/../tests/bench/ddpg_vs_libtorch.sh" --rounds 0
expect_refused "--baseline: expected a build folder with tests/bench/hydestoc-bench-ddpg, got '/nonexistent'" "$launch/../tests/bench/ddpg_vs_libtorch.sh" --baseline /nonexistent
# The guidance nodes of the registry's one main take their source's flag:
# one missing where the source has no shipped default, or a bad file, is
# refused by name.
expect_refused "--policy is required" "$bin/hydestoc-ddpg" --rig 229
expect_refused "/no/such.json: cannot open the file" "$bin/hydestoc-ddpg" --rig 229 --policy /no/such.json
expect_refused "bad_mpc.yaml: weights.x: expected a number in [0, 1000000], got '-4.0'" \
  "$bin/hydestoc-mpc" --rig 229 --mpc "$work/bad_mpc.yaml"
up="$(dirname "$0")/../../launch/up.sh"
expect_refused "set 'hydestoc' has a ddpg member: give --policy FILE" "$up" hydestoc --rig 229 --run-dir "$work/run"
if pgrep -f -- "--rig 229 " > /dev/null; then
  echo "FAIL: a refused launch/up.sh left members running"; failures=$((failures + 1))
  pkill -f -- "--rig 229 " || true
fi
# A pids file of a set still running is refused, naming the live member;
# one of dead processes (a set never brought down) is removed, not a block.
mkdir -p "$work/stale"
sleep 30 & alive=$!
echo "$alive dynamics" > "$work/stale/pids"
expect_refused "dynamics (pid $alive) is running" "$up" pid --rig 229 --run-dir "$work/stale"
kill $alive; wait $alive 2>/dev/null
if ! "$up" pid --rig 229 --run-dir "$work/stale" > /dev/null 2> "$work/stale.err" ||
  ! grep -q "lists no live process: removed" "$work/stale.err"; then
  echo "FAIL: a stale pids file blocked launch/up.sh: $(cat "$work/stale.err")"; failures=$((failures + 1))
else
  echo "ok: a stale pids file is removed"
fi
"$(dirname "$up")/down.sh" --run-dir "$work/stale" > /dev/null 2>&1

pidfit="$1/tuning/hydestoc-pidfit"
expect_refused "--ensemble: expected SET:EPISODES" "$pidfit" --ensemble reference
expect_refused "--ensemble: expected one of" "$pidfit" --ensemble windy:3
expect_refused "--eval-sets: expected one of" "$pidfit" --eval-sets reference,windy
expect_refused "/no/such/gains.yaml: cannot open the file" "$pidfit" --gains /no/such/gains.yaml
expect_refused "--scale: expected NAME=VALUE with VALUE > 0" "$pidfit" --scale miss=0
expect_refused "--scale: expected NAME=VALUE with VALUE > 0" "$pidfit" --scale speed=1
expect_refused "--bound: expected GAIN=LO:HI with finite LO < HI" "$pidfit" --bound side.kp=0:1
expect_refused "main_engine.kp: the starting gain 10 is not strictly inside the fit's bounds (20, 30)" \
  "$pidfit" --ensemble reference:1 --bound main_engine.kp=20:30
expect_refused "--side-modulation: expected off or sigma-delta" "$pidfit" --side-modulation on
expect_refused "needs the DDPG policy: give --policy FILE" "$pidfit" --rule hydestoc
ga="$1/tuning/hydestoc-ga"
expect_refused "--preset: expected tiny, small or paper, got 'huge'" "$ga" --preset huge
expect_refused "expected population >= 2" "$ga" --preset tiny --population 1
expect_refused "--action-repeat: expected 1 to 60, got 0" "$ga" --preset tiny --action-repeat 0
hswitch="$1/tuning/hydestoc-hswitch"
policy="$(dirname "$0")/../../config/policies/ddpg-reference.json"
expect_refused "--h-switch-m: 2 is given twice" "$hswitch" --policy "$policy" --h-switch-m 2,2
expect_refused "--tvc: expected on or off, got 'maybe'" "$hswitch" --policy "$policy" --tvc on,maybe

exit $failures
