#!/bin/sh
# Chunked against in-core `simplify` (issue 24): on the bunny ($BOUNDLOD_MODELS, default
# ../shared/models) and a generated wrinkled torus of TORUS triangles (default 2 M, binary PLY), at
# 10 % and 1 %: triangles, guaranteed bound, the referee's measured Hausdorff distance (`measure`),
# its ratio chunked / in-core, wall time and peak RSS (/usr/bin/time -v). The chunked runs force
# small chunks (--chunk-triangles, 1/16 of the input) and a small budget (--memory: 4 × the target
# × 600 bytes (kTaskBytesPerTriangle) × 2 threads, so each task holds 4 × the target: the passes
# before the last must simplify with locked borders, and the original is
# too large to certify the result in core: the bound is the composed one). Not a test.
# Usage: bench/chunk_pipeline.sh [TORUS]
set -eu
TORUS=${1:-2000000}
BUILD=${BUILD:-build/release}
B=$BUILD/boundlod
MODELS=${BOUNDLOD_MODELS:-../shared/models}
[ -x "$B" ] || cmake --build --preset release -j2 --target boundlod_cli
[ -x "$BUILD/bench/boundlod_bench_chunk" ] || cmake --build --preset release -j2 --target boundlod_bench_chunk
DIR=$(mktemp -d "${TMPDIR:-/tmp}/boundlod-pipeline.XXXXXX")
trap 'rm -rf "$DIR"' EXIT
"$BUILD/bench/boundlod_bench_chunk" write "$TORUS" "$DIR/torus.ply" > /dev/null

# run NAME INPUT TRIANGLES RATIO: one line per mode.
run() {
  name=$1 input=$2 triangles=$3 ratio=$4
  chunk=$((triangles / 16))
  memory=$(python3 -c "print(int($triangles * $ratio * 4 * 600 * 2))")
  for mode in in-core chunked; do
    extra=""
    [ "$mode" = chunked ] && extra="--chunk-triangles $chunk --memory $memory"
    out="$DIR/$name-$ratio-$mode.ply"
    # shellcheck disable=SC2086
    /usr/bin/time -v "$B" simplify "$input" -o "$out" --ratio "$ratio" --threads 2 --json $extra \
      > "$DIR/r.json" 2> "$DIR/time.txt"
    seconds=$(grep "Elapsed (wall" "$DIR/time.txt" | sed 's/.*: //')
    rss=$(grep "Maximum resident" "$DIR/time.txt" | sed 's/.*: //')
    measured=$("$B" measure "$input" "$out" --threads 2 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["hausdorff"])')
    python3 - "$DIR/r.json" "$name" "$ratio" "$mode" "$measured" "$seconds" "$rss" "$DIR/$name-$ratio.ref" <<'PY'
import json, os, sys
r = json.load(open(sys.argv[1]))
name, ratio, mode, measured, seconds, rss, ref = sys.argv[2:]
measured = float(measured)
extra = ""
if mode == "in-core":
    open(ref, "w").write(str(measured))
else:
    extra = (f" ratio {measured / float(open(ref).read()):.3f}x, {len(r['passes'])} passes,"
             f" {r['chunked']['chunks']} chunks, bound {r['bound_source'].split(':')[0]}")
print(f"{name} {float(ratio):.0%} {mode}: {r['triangles']} triangles, bound {r['bound']:.6g}, measured {measured:.6g},"
      f" {seconds}, {int(rss) / 1024:.0f} MiB{extra}")
PY
  done
}

if [ -f "$MODELS/stanford-bunny.obj" ]; then
  for ratio in 0.1 0.01; do run bunny "$MODELS/stanford-bunny.obj" 69451 $ratio; done
else
  echo "bunny: not found in $MODELS (BOUNDLOD_MODELS)"
fi
for ratio in 0.1 0.01; do run torus "$DIR/torus.ply" "$TORUS" $ratio; done
