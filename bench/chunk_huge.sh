#!/bin/sh
# The big run of issue 24: a generated wrinkled torus of N triangles (default 100 M) as binary PLY
# (chunk_bench `write`, streamed to disk), simplified to 1 % through the chunk pipeline within a
# memory budget on 2 threads, under /usr/bin/time -v; then the referee on sampled regions
# (region_measure.cpp: the input streamed, never loaded whole). Prints time, peak RSS, triangles,
# bound and the measurement. Not a test.
# Usage: bench/chunk_huge.sh [N [ORDER]]   (ORDER: bound | estimate | quadric; default quadric)
# Environment: MEMORY (--memory, default 4GiB), THREADS (default 2), RATIO (default 0.01),
# DIR (where the input, output and logs go; default a fresh folder under $TMPDIR, kept),
# BOXES / PER_BOX (regions measured, default 8 of 200,000 input triangles), NICE (default 0).
set -eu
N=${1:-100000000}
ORDER=${2:-quadric}
MEMORY=${MEMORY:-4GiB}
THREADS=${THREADS:-2}
RATIO=${RATIO:-0.01}
BOXES=${BOXES:-8}
PER_BOX=${PER_BOX:-200000}
NICE=${NICE:-0}
BUILD=${BUILD:-build/release}
B=$BUILD/boundlod
for t in boundlod_cli boundlod_bench_chunk boundlod_bench_region; do
  cmake --build --preset release -j2 --target $t > /dev/null
done
DIR=${DIR:-$(mktemp -d "${TMPDIR:-/tmp}/boundlod-huge.XXXXXX")}
mkdir -p "$DIR"
IN="$DIR/torus-$N.ply"
OUT="$DIR/torus-$N-$ORDER-lod.ply"
[ -f "$IN" ] || /usr/bin/time -f "write: %e s, %M KiB peak" "$BUILD/bench/boundlod_bench_chunk" write "$N" "$IN"
echo "input $IN ($(du -h "$IN" | cut -f1)); output $OUT; logs in $DIR"
nice -n "$NICE" /usr/bin/time -v "$B" simplify "$IN" -o "$OUT" --ratio "$RATIO" --memory "$MEMORY" \
  --threads "$THREADS" --order "$ORDER" --json > "$DIR/report-$N-$ORDER.json" 2> "$DIR/time-$N-$ORDER.txt"
seconds=$(grep "Elapsed (wall" "$DIR/time-$N-$ORDER.txt" | sed 's/.*: //')
rss=$(grep "Maximum resident" "$DIR/time-$N-$ORDER.txt" | sed 's/.*: //')
bound=$(python3 -c 'import json,sys; print(repr(json.load(open(sys.argv[1]))["bound"]))' "$DIR/report-$N-$ORDER.json")
python3 - "$DIR/report-$N-$ORDER.json" "$N" "$ORDER" "$MEMORY" "$seconds" "$rss" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
n, order, memory, seconds, rss = sys.argv[2:]
c = r.get("chunked", {})
passes = ", ".join(f"{p['groups']}x{p['triangles_in']}->{p['triangles_out']} ({p['bound']:.3g})" for p in r["passes"])
print(f"torus {int(n):,} order {order} memory {memory}: {r['input_triangles']:,} -> {r['triangles']:,} triangles, "
      f"{c.get('chunks', 1)} chunks, {len(r['passes'])} passes [{passes}], bound {r['bound']:.6g} "
      f"({r['bound_relative'] * 100:.4g}% of the diagonal, {r['bound_source'].split(':')[0]}), "
      f"wall {seconds}, peak RSS {int(rss) / 1024:.0f} MiB")
PY
nice -n "$NICE" "$BUILD/bench/boundlod_bench_region" "$IN" "$OUT" "$bound" "$BOXES" "$PER_BOX" | tail -1
