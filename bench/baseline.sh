#!/bin/sh
# Runs bench/compare.py with an older somkit beside today's: every somkit row is followed by
# the same run of the older build's compare_runner, in the same process tree and on the
# same files, so that the two compare under the same load.
#
#   bench/baseline.sh [COMPARE.PY ARGUMENTS]      # e.g. --cases real
#
# BASE (default 52ce4b8, the commit before the subnormal-free kernels) is extracted with
# `git archive` into $TMPDIR/somkit-bench-BASE and built there in release mode (its own
# target directory: about two minutes the first time, nothing afterwards).
set -eu
BASE=${BASE:-52ce4b8}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DIR=${TMPDIR:-/tmp}/somkit-bench-$BASE
if [ ! -f "$DIR/Cargo.toml" ]; then
    mkdir -p "$DIR"
    git -C "$ROOT" archive "$BASE" | tar -x -C "$DIR"
fi
(cd "$DIR" && cargo build --release -q -p somkit --example compare_runner)
exec python3 "$ROOT/bench/compare.py" --baseline "$DIR/target/release/examples/compare_runner" "$@"
