#!/bin/sh
# Chunking a large generated binary PLY (issue 24): writes a wrinkled torus of TRIANGLES triangles
# (default 10 M) to a scratch folder, cuts it into chunks for BUDGET (default 1GiB: the memory one
# chunk's simplification may use), prints boundlod_bench_chunk's line and /usr/bin/time's peak RSS,
# then removes the folder. Not a test. Usage: bench/chunk.sh [TRIANGLES] [BUDGET]
set -eu
TRIANGLES=${1:-10000000}
BUDGET=${2:-1GiB}
B=${BUILD:-build/release}/bench/boundlod_bench_chunk
[ -x "$B" ] || cmake --build --preset release -j2 --target boundlod_bench_chunk
DIR=$(mktemp -d "${TMPDIR:-/tmp}/boundlod-chunk.XXXXXX")
trap 'rm -rf "$DIR"' EXIT
"$B" write "$TRIANGLES" "$DIR/torus.ply"
echo "input: $(du -h "$DIR/torus.ply" | cut -f1)"
/usr/bin/time -v "$B" chunk "$DIR/torus.ply" "$DIR/chunks" "$BUDGET" 2> "$DIR/time.txt"
grep -E "Maximum resident|Elapsed" "$DIR/time.txt"
echo "chunks on disk: $(du -sh "$DIR/chunks" | cut -f1)"
