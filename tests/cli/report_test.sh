#!/usr/bin/env bash
# launch/report.sh over two small campaigns: every plot the report names is
# drawn (distributions per campaign with n and bandwidth, their CDFs, the
# touchdown scatter, a trajectory figure per recorded episode with the pad,
# the touchdown and the limits on an equal-scale path, the Lyapunov and
# chattering table), each campaign's configuration is on the page with a
# side-by-side table of the runs (seed, command, digest, version), and
# headless Chromium renders the page; a folder with no campaign is refused
# (exit 2) with no report.
#   report_test.sh BUILD_DIR
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
mc="$1/components/hydestoc-mc"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for law in pid ddpg; do
  "$mc" --rule "$law" --policy "$root/config/policies/ddpg-reference.json" --episodes 6 \
    --seed 2 --trajectories 1,4 --out "$work/runs/$law" --log-level warn > /dev/null || fail "$law campaign"
done
"$root/launch/report.sh" "$work/runs" --check > "$work/out" 2>&1 || { cat "$work/out"; fail "report"; }
report="$work/runs/report"
for f in miss_density miss_box miss_cdf tdspeed_density tdspeed_box tdspeed_cdf touchdown_scatter \
         trajectory_0_episode_000001 \
         trajectory_0_episode_000004 trajectory_1_episode_000001 trajectory_1_episode_000004; do
  grep -q "src=\"$f.png\"" "$report/index.html" || fail "index.html lacks $f.png"
  [ "$(head -c 4 "$report/$f.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "$f.png is no PNG"
done
grep -q "Lyapunov" "$report/index.html" || fail "no Lyapunov table"
grep -q "n = 6, bandwidth" "$report/miss.gp" || fail "the density does not state n and its bandwidth"
grep -q '"rule": "ddpg"' "$report/index.html" || fail "the page lacks the campaign's configuration"
# The side-by-side table: each run's seed, command, configuration digest and
# version, and the page's own command.
digest=$(grep -o '"config_digest": "[0-9a-f]*"' "$work/runs/pid/campaign.json" | grep -o '[0-9a-f]\{16\}')
[ -n "$digest" ] || fail "campaign.json records no configuration digest"
grep -q "Side by side" "$report/index.html" || fail "no side-by-side table"
grep -q "<code>$digest</code>" "$report/index.html" || fail "the table lacks the configuration digest"
grep -q "<code>hydestoc-mc --rule ddpg --policy" "$report/index.html" || fail "the table lacks the command"
grep -q "Made by <code>hydestoc-report" "$report/index.html" || fail "the page lacks its own command"
grep -q "$("$mc" --version | cut -d' ' -f2-)" "$report/index.html" || fail "the page lacks the version"
grep -q "[0-6] of 6</td>" "$report/index.html" || fail "the table lacks the landings"
gp="$report/trajectory_1_episode_000004.gp"
grep -q "set size ratio -1" "$gp" || fail "the path is not drawn on an equal scale"
grep -q "arrow 1 from -4.95,0 to 4.95,0" "$gp" || fail "the pad is not drawn"
grep -q "legs' limit" "$gp" && grep -q "tilt limit" "$gp" || fail "the limits are not drawn"
[ -s "$report/trajectory_1_episode_000004_touchdown.dat" ] || fail "no touchdown point"
grep -q "pad's edge" "$report/touchdown.gp" && grep -q "legs' limit" "$report/touchdown.gp" ||
  fail "the touchdown scatter lacks its limits"
grep -q "Fe total variation per s" "$report/index.html" || fail "no chattering column"
[ -s "$report/screenshot.png" ] || fail "no screenshot"
echo "ok: report drawn and rendered"

mkdir "$work/empty"
"$root/launch/report.sh" "$work/empty" > /dev/null 2> "$work/err"
[ $? -eq 2 ] || fail "an empty folder was not refused"
grep -q "expected a campaign folder" "$work/err" || { cat "$work/err"; fail "message"; }
[ -e "$work/empty/report" ] && fail "a refused report left a folder"
echo "ok: a folder with no campaign is refused"
