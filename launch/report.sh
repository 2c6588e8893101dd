#!/usr/bin/env bash
# Turns campaign folders into one HTML report (summary tables, density and
# box plots of miss distance and touchdown speed per campaign, trajectory
# plots with the Lyapunov function and the main-engine chattering of the
# episodes recorded with --trajectories). With --check, headless Chromium
# renders the page to OUT/screenshot.png and every image it names must be
# there and drawn.
#   launch/report.sh RUN_DIR... [--out DIR] [--replace] [--check]
# RUN_DIR is a campaign folder or a folder of them (e.g. runs/demo-<time>);
# the report goes to RUN_DIR/report unless --out is given.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
runs=(); out=""; check=0; replace=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --check) check=1; shift ;;
    --replace) replace=(--replace); shift ;;
    -*) die "unknown option '$1'" ;;
    *) runs+=("$1"); shift ;;
  esac
done
[ ${#runs[@]} -gt 0 ] || die "usage: launch/report.sh RUN_DIR... [--out DIR] [--replace] [--check]"
[ -n "$out" ] || out="${runs[0]%/}/report"
"$tuning/hydestoc-report" "${runs[@]}" --out "$out" "${replace[@]}"
[ $check -eq 1 ] || exit 0

command -v chromium > /dev/null || die "--check needs chromium (launch/deps.sh installs it)"
for img in $(grep -o 'src="[^"]*"' "$out/index.html" | sed 's/src="//; s/"$//'); do
  [ -s "$out/$img" ] || die "$out/index.html shows $img, which was not drawn"
done
profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars \
  --user-data-dir="$profile" --window-size=1200,3000 \
  --screenshot="$out/screenshot.png" "file://$(cd "$out" && pwd)/index.html" > /dev/null 2>&1 ||
  die "chromium could not render $out/index.html"
[ -s "$out/screenshot.png" ] || die "chromium wrote no screenshot of $out/index.html"
echo "checked in Chromium: $out/screenshot.png"
