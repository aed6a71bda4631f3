#!/usr/bin/env bash
# Peak memory of a sweep against its number of points (docs/limits.md, "Sweeps"): each point's
# study is prepared when its turn comes and released once written, so the peak should stay flat
# as the points grow. Usage: bench/bench_sweep_memory.sh [build/bin/compensim-cli]
set -euo pipefail
cli=${1:-build/bin/compensim-cli}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '%8s  %12s  %10s  %12s\n' points peak_rss_MB seconds json_MB
for points in 1000 10000 100000; do
  # One trial per point: the memory that grows with the points is the sweep's own, not the trials'.
  /usr/bin/time -f '%M %e' -o "$out/time" "$cli" sweep small-object-paper --param seed \
    --range "1:$points:1" --estimator paper --trials 1 --threads 2 --quiet --json "$out/sweep.json" >/dev/null
  read -r rss_kb seconds <"$out/time"
  json_bytes=$(stat -c %s "$out/sweep.json")
  awk -v p="$points" -v r="$rss_kb" -v s="$seconds" -v j="$json_bytes" \
    'BEGIN { printf "%8d  %12.1f  %10s  %12.1f\n", p, r / 1024, s, j / 1048576 }'
done
