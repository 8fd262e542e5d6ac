#!/usr/bin/env bash
# Wall times of distributed batch training with P = 1 and P = 2 ranks (one rayon thread
# per rank), back to back, on seeded uniform float32 data, and a check that every run
# wrote the same model file as a single-process run.
#
#   crates/somkit-cli/tests/mpi/bench.sh [SOMKIT_BINARY]
#
# Settings by environment: N (rows, 100000), D (columns, 784), SIDE (map side, 50),
# EPOCHS (5), WORK (folder for the data and the results, /tmp/somkit-mpi-bench). The data
# file (N x D x 4 bytes) is made once with Python's standard library and kept in WORK.
set -euo pipefail
BIN=${1:-target/release/somkit}
N=${N:-100000}
D=${D:-784}
SIDE=${SIDE:-50}
EPOCHS=${EPOCHS:-5}
WORK=${WORK:-/tmp/somkit-mpi-bench}
mkdir -p "$WORK"
DATA="$WORK/uniform-$N-$D.npy"
if [ ! -f "$DATA" ]; then
  python3 - "$N" "$D" "$DATA" <<'PY'
import array, random, sys
n, d, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
random.seed(42)
header = "{'descr': '<f4', 'fortran_order': False, 'shape': (%d, %d), }" % (n, d)
header += " " * (64 - (10 + len(header) + 1) % 64) + "\n"
with open(out, "wb") as f:
    f.write(b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header.encode())
    for _ in range(n):
        array.array("f", (random.getrandbits(24) * 2.0**-24 for _ in range(d))).tofile(f)
PY
fi
export RAYON_NUM_THREADS=1
ARGS=(train --input "$DATA" --rows "$SIDE" --cols "$SIDE" --mode batch --epochs "$EPOCHS"
      --init samples --no-history --no-pictures --quiet --json)
MPIRUN=(mpirun --allow-run-as-root --oversubscribe)
seconds() { python3 -c "import json,sys; m=json.load(open(sys.argv[1])); print(m['train_seconds'])" "$1"; }
run() { # name, command...
  local name=$1; shift
  local start end cpu
  start=$(date +%s.%N)
  # CPU seconds (user + system) of the command and every process under it.
  cpu=$( { TIMEFORMAT='%U %S'; time "$@" --out "$WORK/$name" > /dev/null; } 2>&1 | tail -1)
  end=$(date +%s.%N)
  printf '%-10s wall %7.2f s   training %7.2f s   cpu %7.2f s\n' "$name" \
    "$(awk "BEGIN { print $end - $start }")" "$(seconds "$WORK/$name/metrics.json")" \
    "$(echo "$cpu" | awk '{ print $1 + $2 }')"
}
echo "data $N x $D, map $SIDE x $SIDE, $EPOCHS epochs, RAYON_NUM_THREADS=1, $(nproc) cores"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
run single "$BIN" "${ARGS[@]}"
for round in 1 2; do
  run "p1-$round" "${MPIRUN[@]}" -np 1 "$BIN" "${ARGS[@]}" --distributed
  run "p2-$round" "${MPIRUN[@]}" -np 2 "$BIN" "${ARGS[@]}" --distributed
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
for name in p1-1 p2-1 p1-2 p2-2; do
  cmp -s "$WORK/single/model.som" "$WORK/$name/model.som" \
    && echo "$name: model.som identical to the single-process one" \
    || echo "$name: model.som DIFFERS from the single-process one"
done
