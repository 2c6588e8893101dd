#!/usr/bin/env bash
# How reliably the trainer learns the landing: the same hydestoc-train
# command on seeds 1..N, two at a time; per seed the best validation and
# whether it reaches the bar (>= 18 of 20 landed, mean fitness >= 4.5), and
# the median validation curve with its spread over the seeds (a PNG).
#   launch/train_seeds.sh --out DIR [--seeds 10] -- [hydestoc-train flags]
#   e.g. launch/train_seeds.sh --out runs/seeds -- --episodes 300 --tau 0.005
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
seeds=10; out=""
value_flags --out=out --seeds=seeds -- "$@"
if [ ${#rest[@]} -gt 0 ] && [ "${rest[0]}" != -- ]; then
  die "unknown argument '${rest[0]}' (hydestoc-train's flags go after --)"
fi
set -- "${rest[@]:1}"  # hydestoc-train's flags
need_new_out "$out"
[[ "$seeds" =~ ^[1-9][0-9]*$ ]] || die "--seeds: expected a positive whole number, got '$seeds'"
ensure_built
mkdir -p "$out"
train="$tuning/hydestoc-train"

pids=()
stop() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap stop EXIT
started=$(date +%s)
for s in $(seq "$seeds"); do
  "$train" "$@" --seed "$s" --log-level warn --out "$out/seed-$s" > "$out/seed-$s.txt" 2>&1 &
  pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then
    wait "${pids[0]}" || die "seed $((s - 1)): hydestoc-train failed (see $out/seed-$((s - 1)).txt)"
    pids=("${pids[@]:1}")
    echo "train_seeds: $((s - 1)) of $seeds seeds, $(( $(date +%s) - started )) s" >&2
  fi
done
for p in "${pids[@]}"; do wait "$p" || die "a hydestoc-train run failed (see $out/seed-*.txt)"; done
pids=()
wall=$(( $(date +%s) - started ))

# The best validation of each seed, and the bar.
{
  echo "seed,best_fitness,best_landed,best_episode,reaches_bar"
  for s in $(seq "$seeds"); do
    awk -F, -v s="$s" 'NR > 1 && $2 > best { best = $2; landed = $3; ep = $1 }
      END { printf "%d,%.4f,%d,%d,%d\n", s, best, landed, ep, (landed >= 18 && best >= 4.5) }' \
      "$out/seed-$s/validation.csv"
  done
} > "$out/seeds.csv"
# Per validation episode: the median, lowest and highest mean fitness over seeds.
for s in $(seq "$seeds"); do tail -n +2 "$out/seed-$s/validation.csv"; done |
  sort -t, -k1,1n -k2,2g |
  awk -F, '{ v[$1] = v[$1] " " $2; n[$1]++ }
    END { for (e in v) { k = split(substr(v[e], 2), a, " ");
      m = (k % 2) ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2;
      printf "%d,%s,%s,%s\n", e, m, a[1], a[k] } }' | sort -t, -k1,1n > "$out/curve.csv"
cat > "$out/curve.gp" <<GP
set terminal pngcairo size 900,500 font "sans,10"
set output "curve.png"
set datafile separator ","
set title "validation mean fitness over $seeds seeds: median, lowest to highest"
set xlabel "training episodes"
set ylabel "validation mean fitness (0..5)"
set yrange [0:5]
set key top left
plot "curve.csv" using 1:3:4 with filledcurves lc rgb "#c6dbef" title "lowest to highest", \
     "" using 1:2 with linespoints lw 2 lc rgb "#08519c" title "median", \
     4.5 with lines dt 2 lc rgb "#d62728" title "bar (4.5)"
GP
(cd "$out" && gnuplot curve.gp)
reached=$(awk -F, 'NR > 1 { n += $5 } END { print n + 0 }' "$out/seeds.csv")
{
  echo "hydestoc-train $* on seeds 1..$seeds: $reached of $seeds reach the bar" \
    "(best validation >= 18 of 20 landed and mean fitness >= 4.5); $wall s wall, two at a time"
  column -t -s, "$out/seeds.csv"
} | tee "$out/summary.txt"
echo "train_seeds: $out/summary.txt, $out/curve.png" >&2
