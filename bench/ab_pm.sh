#!/usr/bin/env bash
# A/B timing of two boundlod builds on one model's full progressive mesh, one thread, in
# alternating pairs (this host's speed drifts by up to 1.7x within the hour, so only paired runs
# compare). Prints each pair's user CPU and the median of the per-pair ratios B/A.
#   bench/ab_pm.sh MODEL PAIRS BOUNDLOD_A BOUNDLOD_B
set -euo pipefail
[ $# -eq 4 ] || { echo "usage: $0 MODEL PAIRS BOUNDLOD_A BOUNDLOD_B" >&2; exit 2; }
model=$1 pairs=$2 a=$3 b=$4
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
user_cpu() { /usr/bin/time -f "%U" "$1" pm "$model" -o "$out/pm.blpm" --threads 1 --quiet 2>&1 | tail -1; }
for _ in $(seq "$pairs"); do
  echo "$(user_cpu "$a") $(user_cpu "$b")"
done | python3 -c '
import statistics, sys
p = [tuple(map(float, l.split())) for l in sys.stdin]
for a, b in p: print(f"A {a:.2f} s  B {b:.2f} s  B/A {b / a:.3f}")
print(f"A median {statistics.median(a for a, _ in p):.2f} s, best {min(a for a, _ in p):.2f} s; "
      f"B median {statistics.median(b for _, b in p):.2f} s, best {min(b for _, b in p):.2f} s; "
      f"median B/A {statistics.median(b / a for a, b in p):.3f}")'
